// docs/cli.md and the usage text list exactly the options each command accepts (the parser's
// table, app/cli/CommandOptions.h).

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "CommandOptions.h"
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

std::set<std::string> accepted(const flowlens::cli::CommandOptions& o) {
  std::set<std::string> all = o.values;
  all.insert(o.flags.begin(), o.flags.end());
  return all;
}

// The text of each "## `command`" section of docs/cli.md; "" holds what precedes the first
// section (options said there apply to every command).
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
    } else if (line.rfind("#", 0) != 0 && inCommand) {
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

TEST(CliDocs, DocsAndUsageListExactlyTheAcceptedOptions) {
  const auto sections = docSections();
  const auto common = optionsIn(sections.count("") ? sections.at("") : "");
  const auto usage = usageBlocks();
  for (const auto& [command, options] : flowlens::cli::commandOptions()) {
    ASSERT_TRUE(sections.count(command)) << "docs/cli.md has no section for " << command;
    auto documented = optionsIn(sections.at(command));
    documented.insert(common.begin(), common.end());
    EXPECT_EQ(documented, accepted(options)) << "docs/cli.md, section `" << command << "`";
    ASSERT_TRUE(usage.count(command)) << "the usage text has no block for " << command;
    EXPECT_EQ(optionsIn(usage.at(command)), accepted(options)) << "usage of " << command;
  }
  EXPECT_EQ(sections.size(), flowlens::cli::commandOptions().size() + 1)
      << "docs/cli.md documents a command the CLI does not have";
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
