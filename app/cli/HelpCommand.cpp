// flowlens-cli help: the usage, or one command's options (as text or as docs/cli.md's table).

#include <iostream>

#include "Commands.h"

namespace flowlens::cli {

int runHelp(const CommandLine& line) {
  const bool markdown = line.options.has("markdown");
  if (line.operands.empty()) {
    if (markdown) throw UsageError("help --markdown needs a COMMAND");
    std::cout << usageText();
    return 0;
  }
  const CommandSpec& command = commandSpec(line.operands.front());
  std::cout << (markdown ? commandOptionsMarkdown(command) : commandHelp(command));
  return 0;
}

}  // namespace flowlens::cli
