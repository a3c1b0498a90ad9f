#pragma once
// A cohort's manifest (docs/cohorts.md): a CSV with a header row, one case per row. The columns
// case_id, path and group are required, pair is optional; any other column is a process
// parameter's key (as in
// parameters.json, e.g. "vortices.seed_fraction") whose non-empty cells override that parameter
// for the row's case.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace flowlens::cohort {

struct CohortCase {
  std::string id;               // letters, digits, '.', '_' and '-': a directory name
  std::filesystem::path input;  // absolute: a relative path is taken from the manifest's folder
  std::string group;
  std::string pair;  // optional: cases of one subject (or scan) in different groups share it
  nlohmann::json overrides = nlohmann::json::object();  // parameter key -> value
  int line = 0;                                         // in the manifest, from 1
};

struct CohortManifest {
  std::filesystem::path file;  // absolute
  std::vector<CohortCase> cases;
};

// Throws InputError naming the file, the line and the column of what is wrong: no header, a
// required column missing, an unknown column, a row of the wrong length, an empty or repeated
// case id, an id that is not a plain name, an empty path or group, no case at all.
CohortManifest readCohortManifest(const std::filesystem::path& file);

// The cohort's parameters (a parameters.json object) with the case's overrides on top.
nlohmann::json caseParameters(const nlohmann::json& cohortParameters, const CohortCase& c);

}  // namespace flowlens::cohort
