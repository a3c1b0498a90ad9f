#include "CliArgs.h"

#include <sstream>

namespace flowlens::cli {

CliArgs::CliArgs(const std::vector<std::string>& args, const std::set<std::string>& valueOptions,
                 const std::set<std::string>& flags) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    } else if (valueOptions.count(name)) {
      if (i + 1 >= args.size()) throw UsageError("option --" + name + " needs a value");
      value = args[++i];
    }
    if (!valueOptions.count(name) && !flags.count(name)) {
      throw UsageError("unknown option --" + name);
    }
    values_[name] = value;
  }
}

std::string CliArgs::text(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

double CliArgs::number(const std::string& name, double fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  try {
    std::size_t used = 0;
    const double v = std::stod(it->second, &used);
    if (used != it->second.size()) throw std::invalid_argument("trailing characters");
    return v;
  } catch (const std::exception&) {
    throw UsageError("--" + name + " expects a number, got '" + it->second + "'");
  }
}

int CliArgs::integer(const std::string& name, int fallback) const {
  const double v = number(name, fallback);
  if (v != static_cast<int>(v)) throw UsageError("--" + name + " expects a whole number");
  return static_cast<int>(v);
}

std::vector<double> CliArgs::numbers(const std::string& name, std::size_t count,
                                     bool allowOne) const {
  std::string list = text(name, "");
  for (char& c : list) {
    if (c == 'x') c = ',';  // "192x144x26" and "192,144,26" mean the same
  }
  std::vector<double> out;
  std::stringstream in(list);
  std::string part;
  while (std::getline(in, part, ',')) {
    try {
      out.push_back(std::stod(part));
    } catch (const std::exception&) {
      throw UsageError("--" + name + ": '" + part + "' is not a number");
    }
  }
  if (out.size() != count && !(allowOne && out.size() == 1)) {
    throw UsageError("--" + name + " expects " + std::to_string(count) + " values" +
                     (allowOne ? " (or one)" : "") + ", got '" + text(name, "") + "'");
  }
  return out;
}

}  // namespace flowlens::cli
