#pragma once
// Command-line parsing for flowlens-cli: positional arguments and --name value options.

#include <Eigen/Dense>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace flowlens::cli {

// Thrown for a malformed command line; the CLI prints it with the usage and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CliArgs {
 public:
  // `valueOptions` take a value, `flags` do not; anything else starting with -- is an error.
  CliArgs(const std::vector<std::string>& args, const std::set<std::string>& valueOptions,
          const std::set<std::string>& flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string text(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;
  int integer(const std::string& name, int fallback) const;
  // "a,b,c" or "axbxc" as numbers; `count` values expected (or 1 when allowOne).
  std::vector<double> numbers(const std::string& name, std::size_t count,
                              bool allowOne = false) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
};

}  // namespace flowlens::cli
