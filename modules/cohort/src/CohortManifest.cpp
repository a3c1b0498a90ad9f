#include "flowlens/cohort/CohortManifest.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "flowlens/core/Error.h"
#include "flowlens/io/CsvFile.h"
#include "flowlens/pipeline/ParameterSchema.h"

namespace fs = std::filesystem;

namespace flowlens::cohort {
namespace {

bool isPlainName(const std::string& id) {
  if (id.empty() || id == "." || id == "..") return false;
  for (char c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
      return false;
  return true;
}

// A cell's value: JSON where it reads as a number, true, false or a quoted string; else text.
nlohmann::json cellValue(const std::string& text) {
  try {
    nlohmann::json j = nlohmann::json::parse(text);
    if (j.is_number() || j.is_boolean() || j.is_string()) return j;
  } catch (const nlohmann::json::exception&) {
  }
  return text;
}

}  // namespace

CohortManifest readCohortManifest(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InputError("cohort manifest " + file.string() +
                     (fs::exists(file, ec) ? " is not a regular file" : " does not exist"));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read cohort manifest " + file.string());
  const std::string where = "cohort manifest " + file.string();
  int line = 0;
  std::vector<std::string> header, cells;
  if (!io::readCsvRecord(in, header, line, where)) throw InputError(where + " is empty");
  if (!header.empty() && header[0].rfind("\xEF\xBB\xBF", 0) == 0) header[0].erase(0, 3);  // BOM
  int idColumn = -1, pathColumn = -1, groupColumn = -1, pairColumn = -1;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& name = header[c];
    if (std::count(header.begin(), header.end(), name) > 1)
      throw InputError(where + " line 1, column " + std::to_string(c + 1) + " \"" + name +
                       "\": the column appears twice");
    if (name == "case_id")
      idColumn = int(c);
    else if (name == "path")
      pathColumn = int(c);
    else if (name == "group")
      groupColumn = int(c);
    else if (name == "pair")
      pairColumn = int(c);
    else {
      try {
        pipeline::parameterSpec(name);
      } catch (const std::logic_error&) {
        throw InputError(where + " line 1, column " + std::to_string(c + 1) + " \"" + name +
                         "\": neither case_id, path, group, pair nor a parameter key "
                         "(flowlens-cli parameters lists them)");
      }
    }
  }
  for (const auto& [column, name] :
       {std::pair{idColumn, "case_id"}, {pathColumn, "path"}, {groupColumn, "group"}})
    if (column < 0) throw InputError(where + " line 1: no column \"" + name + "\"");
  CohortManifest manifest{fs::absolute(file), {}};
  std::set<std::string> ids;
  std::set<std::pair<std::string, std::string>> pairs;  // (pair, group): one case each
  while (io::readCsvRecord(in, cells, line, where)) {
    if (cells.size() == 1 && cells[0].empty()) continue;  // a blank line
    const std::string at = where + " line " + std::to_string(line);
    if (cells.size() != header.size())
      throw InputError(at + ": " + std::to_string(cells.size()) + " cells for " +
                       std::to_string(header.size()) + " columns");
    CohortCase c;
    c.id = cells[std::size_t(idColumn)];
    c.input = cells[std::size_t(pathColumn)];
    c.group = cells[std::size_t(groupColumn)];
    c.line = line;
    if (pairColumn >= 0) c.pair = cells[std::size_t(pairColumn)];
    if (!isPlainName(c.id))
      throw InputError(at + ": case_id \"" + c.id +
                       "\" must be a plain name (letters, digits, '.', '_', '-')");
    if (!ids.insert(c.id).second) throw InputError(at + ": case_id " + c.id + " appears twice");
    if (c.input.empty()) throw InputError(at + ": case " + c.id + " has no path");
    if (c.group.empty()) throw InputError(at + ": case " + c.id + " has no group");
    if (!c.pair.empty() && !pairs.insert({c.pair, c.group}).second)
      throw InputError(at + ": pair " + c.pair + " has two cases in group " + c.group);
    if (c.input.is_relative()) c.input = fs::absolute(file).parent_path() / c.input;
    for (std::size_t k = 0; k < header.size(); ++k)
      if (int(k) != idColumn && int(k) != pathColumn && int(k) != groupColumn &&
          int(k) != pairColumn && !cells[k].empty())
        c.overrides[header[k]] = cellValue(cells[k]);
    manifest.cases.push_back(std::move(c));
  }
  if (manifest.cases.empty()) throw InputError(where + " lists no case");
  return manifest;
}

nlohmann::json caseParameters(const nlohmann::json& cohortParameters, const CohortCase& c) {
  nlohmann::json j = cohortParameters.is_object() ? cohortParameters : nlohmann::json::object();
  for (const auto& [key, value] : c.overrides.items()) j[pipeline::pointerOf(key)] = value;
  return j;
}

}  // namespace flowlens::cohort
