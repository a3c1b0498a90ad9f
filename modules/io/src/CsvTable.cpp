#include "flowlens/io/CsvTable.h"

#include <charconv>
#include <stdexcept>

#include "flowlens/core/AtomicOutput.h"

namespace flowlens::io {

void CsvTable::add(double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  rows_.back().emplace_back(buffer, end);
}

void CsvTable::add(long long value) { rows_.back().push_back(std::to_string(value)); }

void CsvTable::add(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) {
    rows_.back().push_back(text);
    return;
  }
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  rows_.back().push_back(quoted + "\"");
}

void CsvTable::write(const std::filesystem::path& file) const {
  std::string text;
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) text += (i ? "," : "") + cells[i];
    text += "\n";
  };
  line(header_);
  for (const auto& row : rows_) {
    if (row.size() != header_.size())
      throw std::logic_error("CSV row of " + std::to_string(row.size()) + " cells for " +
                             std::to_string(header_.size()) + " columns in " + file.string());
    line(row);
  }
  writeTextFileAtomically(file, text);
}

}  // namespace flowlens::io
