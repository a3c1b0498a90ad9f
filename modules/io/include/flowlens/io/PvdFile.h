#pragma once
// ParaView data collections (.pvd): a list of files with their time values.

#include <filesystem>
#include <string>
#include <vector>

namespace flowlens::io {

struct PvdEntry {
  double time = 0.0;         // in the unit the caller documents (FlowLens: trigger time in ms)
  std::string relativeFile;  // relative to the .pvd's directory
};

// Writes a .pvd atomically.
void writePvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries);
// Reads the entries of a .pvd written by writePvd (or ParaView); throws InputError.
std::vector<PvdEntry> readPvd(const std::filesystem::path& file);

}  // namespace flowlens::io
