#pragma once
// Regression testing of one case against a baseline (docs/regression.md): a baseline folder
// holds what a process run of the case gave (its metrics, parameters, vessel mask and the
// velocity of its frame of peak kinetic energy) and the content hashes of the input files it was
// made from. A new run is compared with it: the input (a baseline made from other files is
// stale), the parameters, every cohort metric within its tolerance, and the fields within
// stated norms. Each comparison is one check, as a JUnit test case.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace flowlens::qa {

// |new - baseline| <= absolute + relative |baseline|.
struct Tolerance {
  double absolute = 0.0;
  double relative = 0.0;
};

struct RegressionTolerances {
  Tolerance metrics{1e-9, 1e-6};               // every metric without its own
  std::map<std::string, Tolerance> perMetric;  // by case metric name (pipeline/CaseMetrics.h)
  double minVesselDice = 0.999;                // the vessel masks' Dice overlap
  double maxVelocityRmsCmS = 0.05;             // RMS of |v_new - v_baseline| in either mask, cm/s
  double maxVelocityDifferenceCmS = 1.0;       // the largest |v_new - v_baseline| there, cm/s
};

// The defaults above, changed by a JSON file of the form in docs/regression.md; InputError names
// the file and key of anything else.
RegressionTolerances readTolerances(const std::filesystem::path& file);
nlohmann::json toJson(const RegressionTolerances& tolerances);

struct RegressionCheck {
  std::string kind;  // "input", "parameters", "metric", "field", "image"
  std::string name;  // e.g. "peak_velocity_cm_per_s", "vessel mask"
  bool passed = true;
  std::string message;  // what was compared, with both values
};

// The baseline folder's layout: the one place that names its files.
struct BaselineLayout {
  std::filesystem::path root;
  std::filesystem::path description() const { return root / "baseline.json"; }
  // The team's own tolerances, kept with the baseline (optional; docs/regression.md).
  std::filesystem::path tolerances() const { return root / "tolerances.json"; }
  // A render of the case (optional: written when one could be made).
  std::filesystem::path image() const { return root / "render.png"; }
  std::filesystem::path caseFile(const std::string& name) const { return root / "case" / name; }
};

// Writes a baseline of `result` (a process output of `input`) into `baseline`, atomically,
// replacing an earlier baseline (never another folder: StagedDirectory's rules) but keeping its
// tolerances.json.
void writeBaseline(const std::filesystem::path& baseline, const std::filesystem::path& input,
                   const std::filesystem::path& result,
                   const std::optional<std::filesystem::path>& image);

// The parameters a baseline was made with (its parameters.json); InputError when `baseline`
// holds no baseline.
nlohmann::json baselineParameters(const std::filesystem::path& baseline);

// Compares `result` (a process output of `input`) with the baseline, and `image` (the same
// render of it) with the baseline's image by io::imageDifference when the baseline has one
// (no image then fails that check).
std::vector<RegressionCheck> compareWithBaseline(const std::filesystem::path& baseline,
                                                 const std::filesystem::path& input,
                                                 const std::filesystem::path& result,
                                                 const std::optional<std::filesystem::path>& image,
                                                 const RegressionTolerances& tolerances);

// A JUnit XML report (one testsuite, a testcase per check, a failure element for each that
// failed) and a plain-text one (every failure, then a count).
std::string junitXml(const std::vector<RegressionCheck>& checks, const std::string& suite,
                     double seconds);
std::string regressionSummary(const std::vector<RegressionCheck>& checks);

}  // namespace flowlens::qa
