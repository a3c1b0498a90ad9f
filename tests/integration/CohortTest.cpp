// flowlens-cli cohort end to end (issue 16): ten phantom cases in two groups that differ only in
// the peak velocity the phantom was written with (90 against 130 cm/s; every case its own noise
// seed), one broken case, a per-case override. The truth is the planted difference: peak speed
// must differ between the groups, the velocity noise (set by VENC and SNR alone) must not. SciPy
// recomputes every test from cases.csv. A run killed halfway and started again reuses the cases
// it finished.

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "TestSupport.h"

namespace fs = std::filesystem;
using namespace flowlens;

namespace {

using Table = std::vector<std::map<std::string, std::string>>;

// A CSV without quoted cells (what the cohort writes for these cases).
Table readCsv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> header;
  Table rows;
  const auto split = [](const std::string& text) {
    std::vector<std::string> cells;
    std::stringstream s(text);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (!text.empty() && text.back() == ',') cells.push_back("");
    return cells;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

std::map<std::string, std::string> comparisonOf(const Table& t, const std::string& metric) {
  for (const auto& r : t)
    if (r.at("metric") == metric) return r;
  ADD_FAILURE() << "no comparison of " << metric;
  return {};
}

// The cohort of a test, kPerGroup cases a group: the studies, the broken case and the manifest.
fs::path writeCohort(const test::TempDir& dir, int kPerGroup) {
  std::ofstream manifest(dir / "manifest.csv");
  manifest << "case_id,path,group,vortices.seed_fraction,pair\n";
  for (int i = 0; i < 2 * kPerGroup; ++i) {
    const bool fast = i % 2 == 1;
    const std::string id = (fast ? "fast" : "slow") + std::to_string(i / 2 + 1);
    EXPECT_EQ(test::runCli("phantom --out " + (dir / id).string() +
                           " --size 96x72x13 --spacing 3.4x3.4x4.4 --frames 10 --quiet"
                           " --peak-velocity " +
                           (fast ? "130" : "90") + " --seed " + std::to_string(i + 1)),
              0);
    // Subject n is scanned once slow and once fast: a pair for the agreement table.
    manifest << id << "," << id << "/dicom," << (fast ? "fast" : "slow")
             << (id == "slow2" ? ",0.45," : ",,") << "subject" << i / 2 + 1 << "\n";
  }
  fs::create_directories(dir / "broken");
  std::ofstream(dir / "broken" / "image.dcm") << "not a DICOM file";
  manifest << "broken,broken,slow,,\n";
  return dir / "manifest.csv";
}

}  // namespace

TEST(Cohort, FindsThePlantedDifferenceListsTheBrokenCaseAndResumesAfterAKill) {
  test::TempDir dir("cohort");
  constexpr int kPerGroup = 5;
  const fs::path manifest = writeCohort(dir, kPerGroup);
  const fs::path out = dir / "out";
  std::string output;
  // One bad case: the cohort completes, exit 1, the failure listed with its error.
  EXPECT_EQ(test::runCli("cohort " + manifest.string() + " --out " + out.string() +
                             " --jobs 2 --no-cache --quiet",
                         &output),
            1)
      << output;
  const Table failures = readCsv(out / "failures.csv");
  ASSERT_EQ(failures.size(), 1u) << output;
  EXPECT_EQ(failures[0].at("case_id"), "broken");
  EXPECT_NE(failures[0].at("error").find("no phase-contrast velocity images"), std::string::npos)
      << failures[0].at("error");
  const Table cases = readCsv(out / "cases.csv");
  ASSERT_EQ(cases.size(), std::size_t(2 * kPerGroup)) << output;
  for (const auto& c : cases) {
    // Each case's peak speed at about the speed it was written with: the largest of many
    // noisy voxels lies a few noise sigmas (4.4 cm/s) above it.
    const double written = c.at("group") == "fast" ? 130.0 : 90.0;
    const double peak = std::stod(c.at("peak_velocity_cm_per_s"));
    EXPECT_GT(peak, written - 5.0) << c.at("case_id");
    EXPECT_LT(peak, written + 25.0) << c.at("case_id");
  }
  // The override reached its case, and only it.
  EXPECT_NE(test::readFile(out / "cases/slow2/parameters.json").find("\"seed_fraction\": 0.45"),
            std::string::npos);
  EXPECT_EQ(test::readFile(out / "cases/slow1/parameters.json").find("\"seed_fraction\": 0.45"),
            std::string::npos);
  // The planted difference is found by both tests; the unchanged noise level differs by neither.
  const Table comparison = readCsv(out / "comparison.csv");
  const auto speed = comparisonOf(comparison, "peak_velocity_cm_per_s");
  EXPECT_LT(std::stod(speed.at("welch_p_holm")), 0.05);
  // 5 against 5, fully apart: U's smallest two-sided p, 2 / C(10, 5) (too large to survive
  // Holm over all metrics; docs/cohorts.md).
  EXPECT_NEAR(std::stod(speed.at("mann_whitney_p")), 2.0 / 252.0, 1e-12);
  EXPECT_EQ(speed.at("mann_whitney_method"), "exact distribution of U");
  const auto noise = comparisonOf(comparison, "velocity_noise_cm_per_s");
  EXPECT_GT(std::stod(noise.at("welch_p")), 0.05);
  EXPECT_GT(std::stod(noise.at("mann_whitney_p")), 0.05);
  // The agreement of the pairs: the bias is the mean of fast - slow over the subjects.
  double bias = 0.0;
  for (int n = 1; n <= kPerGroup; ++n) {
    const auto peakOf = [&](const std::string& id) {
      for (const auto& c : cases)
        if (c.at("case_id") == id) return std::stod(c.at("peak_velocity_cm_per_s"));
      return std::nan("");
    };
    bias += (peakOf("fast" + std::to_string(n)) - peakOf("slow" + std::to_string(n))) / kPerGroup;
  }
  bool agreementFound = false;
  for (const auto& r : readCsv(out / "agreement.csv"))
    if (r.at("metric") == "peak_velocity_cm_per_s") {
      agreementFound = true;
      EXPECT_EQ(r.at("pairs"), std::to_string(kPerGroup));
      EXPECT_NEAR(std::stod(r.at("bias_b_minus_a")), bias, 1e-9);
      EXPECT_LT(std::stod(r.at("icc_2_1")), 0.2) << "40 cm/s apart: no absolute agreement";
    }
  EXPECT_TRUE(agreementFound);
  // The cohort report: the failure, a box plot per metric, three curves, Bland-Altman plots;
  // Chromium loads it.
  const std::string report = test::readFile(out / "report.html");
  EXPECT_NE(report.find("<td>broken</td>"), std::string::npos);
  std::string dom;
  ASSERT_EQ(
      test::runCommand(test::headlessChromium(
                           dir / "profile", "--dump-dom file://" + (out / "report.html").string()) +
                           " 2>/dev/null",
                       &dom),
      0);
  const std::size_t metrics = cases.front().size() - 2;
  std::size_t plots = 0;
  for (auto at = dom.find("<svg "); at != std::string::npos; at = dom.find("<svg ", at + 1))
    ++plots;
  EXPECT_EQ(plots, metrics + 3 + metrics) << "box plots, curves, Bland-Altman plots";
  // Every figure as SciPy computes it from cases.csv.
  EXPECT_EQ(
      test::runCommand("/usr/bin/python3 " FLOWLENS_TEST_SCRIPTS "/check_cohort_statistics.py " +
                           out.string() + " 2>&1",
                       &output),
      0)
      << output;

  // Killed halfway (the whole process group, as a scheduler would), then run again: the
  // finished cases are reused as they are, the rest processed, the tables the same.
  const fs::path again = dir / "again";
  test::runCommand("setsid " FLOWLENS_CLI " cohort " + manifest.string() + " --out " +
                   again.string() + " --jobs 1 --no-cache --quiet > /dev/null 2>&1 & echo $! > " +
                   (dir / "pid").string());
  const std::string pid =
      test::readFile(dir / "pid").substr(0, test::readFile(dir / "pid").find('\n'));
  std::map<std::string, fs::file_time_type> finished;
  for (int wait = 0; wait < 600 && finished.size() < 3; ++wait) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    finished.clear();
    for (const auto& c : cases) {
      const fs::path m = again / "cases" / c.at("case_id") / "metrics.json";
      std::error_code ec;
      if (fs::exists(m, ec)) finished[c.at("case_id")] = fs::last_write_time(m, ec);
    }
  }
  ASSERT_GE(finished.size(), 3u);
  ASSERT_EQ(::kill(-std::stoi(pid), SIGKILL), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_LT(finished.size(), cases.size()) << "the run ended before it was killed";
  EXPECT_EQ(test::runCli("cohort " + manifest.string() + " --out " + again.string() +
                             " --jobs 2 --no-cache --quiet",
                         &output),
            1);
  int reused = 0;
  for (const auto& [id, time] : finished) {
    EXPECT_NE(output.find(id + ": reused"), std::string::npos) << id << "\n" << output;
    EXPECT_EQ(fs::last_write_time(again / "cases" / id / "metrics.json"), time) << id;
    ++reused;
  }
  EXPECT_NE(output.find("processed"), std::string::npos) << output;
  EXPECT_EQ(test::readFile(again / "cases.csv"), test::readFile(out / "cases.csv"));
  EXPECT_EQ(test::readFile(again / "comparison.csv"), test::readFile(out / "comparison.csv"));
  std::cout << reused << " cases reused after the kill\n";
}

// The same cohort as a snakemake workflow (Debian's snakemake, two cores) gives byte-identical
// tables to the built-in runner's, the broken case listed the same way.
TEST(Cohort, TheEmittedSnakemakeWorkflowWritesTheSameTables) {
  ASSERT_TRUE(test::toolAvailable("snakemake")) << "snakemake (.ci/install-deps.sh installs it)";
  test::TempDir dir("cohort-snakemake");
  const fs::path manifest = writeCohort(dir, 2);
  std::string output;
  EXPECT_EQ(test::runCli("cohort " + manifest.string() + " --out " + (dir / "builtin").string() +
                             " --jobs 2 --no-cache --quiet",
                         &output),
            1)
      << output;
  // Snakemake reads braces as wildcards: such a folder is refused, by name.
  EXPECT_EQ(test::runCli("cohort " + manifest.string() + " --out '" + (dir / "work{1}").string() +
                             "' --emit snakemake --no-cache",
                         &output),
            1);
  EXPECT_NE(output.find("holds a brace"), std::string::npos) << output;
  // A folder whose name holds a space and a quote: the Snakefile must quote them.
  const fs::path workflow = dir / "work flow's";
  ASSERT_EQ(test::runCli("cohort " + manifest.string() + " --out \"" + workflow.string() +
                             "\" --emit snakemake --no-cache",
                         &output),
            0)
      << output;
  EXPECT_FALSE(fs::exists(workflow / "cases.csv"));  // emitted, not run
  ASSERT_EQ(test::runCommand("cd \"" + workflow.string() +
                                 "\" && snakemake --snakefile Snakefile --cores 2 --quiet 2>&1",
                             &output),
            0)
      << output;
  for (const char* table : {"cases.csv", "comparison.csv", "failures.csv", "agreement.csv"}) {
    const std::string builtin = test::readFile(dir / "builtin" / table);
    EXPECT_FALSE(builtin.empty()) << table;
    EXPECT_EQ(test::readFile(workflow / table), builtin) << table;
  }
  EXPECT_TRUE(fs::exists(workflow / "report.html"));
  EXPECT_TRUE(fs::exists(workflow / "logs" / "slow1.log"));
  EXPECT_NE(test::readFile(workflow / "failures.csv").find("broken,slow"), std::string::npos);
}

// Issue 33's cohort: 4 + 4 small studies (64 x 48 x 20 voxels, 10 frames, VENC 150, SNR 20)
// whose written peak speeds differ by 40 cm/s. The peak velocity of each case reads what it
// was written with (within 10 %), the difference is found after Holm; with the same peak in
// both groups, none is.
TEST(Cohort, FourAgainstFourSmallStudiesFindAPlanted40CmSDifferenceAndNoneWhenEqual) {
  for (const bool planted : {true, false}) {
    test::TempDir dir(planted ? "cohort-planted" : "cohort-equal");
    std::ofstream manifest(dir / "manifest.csv");
    manifest << "case_id,path,group\n";
    std::map<std::string, double> written;
    for (int i = 0; i < 8; ++i) {
      const bool b = i % 2 == 1;
      const std::string id = std::string(b ? "b" : "a") + std::to_string(i / 2 + 1);
      written[id] = planted && b ? 104.0 : 64.0;
      ASSERT_EQ(test::runCli("phantom --out " + (dir / id).string() +
                             " --size 64x48x20 --frames 10 --venc 150 --snr 20 --quiet"
                             " --peak-velocity " +
                             std::to_string(written[id]) + " --seed " + std::to_string(i + 11)),
                0);
      manifest << id << "," << id << "/dicom," << (b ? "b" : "a") << "\n";
    }
    manifest.close();
    std::string output;
    ASSERT_EQ(test::runCli("cohort " + (dir / "manifest.csv").string() + " --out " +
                               (dir / "out").string() + " --jobs 2 --no-cache --quiet",
                           &output),
              0)
        << output;
    for (const auto& c : readCsv(dir / "out" / "cases.csv")) {
      const double truth = written.at(c.at("case_id"));
      EXPECT_NEAR(std::stod(c.at("peak_velocity_cm_per_s")), truth, 0.1 * truth) << c.at("case_id");
    }
    const auto speed =
        comparisonOf(readCsv(dir / "out" / "comparison.csv"), "peak_velocity_cm_per_s");
    std::cout << "[ score    ] " << (planted ? "40 cm/s apart" : "equal") << ": Welch p (Holm) "
              << speed.at("welch_p_holm") << "\n";
    if (planted)
      EXPECT_LT(std::stod(speed.at("welch_p_holm")), 0.05);
    else
      EXPECT_GT(std::stod(speed.at("welch_p")), 0.05);
  }
}
