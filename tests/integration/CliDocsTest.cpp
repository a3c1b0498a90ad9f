// docs/cli.md and the usage text say what each command accepts, as the command table
// (app/cli/CommandLine.h) parses it: every command's section holds its option table (names,
// defaults, units, valid values), mentions no option the command refuses, and the usage lists
// exactly the accepted options.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "CommandLine.h"
#include "TestSupport.h"
#include "flowlens/pipeline/CaseMetrics.h"

namespace {

std::set<std::string> optionsIn(const std::string& text) {
  static const std::regex option("--([a-z0-9][a-z0-9-]*)");
  std::set<std::string> found;
  for (std::sregex_iterator it(text.begin(), text.end(), option), end; it != end; ++it)
    found.insert((*it)[1]);
  return found;
}

std::set<std::string> accepted(const flowlens::cli::CommandSpec& command) {
  std::set<std::string> all;
  for (const auto& o : flowlens::cli::acceptedOptions(command)) all.insert(o.name);
  return all;
}

// The text of each "## `command`" section of docs/cli.md, without headings and comments; ""
// holds what precedes the first section (options said there apply to every command).
std::map<std::string, std::string> docSections() {
  std::ifstream in(std::string(FLOWLENS_SOURCE_DIR) + "/docs/cli.md");
  EXPECT_TRUE(in.good());
  std::map<std::string, std::string> sections;
  static const std::regex commandHeading("^## `([a-z]+)`.*");
  std::string line, current;
  bool inCommand = true;  // the preamble
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, commandHeading)) {
      current = m[1];
      inCommand = true;
    } else if (line.rfind("## ", 0) == 0) {
      inCommand = false;  // a section about all commands (exit codes, ...): no options listed
    } else if (line.rfind("#", 0) != 0 && line.rfind("<!--", 0) != 0 && inCommand) {
      sections[current] += line + "\n";
    }
  }
  return sections;
}

// The block of each command in `flowlens-cli --help` (it starts with "  command ").
std::map<std::string, std::string> usageBlocks() {
  std::string usage;
  EXPECT_EQ(flowlens::test::runCli("--help", &usage), 0);
  std::map<std::string, std::string> blocks;
  std::istringstream in(usage);
  std::string line, current;
  static const std::regex commandLine("^  ([a-z]+) .*");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, commandLine)) current = m[1];
    if (!current.empty()) blocks[current] += line + "\n";
  }
  return blocks;
}

}  // namespace

TEST(CliDocs, EachCommandsSectionHoldsItsOptionTable) {
  const auto sections = docSections();
  for (const auto& command : flowlens::cli::commands()) {
    ASSERT_TRUE(sections.count(command.name)) << "docs/cli.md has no section for " << command.name;
    const std::string table = flowlens::cli::commandOptionsMarkdown(command);
    EXPECT_NE(sections.at(command.name).find(table), std::string::npos)
        << "docs/cli.md, section `" << command.name << "`, must hold the table of `flowlens-cli "
        << "help " << command.name << " --markdown` (python3 docs/refresh_cli_tables.py):\n"
        << table;
  }
  EXPECT_EQ(sections.size(), flowlens::cli::commands().size() + 1)
      << "docs/cli.md documents a command the CLI does not have";
}

TEST(CliDocs, DocsMentionOnlyAcceptedOptionsAndTheUsageListsThemAll) {
  const auto sections = docSections();
  const auto usage = usageBlocks();
  std::set<std::string> acceptedBySome;
  for (const auto& command : flowlens::cli::commands()) {
    const auto options = accepted(command);
    acceptedBySome.insert(options.begin(), options.end());
    ASSERT_TRUE(sections.count(command.name)) << command.name;
    for (const auto& o : optionsIn(sections.at(command.name)))
      EXPECT_TRUE(options.count(o) || o == "help")  // every command takes --help (main.cpp)
          << "docs/cli.md, section `" << command.name << "` names --" << o << ", which "
          << command.name << " does not accept";
    ASSERT_TRUE(usage.count(command.name)) << "the usage text has no block for " << command.name;
    EXPECT_EQ(optionsIn(usage.at(command.name)), options) << "usage of " << command.name;
  }
  for (const auto& o : optionsIn(sections.count("") ? sections.at("") : ""))
    EXPECT_TRUE(acceptedBySome.count(o))
        << "docs/cli.md's preamble names --" << o << ", which no command accepts";
}

TEST(CliDocs, HelpMarkdownPrintsTheTable) {
  std::string printed;
  ASSERT_EQ(flowlens::test::runCli("help render --markdown", &printed), 0);
  EXPECT_EQ(printed, flowlens::cli::commandOptionsMarkdown(flowlens::cli::commandSpec("render")));
}

TEST(CliDocs, ParametersDocIsTheSchemasTable) {
  std::string table;
  ASSERT_EQ(flowlens::test::runCli("parameters", &table), 0);
  std::ifstream in(std::string(FLOWLENS_SOURCE_DIR) + "/docs/parameters.md");
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  ASSERT_GE(text.size(), table.size());
  EXPECT_EQ(text.substr(text.size() - table.size()), table)
      << "docs/parameters.md must end with the output of `flowlens-cli parameters`";
  EXPECT_NE(table.find("`vortices.false_alarm_rate`"), std::string::npos);
}

TEST(CliDocs, CohortsDocListsEveryCohortMetricAsTheCodeDescribesIt) {
  const std::string doc =
      flowlens::test::readFile(std::string(FLOWLENS_SOURCE_DIR) + "/docs/cohorts.md");
  for (const auto& line : flowlens::pipeline::caseMetricDescriptions()) {
    const auto colon = line.find(": ");
    const std::string row = "| `" + line.substr(0, colon) + "` | " + line.substr(colon + 2) + " |";
    EXPECT_NE(doc.find(row), std::string::npos) << "docs/cohorts.md has no row " << row;
  }
}
