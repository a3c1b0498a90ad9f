#include "CliArgs.h"

#include <cmath>
#include <optional>
#include <sstream>

namespace flowlens::cli {
namespace {

// A whole string as a finite number, or nullopt.
std::optional<double> parseNumber(const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string shortest(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void requireRange(const std::string& name, double v, double low, double high) {
  if (v < low || v > high)
    throw UsageError("--" + name + " must be from " + shortest(low) + " to " + shortest(high) +
                     ", got " + shortest(v));
}

}  // namespace

CliArgs::CliArgs(const std::vector<std::string>& args, const CommandOptions& options) {
  const auto& valueOptions = options.values;
  const auto& flags = options.flags;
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
  if (const auto v = parseNumber(it->second)) return *v;
  throw UsageError("--" + name + " expects a finite number, got '" + it->second + "'");
}

double CliArgs::number(const std::string& name, double fallback, double low, double high) const {
  const double v = number(name, fallback);
  requireRange(name, v, low, high);
  return v;
}

int CliArgs::integer(const std::string& name, int fallback) const {
  const double v = number(name, fallback);
  if (std::abs(v) > 2e9 || v != std::floor(v))
    throw UsageError("--" + name + " expects a whole number, got '" + text(name, "") + "'");
  return static_cast<int>(v);
}

int CliArgs::integer(const std::string& name, int fallback, int low, int high) const {
  const int v = integer(name, fallback);
  requireRange(name, v, low, high);
  return v;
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
    const auto v = parseNumber(part);
    if (!v) throw UsageError("--" + name + ": '" + part + "' is not a finite number");
    out.push_back(*v);
  }
  if (out.size() != count && !(allowOne && out.size() == 1)) {
    throw UsageError("--" + name + " expects " + std::to_string(count) + " values" +
                     (allowOne ? " (or one)" : "") + ", got '" + text(name, "") + "'");
  }
  return out;
}

std::vector<double> CliArgs::numbers(const std::string& name, std::size_t count, double low,
                                     double high, bool allowOne) const {
  auto out = numbers(name, count, allowOne);
  for (double v : out) requireRange(name, v, low, high);
  return out;
}

}  // namespace flowlens::cli
