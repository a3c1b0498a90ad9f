#include "flowlens/io/CsvFile.h"

#include <fstream>

#include "flowlens/core/Error.h"

namespace flowlens::io {

bool readCsvRecord(std::istream& in, std::vector<std::string>& cells, int& line,
                   const std::string& where) {
  cells.clear();
  std::string cell;
  bool quoted = false, any = false;
  const int startLine = line + 1;
  for (int c; (c = in.get()) != EOF;) {
    any = true;
    if (quoted) {
      if (c == '"') {
        if (in.peek() == '"') {
          cell += '"';
          in.get();
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        cell += static_cast<char>(c);
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      ++line;
      if (!cell.empty() && cell.back() == '\r') cell.pop_back();
      cells.push_back(cell);
      return true;
    } else {
      cell += static_cast<char>(c);
    }
  }
  if (quoted)
    throw InputError(where + " line " + std::to_string(startLine) + ": a quote is never closed");
  if (!any) return false;
  ++line;
  cells.push_back(cell);
  return true;
}

CsvContents readCsvFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read " + file.string());
  CsvContents out;
  int line = 0;
  if (!readCsvRecord(in, out.header, line, file.string())) return out;
  std::vector<std::string> cells;
  while (readCsvRecord(in, cells, line, file.string())) {
    if (cells.size() == 1 && cells[0].empty()) continue;
    if (cells.size() != out.header.size())
      throw InputError(file.string() + " line " + std::to_string(line) + ": " +
                       std::to_string(cells.size()) + " cells for " +
                       std::to_string(out.header.size()) + " columns");
    out.rows.push_back(cells);
  }
  return out;
}

}  // namespace flowlens::io
