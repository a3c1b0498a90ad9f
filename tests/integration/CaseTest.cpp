// The case API without files: typed results in memory, a rerun of only the stages whose
// parameters changed, cancellation that keeps the previous results, and stage keys that follow
// each parameter's stage in the schema.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "TestSupport.h"
#include "flowlens/core/Error.h"
#include "flowlens/pipeline/Case.h"

using namespace flowlens;
using namespace flowlens::pipeline;

namespace {

// A small arch phantom (the CLI's writer): 48 x 56 x 14 voxels of 2.5 mm, 8 frames.
std::filesystem::path archStudy(const test::TempDir& dir) {
  std::string log;
  EXPECT_EQ(test::runCli("phantom --out " + (dir / "ph").string() +
                             " --size 48x56x14 --spacing 2.5x2.5x2.5 --frames 8 --snr 20 --quiet",
                         &log),
            0)
      << log;
  return dir / "ph" / "dicom";
}

// A parameter changed to another valid value: a number moved inside its range, a boolean
// negated, a choice changed, a nullable number set.
nlohmann::json changedValue(const ParameterSpec& s, const CaseParameters& p) {
  const nlohmann::json v = s.get(p);
  switch (s.kind) {
    case ParameterKind::Boolean:
      return !v.get<bool>();
    case ParameterKind::Choice:
      for (const auto& c : s.choices)
        if (c != v.get<std::string>()) return c;
      return v;
    case ParameterKind::Number:
    case ParameterKind::Integer: {
      const auto& r = *s.range;
      const double from = v.is_null() ? (std::isfinite(r.low) ? r.low : r.high) : v.get<double>();
      for (const double x :
           {from + 1.0, from - 1.0, from * 1.5, from * 0.5, from + 0.01, from - 0.01}) {
        if (x != from && r.contains(x) && (s.kind == ParameterKind::Number || x == std::floor(x)))
          return x;
      }
      return v;
    }
    default:
      return v;
  }
}

}  // namespace

TEST(Case, RunsInMemoryAndRerunsOnlyTheStagesThatChanged) {
  test::TempDir dir("case-api");
  const auto input = archStudy(dir);
  Case c(input);
  const StageCache noCache(std::nullopt);
  std::vector<ParameterStage> done;
  c.run(noCache, {}, [&](ParameterStage stage) { done.push_back(stage); });
  EXPECT_EQ(done, (std::vector{ParameterStage::Correction, ParameterStage::Segmentation,
                               ParameterStage::Analysis}));
  ASSERT_TRUE(c.correction() && c.segmentation() && c.analysis());
  EXPECT_EQ(c.correction()->series->frameCount(), 8u);
  EXPECT_GT(c.segmentation()->segmentation.voxels, 100u);
  EXPECT_FALSE(c.segmentation()->surface.triangles.empty());
  EXPECT_EQ(c.analysis()->flow.size(), 8u);
  ASSERT_FALSE(c.analysis()->vortices.criteria.empty());
  EXPECT_EQ(c.analysis()->vortices.criteria.front().name(), "lambda2");
  // No filter: the derivatives were taken of the corrected study itself, not of a copy.
  EXPECT_EQ(c.analysis()->filtered, c.correction()->series);
  for (auto stage :
       {ParameterStage::Correction, ParameterStage::Segmentation, ParameterStage::Analysis})
    EXPECT_TRUE(c.upToDate(stage));

  const auto corrected = c.correction();
  const auto vessel = c.segmentation();
  const auto analysed = c.analysis();
  CaseParameters p = c.parameters();
  p.vortices.falseAlarmRate = 5e-3;
  c.setParameters(p);
  EXPECT_TRUE(c.upToDate(ParameterStage::Segmentation));
  EXPECT_FALSE(c.upToDate(ParameterStage::Analysis));
  EXPECT_EQ(c.analysis(), analysed);  // the old result stays readable until a run replaces it
  c.run(noCache);
  EXPECT_EQ(c.correction(), corrected);
  EXPECT_EQ(c.segmentation(), vessel);
  EXPECT_NE(c.analysis(), analysed);
  EXPECT_TRUE(c.upToDate(ParameterStage::Analysis));

  // A measurement plane is measured on the results as they are: adding or moving one runs no
  // stage again, and its flow follows it.
  const auto analysedOnce = c.analysis();
  EXPECT_TRUE(c.planeFlows().empty());
  p.quantification.planes.push_back({"moved", {0, 0, 0}, {0, 0, 1}, 15.0, {}});
  c.setParameters(p);
  EXPECT_TRUE(c.upToDate(ParameterStage::Analysis));
  ASSERT_EQ(c.planeFlows().size(), 1u);
  const double before = c.planeFlows()[0].lumenAreaMm2;
  p.quantification.planes[0].radiusMm = 5.0;
  c.setParameters(p);
  c.run(noCache);
  EXPECT_EQ(c.analysis(), analysedOnce);
  EXPECT_LT(c.planeFlows()[0].lumenAreaMm2, before);

  p.segmentation.closingRadiusVoxels = 0;
  c.setParameters(p);
  EXPECT_FALSE(c.upToDate(ParameterStage::Segmentation));
  EXPECT_FALSE(c.upToDate(ParameterStage::Analysis));  // it follows the segmentation
  c.run(noCache);
  EXPECT_EQ(c.correction(), corrected);
  EXPECT_NE(c.segmentation(), vessel);
}

TEST(Case, ACancelledStageLeavesThePreviousResults) {
  test::TempDir dir("case-cancel");
  Case c(archStudy(dir));
  const StageCache noCache(std::nullopt);
  c.run(noCache);
  const auto before = c.analysis();
  const double levelBefore = before->vortices.criteria.front().level;
  CaseParameters p = c.parameters();
  p.vortices.seedFraction = 0.5;
  c.setParameters(p);
  std::size_t reports = 0;
  Progress progress([&](std::string_view stage, double) {
    if (stage == "vortex criteria" && ++reports == 2) progress.requestCancel();
  });
  EXPECT_THROW(c.run(noCache, progress), CancelledError);
  EXPECT_EQ(c.analysis(), before);
  EXPECT_EQ(c.analysis()->vortices.criteria.front().level, levelBefore);
  EXPECT_FALSE(c.upToDate(ParameterStage::Analysis));
  c.run(noCache);  // and the next run finishes it
  EXPECT_TRUE(c.upToDate(ParameterStage::Analysis));
}

TEST(Case, EachParameterBelongsToTheStageThatUsesIt) {
  // Written out here, not taken from the schema: which stage reads each section.
  const std::map<std::string, ParameterStage> bySection = {
      {"import", ParameterStage::Correction},         {"correction", ParameterStage::Correction},
      {"segmentation", ParameterStage::Segmentation}, {"filter", ParameterStage::Analysis},
      {"derivatives", ParameterStage::Analysis},      {"vortices", ParameterStage::Analysis},
      {"quantification", ParameterStage::Analysis}};
  for (const auto& s : parameterSchema()) {
    if (s.key == "last_stage") continue;
    const std::string section = s.key.substr(0, s.key.find('.'));
    ASSERT_TRUE(bySection.count(section)) << s.key;
    EXPECT_EQ(s.stage, bySection.at(section)) << s.key;
  }
}

TEST(Case, AStageFromTheCacheEqualsTheComputedOne) {
  test::TempDir dir("case-cache");
  const auto input = archStudy(dir);
  const StageCache cache(dir / "cache");
  Case first(input), second(input);
  first.run(cache);
  second.run(cache);
  EXPECT_FALSE(first.correction()->run.fromCache);
  EXPECT_TRUE(second.correction()->run.fromCache);
  EXPECT_TRUE(second.segmentation()->run.fromCache);
  EXPECT_EQ(
      test::largestVelocityDifference(*first.correction()->series, *second.correction()->series),
      0.0);
  const auto& a = first.segmentation()->segmentation;
  const auto& b = second.segmentation()->segmentation;
  EXPECT_EQ(a.mask, b.mask);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.vessels.size(), b.vessels.size());
  EXPECT_DOUBLE_EQ(a.threshold, b.threshold);
  EXPECT_EQ(first.segmentation()->surface.triangles.size(),
            second.segmentation()->surface.triangles.size());
  // The analysis on the cached stages gives the same numbers.
  EXPECT_EQ(first.analysis()->vortices.criteria.front().level,
            second.analysis()->vortices.criteria.front().level);
  EXPECT_EQ(first.analysis()->flow.back().kineticEnergyMilliJ,
            second.analysis()->flow.back().kineticEnergyMilliJ);
}

TEST(Case, EachParameterChangesTheKeysFromItsStageOn) {
  const CaseParameters defaults;
  const StageKeys base = stageKeys("0123456789abcdef", defaults);
  int checked = 0;
  for (const auto& s : parameterSchema()) {
    if (s.kind == ParameterKind::List || s.kind == ParameterKind::Group ||
        s.kind == ParameterKind::Text || s.key == "last_stage" || !hasValue(s, defaults))
      continue;
    const nlohmann::json value = changedValue(s, defaults);
    ASSERT_NE(value, s.get(defaults)) << s.key;
    CaseParameters p = defaults;
    s.set(p, value);
    if (s.key == "vortices.extent_fraction") p.vortices.seedFraction = 0.9;
    const StageKeys k = stageKeys("0123456789abcdef", p);
    if (measuredOnResults(s.key)) {  // the pathlines and checks: on the results, like the planes
      EXPECT_EQ(k.analysis, base.analysis) << s.key;
      continue;
    }
    const bool fromCorrection = s.stage == ParameterStage::Correction;
    const bool fromSegmentation = fromCorrection || s.stage == ParameterStage::Segmentation;
    EXPECT_EQ(k.correction != base.correction, fromCorrection) << s.key;
    EXPECT_EQ(k.segmentation != base.segmentation, fromSegmentation) << s.key;
    EXPECT_NE(k.analysis, base.analysis) << s.key;
    ++checked;
  }
  EXPECT_GT(checked, 30);
  // Which stages run is not what they compute.
  CaseParameters p = defaults;
  p.lastStage = LastStage::Segmentation;
  EXPECT_EQ(stageKeys("0123456789abcdef", p).analysis, base.analysis);
}

TEST(Case, TheImportedStudyIsThereBeforeAnyStageAndTheCorrectionStartsFromIt) {
  test::TempDir dir("case-import");
  const auto input = archStudy(dir);
  const StageCache noCache(std::nullopt);
  CaseParameters p;
  p.lastStage = LastStage::Correction;
  Case viewed(input, p);
  const auto study = viewed.importStudy();
  ASSERT_TRUE(study);
  EXPECT_EQ(study->frameCount(), 8u);
  EXPECT_EQ(study->geometry.size, (std::array<int, 3>{48, 56, 14}));
  EXPECT_EQ(viewed.importStudy(), study) << "read once per import options";
  EXPECT_EQ(viewed.imported(), study);
  EXPECT_FALSE(viewed.correction()) << "importing runs no stage";
  viewed.run(noCache);
  EXPECT_FALSE(viewed.imported()) << "the corrected study replaces the imported one";

  // The same correction as a case that reads its input itself.
  Case direct(input, p);
  direct.run(noCache);
  const FlowSeries& a = *viewed.correction()->series;
  const FlowSeries& b = *direct.correction()->series;
  for (std::size_t f = 0; f < a.frameCount(); ++f) {
    EXPECT_EQ(a.magnitude[f], b.magnitude[f]) << "frame " << f;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(a.velocityCmS[f][c], b.velocityCmS[f][c]) << f;
  }
  // The study itself was not changed by the correction that started from it.
  EXPECT_NE(study->velocityCmS, a.velocityCmS) << "the correction changes the velocities";

  // Other import options read the input again.
  p.import.flip = {true, false, false};
  viewed.setParameters(p);
  const auto flipped = viewed.importStudy();
  ASSERT_NE(flipped, study);
  EXPECT_EQ(flipped->velocityCmS[0][0][100], -study->velocityCmS[0][0][100]);
}
