#include "CommandLine.h"

#include <CLI/CLI.hpp>
#include <map>
#include <sstream>

#include "flowlens/pipeline/ParameterSchema.h"

namespace flowlens::cli {
namespace {

constexpr std::size_t kUsageWidth = 98;  // columns

// Words wrapped to `width` columns: the first line indented by `indent` spaces, the others by
// `nextIndent`.
std::string wrapped(const std::vector<std::string>& words, std::size_t indent, std::size_t width,
                    std::size_t nextIndent) {
  std::string text, line;
  std::size_t lineIndent = indent;
  for (const auto& word : words) {
    if (!line.empty() && lineIndent + line.size() + 1 + word.size() > width) {
      text += std::string(lineIndent, ' ') + line + "\n";
      line.clear();
      lineIndent = nextIndent;
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) text += std::string(lineIndent, ' ') + line + "\n";
  return text;
}

std::string wrapped(const std::vector<std::string>& words, std::size_t indent, std::size_t width) {
  return wrapped(words, indent, width, indent);
}

std::vector<std::string> wordsOf(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool isRequired(const CommandSpec& command, const std::string& option) {
  for (const auto& r : command.required)
    if (r == option) return true;
  return false;
}

// "  render INPUT... --out FILE.png [--style ...] ...": the command, its operands, its required
// options and the others in brackets, wrapped.
std::string synopsis(const CommandSpec& command) {
  std::vector<std::string> words = {command.name};
  if (!command.operands.empty()) words.push_back(command.operands);
  const auto options = acceptedOptions(command);
  for (const auto& o : options)
    if (isRequired(command, o.name)) words.push_back(optionSynopsis(o));
  for (const auto& o : options)
    if (!isRequired(command, o.name)) words.push_back("[" + optionSynopsis(o) + "]");
  // A bracketed option is one word: its spaces must not break the line.
  for (auto& w : words)
    for (char& c : w)
      if (c == ' ') c = '\x1f';
  std::string text = wrapped(words, 2, kUsageWidth, 10);
  for (char& c : text)
    if (c == '\x1f') c = ' ';
  return text;
}

}  // namespace

const CommandSpec& commandSpec(const std::string& name) {
  for (const auto& c : commands())
    if (c.name == name) return c;
  throw UsageError("unknown command '" + name + "'");
}

std::vector<OptionSpec> acceptedOptions(const CommandSpec& command) {
  std::vector<OptionSpec> all = command.options;
  if (command.parameterOptions)
    for (auto& o : pipeline::parameterCommandOptions()) all.push_back(std::move(o));
  return all;
}

CommandLine parseCommandLine(const CommandSpec& command, const std::vector<std::string>& args) {
  CLI::App app("", "flowlens-cli " + command.name);
  app.set_help_flag();  // --help is ours (main), not CLI11's
  const auto specs = acceptedOptions(command);
  std::map<std::string, std::string> values;
  std::map<std::string, bool> flags;
  for (const auto& spec : specs) {
    const std::string option = "--" + spec.name;
    if (spec.type == OptionType::Flag) {
      app.add_flag(option, flags[spec.name], spec.meaning);
    } else {
      app.add_option(option, values[spec.name], spec.meaning)
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
          ->type_name(spec.valueName);
    }
  }
  std::vector<std::string> operands;
  app.add_option("operands", operands)->expected(0, -1);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them back to front
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw UsageError(command.name + ": " + e.what());
  }
  CommandLine line{operands, OptionValues(specs)};
  try {
    for (const auto& spec : specs) {
      const std::string option = "--" + spec.name;
      if (app.count(option) == 0) continue;
      line.options.set(spec.name, spec.type == OptionType::Flag ? "" : values[spec.name]);
    }
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  for (const auto& r : command.required)
    if (!line.options.has(r))
      throw UsageError(command.name + " needs " + optionSynopsis(line.options.spec(r)));
  const std::size_t n = line.operands.size();
  if (n < command.minOperands || n > command.maxOperands) {
    const std::string wanted = command.maxOperands == 0                     ? "no operands"
                               : command.minOperands == command.maxOperands ? command.operands
                               : command.minOperands == 0 ? "at most " + command.operands
                                                          : command.operands;
    throw UsageError(command.name + " takes " + wanted + ", got " + std::to_string(n) + " operand" +
                     (n == 1 ? "" : "s"));
  }
  return line;
}

std::string usageText() {
  std::string text = "usage: flowlens-cli <command> [options]\n\ncommands:\n";
  for (const auto& c : commands())
    text += synopsis(c) + wrapped(wordsOf(c.summary), 6, kUsageWidth);
  return text +
         "\n`flowlens-cli help COMMAND` lists a command's options with their defaults and valid "
         "values.\n";
}

std::string commandHelp(const CommandSpec& command) {
  std::string text =
      "usage:\n" + synopsis(command) + wrapped(wordsOf(command.summary), 6, kUsageWidth);
  text += "\noptions:\n";
  for (const auto& o : acceptedOptions(command)) {
    text += "  --" + o.name + (o.type == OptionType::Flag ? "" : " " + o.valueName) + "\n";
    std::string detail = o.meaning;
    const std::string unit = o.unit.empty() ? "" : " " + o.unit;
    if (!o.defaultValue.empty())
      detail += "; default " + o.defaultValue + unit;
    else if (!o.defaultRule.empty())
      detail += "; default " + o.defaultRule + (unit.empty() ? "" : ";" + unit);
    else if (!unit.empty())
      detail += "; in" + unit;
    const std::string valid = optionValidValues(o);
    if (!valid.empty()) detail += "; " + valid;
    text += wrapped(wordsOf(detail), 6, kUsageWidth);
  }
  return text;
}

std::string commandOptionsMarkdown(const CommandSpec& command) {
  return optionTableMarkdown(command.options, command.required);
}

}  // namespace flowlens::cli
