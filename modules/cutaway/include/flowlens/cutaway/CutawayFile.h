#pragma once
// The cutaways of a render, as a JSON file next to its image (`render --cutaway auto` writes
// it, `render --cutaway FILE.json` reads it back; docs/cutaways.md has the layout): each
// primitive's shape, centre and half sizes in LPS mm, and how they were found.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "flowlens/cutaway/Annealing.h"

namespace flowlens::cutaway {

struct CutawayFile {
  std::vector<PlacedPrimitive> primitives;
  // How they were found: absent in a file a user wrote by hand.
  struct Search {
    CutGrid grid;
    CutConfiguration configuration;
    double objective = 0.0;
    long evaluations = 0;
    std::uint64_t seed = 0;
  };
  std::optional<Search> search;
};

// The file's first bytes, so that an earlier one may be replaced and nothing else.
extern const std::string kCutawayFileSignature;

void writeCutawayFile(const std::filesystem::path& file, const CutawayFile& cutaways);
// Throws InputError naming the file, the primitive and the key that is missing or wrong.
CutawayFile readCutawayFile(const std::filesystem::path& file);

}  // namespace flowlens::cutaway
