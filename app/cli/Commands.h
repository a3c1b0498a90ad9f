#pragma once
// The flowlens-cli subcommands, each given its parsed command line (CommandLine.h). Each returns
// the process exit code and throws UsageError, InputError or CancelledError, which main() maps
// to exit codes (docs/cli.md).

#include "CommandLine.h"

namespace flowlens::cli {

int runPhantom(const CommandLine& line);
int runInfo(const CommandLine& line);
int runImport(const CommandLine& line);
int runProcess(const CommandLine& line);
int runRender(const CommandLine& line);
int runParameters(const CommandLine& line);
int runCohort(const CommandLine& line);
int runRegress(const CommandLine& line);
int runReport(const CommandLine& line);
int runPacs(const CommandLine& line);
int runHelp(const CommandLine& line);

}  // namespace flowlens::cli
