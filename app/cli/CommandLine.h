#pragma once
// The commands of flowlens-cli and their options: the one table from which the command lines
// are parsed (with CLI11), the usage text is printed and docs/cli.md's option tables are made
// (`flowlens-cli help COMMAND --markdown`). The options themselves are described where their
// defaults live: render/RenderOptions.h, review/CaseRenderOptions.h, pipeline/PhantomOptions.h,
// dicom/ImportCommandOptions.h and process' parameter schema.

#include <string>
#include <vector>

#include "flowlens/core/Error.h"
#include "flowlens/core/OptionSpec.h"

namespace flowlens::cli {

// Thrown for a malformed command line; the CLI prints it with the usage and exits 2.
struct UsageError : Error {
  using Error::Error;
};

struct CommandSpec {
  std::string name;
  std::string operands;  // as the usage writes them: "DIR", "INPUT...", "" for none
  std::size_t minOperands = 0, maxOperands = 0;
  std::vector<std::string> required;  // options that must be given, e.g. "out"
  std::string summary;                // what it does, for the usage
  std::vector<OptionSpec> options;    // its own, in the order the usage lists them
  // process: also every option of the parameter schema (docs/parameters.md lists them).
  bool parameterOptions = false;
};

// Every command, in the order of the usage text.
const std::vector<CommandSpec>& commands();
// The command of that name; UsageError for another.
const CommandSpec& commandSpec(const std::string& name);
// All the options a command accepts: its own and, for process, the schema's.
std::vector<OptionSpec> acceptedOptions(const CommandSpec& command);

struct CommandLine {
  std::vector<std::string> operands;
  OptionValues options;
};
// Parses one command's arguments (after the command name): --name VALUE, --name=VALUE, flags,
// operands, "--" before operands that start with "--". Every value is checked against its
// spec; a later value of an option replaces an earlier one. Throws UsageError naming the option.
CommandLine parseCommandLine(const CommandSpec& command, const std::vector<std::string>& args);

// The usage of every command, as `flowlens-cli --help` prints it.
std::string usageText();
// One command's usage and its options with their defaults and valid values.
std::string commandHelp(const CommandSpec& command);
// One command's options as docs/cli.md holds them (a Markdown table).
std::string commandOptionsMarkdown(const CommandSpec& command);

}  // namespace flowlens::cli
