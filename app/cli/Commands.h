#pragma once
// The flowlens-cli subcommands. Each returns the process exit code and throws UsageError,
// InputError or CancelledError, which main() maps to exit codes (docs/cli.md).

#include <string>
#include <vector>

namespace flowlens::cli {

int runPhantom(const std::vector<std::string>& args);
int runInfo(const std::vector<std::string>& args);
int runImport(const std::vector<std::string>& args);
int runProcess(const std::vector<std::string>& args);
int runRender(const std::vector<std::string>& args);
int runParameters(const std::vector<std::string>& args);
int runCohort(const std::vector<std::string>& args);
int runRegress(const std::vector<std::string>& args);
int runReport(const std::vector<std::string>& args);

}  // namespace flowlens::cli
