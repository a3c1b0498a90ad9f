// flowlens-cli: the headless FlowLens product. Exit codes: 0 success, 1 bad or incomplete input
// (or an output location that cannot be used), 2 bad command line, 3 internal error or no
// OpenGL 4.5 context, 4 a PACS that cannot be reached or refuses, or a partial retrieve, 130
// cancelled.

#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "Commands.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/TerminalText.h"
#include "flowlens/render/GlContext.h"

namespace {

using Run = int (*)(const flowlens::cli::CommandLine&);

Run commandFunction(const std::string& command) {
  using namespace flowlens::cli;
  if (command == "phantom") return runPhantom;
  if (command == "info") return runInfo;
  if (command == "import") return runImport;
  if (command == "process") return runProcess;
  if (command == "render") return runRender;
  if (command == "parameters") return runParameters;
  if (command == "cohort") return runCohort;
  if (command == "regress") return runRegress;
  if (command == "report") return runReport;
  if (command == "pacs") return runPacs;
  if (command == "help") return runHelp;
  throw UsageError("unknown command '" + command + "'");
}

bool commandKnown(const std::string& command) {
  for (const auto& c : flowlens::cli::commands())
    if (c.name == command) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  using flowlens::cli::usageText;
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << usageText();
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    const Run run = commandFunction(command);
    // `flowlens-cli COMMAND --help` is `flowlens-cli help COMMAND`.
    for (const auto& a : args)
      if (a == "--help" || a == "-h") {
        std::cout << flowlens::cli::commandHelp(flowlens::cli::commandSpec(command));
        return 0;
      }
    return run(flowlens::cli::parseCommandLine(flowlens::cli::commandSpec(command), args));
  } catch (const flowlens::cli::UsageError& e) {
    std::cerr << "flowlens-cli: " << flowlens::terminalText(e.what()) << "\n";
    if (commandKnown(command))
      std::cerr << "(`flowlens-cli help " << command << "` lists its options)\n";
    else
      std::cerr << "\n" << usageText();
    return 2;
  } catch (const flowlens::InputError& e) {
    std::cerr << "flowlens-cli: error: " << flowlens::terminalText(e.what()) << "\n";
    return 1;
  } catch (const flowlens::NetworkError& e) {
    std::cerr << "flowlens-cli: error: " << flowlens::terminalText(e.what()) << "\n";
    return 4;
  } catch (const flowlens::CancelledError& e) {
    std::cerr << "flowlens-cli: " << e.what() << "\n";
    return 130;
  } catch (const std::filesystem::filesystem_error& e) {
    // A file or directory the run needed could not be read or written; what() names it.
    std::cerr << "flowlens-cli: error: " << flowlens::terminalText(e.what()) << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "flowlens-cli: error: the input needs more memory than this machine has\n";
    return 1;
  } catch (const flowlens::render::RenderError& e) {
    std::cerr << "flowlens-cli: rendering failed: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "flowlens-cli: internal error: " << flowlens::terminalText(e.what()) << "\n";
    return 3;
  }
}
