#pragma once
// Reading CSV files (RFC 4180: quoted cells may hold commas, doubled quotes and line breaks),
// as hand-written manifests and the cohort's own tables are.

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

namespace flowlens::io {

// One record from `in` into `cells`; false at the end. `line` counts the lines read so far
// (a record may span several); `where` names the input in errors (InputError: an unclosed
// quote).
bool readCsvRecord(std::istream& in, std::vector<std::string>& cells, int& line,
                   const std::string& where);

struct CsvContents {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // blank lines left out
};
// The whole file; InputError naming it when it cannot be read or a row has another length
// than the header.
CsvContents readCsvFile(const std::filesystem::path& file);

}  // namespace flowlens::io
