#pragma once
// A small CSV table (header row, numeric or text cells) written atomically.

#include <filesystem>
#include <string>
#include <vector>

namespace flowlens::io {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}
  // Starts a row; cells are added with add() and must match the header's length on write.
  void newRow() { rows_.emplace_back(); }
  void add(double value);  // shortest round-trip form
  void add(long long value);
  void add(const std::string& text);  // quoted when it holds a comma, quote or newline
  void write(const std::filesystem::path& file) const;  // atomic; logic_error on a ragged row

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace flowlens::io
