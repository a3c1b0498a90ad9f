#include "flowlens/core/OptionSpec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "flowlens/core/Error.h"

namespace flowlens {
namespace {

// A whole string as a finite number, or nullopt.
std::optional<double> parseFinite(const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::vector<std::string> splitAt(std::string text, const std::string& separators) {
  for (char& c : text)
    if (separators.find(c) != std::string::npos) c = ',';
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  return parts;
}

std::string joinedChoices(const std::vector<std::string>& choices, const std::string& last) {
  std::string out;
  for (std::size_t i = 0; i < choices.size(); ++i)
    out += (i == 0 ? "" : i + 1 == choices.size() ? " " + last + " " : ", ") + choices[i];
  return out;
}

bool isChoice(const OptionSpec& spec, const std::string& value) {
  for (const auto& c : spec.choices)
    if (c == value) return true;
  return false;
}

bool bounded(const OptionSpec& spec) { return std::isfinite(spec.low) || std::isfinite(spec.high); }

std::string rangeText(const OptionSpec& spec) {
  if (std::isfinite(spec.low) && std::isfinite(spec.high))
    return shortestNumberText(spec.low) + " to " + shortestNumberText(spec.high);
  if (std::isfinite(spec.low)) return "at least " + shortestNumberText(spec.low);
  if (std::isfinite(spec.high)) return "at most " + shortestNumberText(spec.high);
  return "any";
}

void requireInRange(const OptionSpec& spec, double v) {
  if (v < spec.low || v > spec.high)
    throw InputError("--" + spec.name + " must be from " + shortestNumberText(spec.low) + " to " +
                     shortestNumberText(spec.high) + ", got " + shortestNumberText(v));
}

// A usage line holds at most this much of an option's choices.
constexpr std::size_t kLongestChoiceSynopsis = 64;

}  // namespace

OptionSpec flagOption(std::string name, std::string meaning) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionType::Flag;
  s.meaning = std::move(meaning);
  return s;
}

OptionSpec numberOption(std::string name, std::string valueName, double defaultValue, double low,
                        double high, std::string unit, std::string meaning) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionType::Number;
  s.valueName = std::move(valueName);
  s.defaultValue = shortestNumberText(defaultValue);
  s.low = low;
  s.high = high;
  s.unit = std::move(unit);
  s.meaning = std::move(meaning);
  return s;
}

OptionSpec integerOption(std::string name, std::string valueName, long long defaultValue,
                         long long low, long long high, std::string unit, std::string meaning) {
  OptionSpec s = numberOption(std::move(name), std::move(valueName), 0, static_cast<double>(low),
                              static_cast<double>(high), std::move(unit), std::move(meaning));
  s.type = OptionType::Integer;
  s.defaultValue = std::to_string(defaultValue);
  return s;
}

OptionSpec choiceOption(std::string name, std::vector<std::string> choices,
                        std::string defaultValue, std::string meaning) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionType::Choice;
  s.valueName = "NAME";
  s.choices = std::move(choices);
  s.defaultValue = std::move(defaultValue);
  s.meaning = std::move(meaning);
  return s;
}

OptionSpec textOption(std::string name, std::string valueName, std::string meaning) {
  OptionSpec s;
  s.name = std::move(name);
  s.type = OptionType::Text;
  s.valueName = std::move(valueName);
  s.meaning = std::move(meaning);
  return s;
}

OptionSpec withoutDefault(OptionSpec spec, std::string rule) {
  spec.defaultValue.clear();
  spec.defaultRule = std::move(rule);
  return spec;
}

void checkOptionValue(const OptionSpec& spec, const std::string& text) {
  const std::string option = "--" + spec.name;
  switch (spec.type) {
    case OptionType::Flag:
    case OptionType::Text:
      break;
    case OptionType::Number:
    case OptionType::Integer: {
      const auto v = parseFinite(text);
      if (!v) throw InputError(option + " expects a finite number, got '" + text + "'");
      if (spec.type == OptionType::Integer && *v != std::floor(*v))
        throw InputError(option + " expects a whole number, got '" + text + "'");
      requireInRange(spec, *v);
      break;
    }
    case OptionType::Choice:
      if (!isChoice(spec, text))
        throw InputError(option + " must be " + joinedChoices(spec.choices, "or") + ", got '" +
                         text + "'");
      break;
    case OptionType::ChoiceList:
      parseChoiceList(spec, text);
      break;
    case OptionType::NumberList:
      parseNumberList(spec, text);
      break;
  }
  if (spec.check) spec.check(text);
}

std::vector<double> parseNumberList(const OptionSpec& spec, const std::string& text) {
  std::vector<double> values;
  for (const auto& part : splitAt(text, "x,")) {
    const auto v = parseFinite(part);
    if (!v) throw InputError("--" + spec.name + ": '" + part + "' is not a finite number");
    requireInRange(spec, *v);
    values.push_back(*v);
  }
  if (spec.oneForAll && values.size() == 1) values.assign(spec.count, values.front());
  if (values.size() != spec.count)
    throw InputError("--" + spec.name + " expects " + std::to_string(spec.count) + " values" +
                     (spec.oneForAll ? " (or one)" : "") + ", got '" + text + "'");
  return values;
}

std::vector<std::string> parseChoiceList(const OptionSpec& spec, const std::string& text) {
  const auto names = splitAt(text, ",");
  for (const auto& name : names)
    if (!isChoice(spec, name))
      throw InputError("--" + spec.name + ": '" + name + "' is not " +
                       joinedChoices(spec.choices, "or"));
  if (names.empty() || names.size() > spec.count)
    throw InputError("--" + spec.name + ": one to " + std::to_string(spec.count) +
                     " names, comma-separated");
  return names;
}

std::string optionValidValues(const OptionSpec& spec) {
  switch (spec.type) {
    case OptionType::Flag:
    case OptionType::Text:
      return "";
    case OptionType::Number:
      return rangeText(spec);
    case OptionType::Integer:
      return "whole, " + rangeText(spec);
    case OptionType::Choice:
      return joinedChoices(spec.choices, "or");
    case OptionType::ChoiceList:
      return "1 to " + std::to_string(spec.count) + " of " + joinedChoices(spec.choices, "and");
    case OptionType::NumberList:
      return std::to_string(spec.count) + (spec.oneForAll ? " (or 1)" : "") + " values" +
             (bounded(spec) ? ", each " + rangeText(spec) : "");
  }
  return "";
}

std::string optionSynopsis(const OptionSpec& spec) {
  const std::string option = "--" + spec.name;
  if (spec.type == OptionType::Flag) return option;
  std::string value;
  if (spec.type == OptionType::Choice) {
    for (const auto& c : spec.choices) value += (value.empty() ? "" : "|") + c;
    if (value.size() > kLongestChoiceSynopsis) value = spec.valueName;  // the help lists them
  } else {
    value = spec.defaultValue.empty() ? spec.valueName : spec.defaultValue;
  }
  if (!spec.unit.empty()) value += " (" + spec.unit + ")";
  return option + " " + value;
}

std::string optionTableMarkdown(const std::vector<OptionSpec>& specs,
                                const std::vector<std::string>& required) {
  // A '|' inside a cell, even in code, ends the cell unless escaped.
  const auto cell = [](std::string text) {
    for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2))
      text.replace(at, 1, "\\|");
    return text;
  };
  std::ostringstream out;
  out << "| option | default | unit | valid values | meaning |\n|---|---|---|---|---|\n";
  for (const auto& s : specs) {
    const std::string option =
        "`--" + s.name + (s.type == OptionType::Flag ? "" : " " + s.valueName) + "`";
    const bool isRequired = std::find(required.begin(), required.end(), s.name) != required.end();
    const std::string def = isRequired                   ? "required"
                            : s.type == OptionType::Flag ? "off"
                            : !s.defaultValue.empty()    ? "`" + s.defaultValue + "`"
                            : !s.defaultRule.empty()     ? s.defaultRule
                                                         : "none";
    out << "| " << cell(option) << " | " << cell(def) << " | " << s.unit << " | "
        << cell(optionValidValues(s)) << " | " << cell(s.meaning) << " |\n";
  }
  return out.str();
}

}  // namespace flowlens

namespace flowlens {

OptionValues::OptionValues(std::vector<OptionSpec> specs) : specs_(std::move(specs)) {}

const OptionSpec& OptionValues::spec(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return s;
  throw std::logic_error("no option --" + name + " in this command's table");
}

void OptionValues::set(const std::string& name, const std::string& text) {
  checkOptionValue(spec(name), text);
  given_[name] = text;
}

const std::string& OptionValues::text(const std::string& name) const {
  const auto it = given_.find(name);
  if (it != given_.end()) return it->second;
  const OptionSpec& s = spec(name);
  if (s.defaultValue.empty() && s.type != OptionType::Text)
    throw std::logic_error("--" + name + " has no default and was not given");
  return s.defaultValue;
}

double OptionValues::number(const std::string& name) const { return std::stod(text(name)); }

int OptionValues::integer(const std::string& name) const {
  return static_cast<int>(std::llround(std::stod(text(name))));
}

std::vector<double> OptionValues::numbers(const std::string& name) const {
  return parseNumberList(spec(name), text(name));
}

std::vector<std::string> OptionValues::names(const std::string& name) const {
  return parseChoiceList(spec(name), text(name));
}

}  // namespace flowlens
