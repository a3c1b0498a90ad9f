#pragma once
// A command-line option described once: its name, the type of its value, its default, its range
// or choices, its unit and what it means. Modules describe their options with it (render styles,
// cutaways, phantoms, import); flowlens-cli parses its command lines by these descriptions and
// prints its usage and the option tables of docs/cli.md from them, so that a default or a range
// is written in one place.

#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "flowlens/core/NumberText.h"

namespace flowlens {

enum class OptionType {
  Flag,        // --name, no value
  Number,      // a finite number within [low, high]
  Integer,     // a whole number within [low, high]
  Choice,      // one of `choices`
  ChoiceList,  // one to `count` of `choices`, comma-separated
  NumberList,  // `count` finite numbers within [low, high], "a,b,c" or "axbxc" (or one for all)
  Text,        // any text (a file, a UID), checked by `check` where given
};

struct OptionSpec {
  std::string name;  // without the leading "--"
  OptionType type = OptionType::Flag;
  std::string valueName;     // how the usage names the value: N, MM, FILE, L,P,S
  std::string defaultValue;  // "" : no default value; then `defaultRule` says what absence means
  std::string defaultRule;   // e.g. "the frame with the largest vortex volume"
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;
  std::size_t count = 1;   // NumberList: values expected; ChoiceList: at most
  bool oneForAll = false;  // NumberList: one value may stand for all `count`
  std::string unit;        // of the value: "cm/s", "mm", "degrees", "" for none
  std::string meaning;
  // A further check of the value text (e.g. L, P and S in some order); throws InputError.
  std::function<void(const std::string&)> check;
};

// Builders that keep the tables short. A default given as a number is written as
// shortestNumberText writes it.
OptionSpec flagOption(std::string name, std::string meaning);
OptionSpec numberOption(std::string name, std::string valueName, double defaultValue, double low,
                        double high, std::string unit, std::string meaning);
OptionSpec integerOption(std::string name, std::string valueName, long long defaultValue,
                         long long low, long long high, std::string unit, std::string meaning);
OptionSpec choiceOption(std::string name, std::vector<std::string> choices,
                        std::string defaultValue, std::string meaning);
OptionSpec textOption(std::string name, std::string valueName, std::string meaning);
// No default value: when the option is absent, `rule` applies ("" : the option is off).
OptionSpec withoutDefault(OptionSpec spec, std::string rule = "");

// Checks a value's text against the spec; throws InputError that names --name and says what is
// allowed.
void checkOptionValue(const OptionSpec& spec, const std::string& text);
// A NumberList's values (checked), `count` of them (one given for all is repeated).
std::vector<double> parseNumberList(const OptionSpec& spec, const std::string& text);
// A ChoiceList's names (checked).
std::vector<std::string> parseChoiceList(const OptionSpec& spec, const std::string& text);

// "0 to 1", "smart, constant or lic", "3 values from -1e+06 to 1e+06"; "" for flags and text.
std::string optionValidValues(const OptionSpec& spec);
// `--name VALUE` for the usage: VALUE is the choices (a|b|c) where they are few, else the
// default, else valueName.
std::string optionSynopsis(const OptionSpec& spec);
// The options as a Markdown table: option, default ("required" for those named in `required`),
// unit, valid values, meaning.
std::string optionTableMarkdown(const std::vector<OptionSpec>& specs,
                                const std::vector<std::string>& required = {});

// The options given on one command line, checked against their specs; what is not given reads
// as the spec's default. Modules turn these into their parameter structs (e.g.
// render::styleParametersFromOptions), so that the CLI only wires.
class OptionValues {
 public:
  explicit OptionValues(std::vector<OptionSpec> specs);

  // Checks the value (checkOptionValue) and keeps it; a later value of the same option wins.
  void set(const std::string& name, const std::string& text);
  bool has(const std::string& name) const { return given_.count(name) > 0; }
  const OptionSpec& spec(const std::string& name) const;
  const std::vector<OptionSpec>& specs() const { return specs_; }

  // The given value, else the default; an option with neither is a programming error
  // (std::logic_error): ask has() first.
  const std::string& text(const std::string& name) const;
  double number(const std::string& name) const;
  int integer(const std::string& name) const;
  std::vector<double> numbers(const std::string& name) const;
  std::vector<std::string> names(const std::string& name) const;

 private:
  std::vector<OptionSpec> specs_;
  std::map<std::string, std::string> given_;
};

}  // namespace flowlens
