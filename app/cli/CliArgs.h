#pragma once
// Command-line parsing for flowlens-cli: positional arguments and --name value options.

#include <Eigen/Dense>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "CommandOptions.h"
#include "flowlens/core/Error.h"

namespace flowlens::cli {

// Thrown for a malformed command line; the CLI prints it with the usage and exits 2.
struct UsageError : Error {
  using Error::Error;
};

class CliArgs {
 public:
  // The command's value options take a value, its flags do not; anything else starting with --
  // is an error.
  CliArgs(const std::vector<std::string>& args, const CommandOptions& options);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string text(const std::string& name, const std::string& fallback) const;
  // Numbers are finite (NaN and Inf are refused) and, where a range is given, within [low, high].
  double number(const std::string& name, double fallback) const;
  double number(const std::string& name, double fallback, double low, double high) const;
  int integer(const std::string& name, int fallback) const;
  int integer(const std::string& name, int fallback, int low, int high) const;
  // "a,b,c" or "axbxc" as numbers; `count` values expected (or 1 when allowOne).
  std::vector<double> numbers(const std::string& name, std::size_t count,
                              bool allowOne = false) const;
  std::vector<double> numbers(const std::string& name, std::size_t count, double low, double high,
                              bool allowOne = false) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
};

}  // namespace flowlens::cli
