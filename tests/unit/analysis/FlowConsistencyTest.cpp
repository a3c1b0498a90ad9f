// The consensus' internal consistency checks on flows measured through planes of analytic
// tubes: a conserved tube passes, a planted 15 % loss downstream is flagged, Qp/Qs reads the
// ratio the two tubes were made with, and a check naming no plane is refused by name.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flowlens/analysis/FlowConsistency.h"
#include "flowlens/analysis/FlowQuantification.h"

using namespace flowlens;
using namespace flowlens::analysis;

namespace {

constexpr double kRrMs = 1000.0;
constexpr int kFrames = 10;

// Poiseuille tubes along S (radius 8 mm) at L = -20 and +20 mm, with peak speeds `left` and
// `right` (cm/s) times a systolic waveform; the speed is multiplied by `downstream` above S = 0.
FlowSeries twoTubes(double left, double right, double downstream) {
  VolumeGeometry g;
  g.size = {40, 20, 40};
  g.spacingMm = {1.5, 1.5, 1.5};
  g.originLps = {-29.25, -14.25, -29.25};
  FlowSeries s;
  s.allocate(g, kFrames);
  for (int f = 0; f < kFrames; ++f) {
    s.triggerTimesMs[static_cast<std::size_t>(f)] = f * kRrMs / kFrames;
    const double wave = 0.2 + std::pow(std::sin(std::numbers::pi * f / kFrames), 2);
    for (std::size_t i = 0; i < g.voxelCount(); ++i) {
      const auto ijk = g.ijkOf(i);
      const Eigen::Vector3d p = g.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2]));
      for (const auto& [x, peak] : {std::pair{-20.0, left}, std::pair{20.0, right}}) {
        const double r2 = (std::pow(p.x() - x, 2) + p.y() * p.y()) / 64.0;
        if (r2 < 1.0)
          s.velocityCmS[static_cast<std::size_t>(f)][2][i] =
              static_cast<float>(peak * (1.0 - r2) * wave * (p.z() > 0.0 ? downstream : 1.0));
      }
    }
  }
  return s;
}

double volumeThrough(const FlowSeries& s, double x, double z) {
  const MeasurementPlane plane{{x, 0.0, z}, Eigen::Vector3d::UnitZ(), 11.0, nullptr, nullptr};
  return flowThroughPlane(s, plane, kRrMs).strokeVolumeMl;
}

}  // namespace

TEST(FlowConsistency, AConservedTubePassesAndAPlantedLossIsFlagged) {
  const ConsistencyCheck tube{"left tube", {"inlet"}, {"outlet"}};
  const FlowSeries conserved = twoTubes(60.0, 60.0, 1.0);
  const auto pass = checkConsistency({{"inlet", volumeThrough(conserved, -20, -15)},
                                      {"outlet", volumeThrough(conserved, -20, 15)}},
                                     {tube}, kConsistencyWarningFraction);
  ASSERT_EQ(pass.size(), 1u);
  EXPECT_GT(pass[0].inletMl, 5.0);
  EXPECT_LT(std::abs(pass[0].relativeBias), 0.01);
  EXPECT_FALSE(pass[0].flagged);

  const FlowSeries leaking = twoTubes(60.0, 60.0, 0.85);
  const auto loss = checkConsistency(
      {{"inlet", volumeThrough(leaking, -20, -15)}, {"outlet", volumeThrough(leaking, -20, 15)}},
      {tube}, kConsistencyWarningFraction);
  EXPECT_NEAR(loss[0].relativeBias, -0.15, 0.01);
  EXPECT_TRUE(loss[0].flagged);
}

TEST(FlowConsistency, BranchesAddUpAndTheFirstPlaneIsTheDefaultInlet) {
  // An inlet that feeds both tubes: inlet = sum of outlets.
  const FlowSeries s = twoTubes(40.0, 60.0, 1.0);
  const double left = volumeThrough(s, -20, 10), right = volumeThrough(s, 20, 10);
  const std::vector<PlaneVolume> planes = {
      {"inlet", left + right}, {"left", left}, {"right", right}};
  const auto branch =
      checkConsistency(planes, {{"branch", {"inlet"}, {"left", "right"}}}, 0.1).front();
  EXPECT_NEAR(branch.relativeBias, 0.0, 1e-12);
  // Without checks: the first plane against the others, the same balance.
  const auto first = checkConsistency(planes, {}, 0.1);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].check.outlets, (std::vector<std::string>{"left", "right"}));
  EXPECT_NEAR(first[0].relativeBias, 0.0, 1e-12);
  EXPECT_TRUE(checkConsistency({{"only", 3.0}}, {}, 0.1).empty());
  try {
    checkConsistency(planes, {{"typo", {"inlet"}, {"lfet"}}}, 0.1);
    FAIL() << "a check naming no plane was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'lfet'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'typo'"), std::string::npos) << e.what();
  }
}

TEST(FlowConsistency, QpQsIsThePulmonaryOverTheSystemicFlow) {
  // The pulmonary tube made with 1.5 times the systemic one's speed.
  const FlowSeries s = twoTubes(90.0, 60.0, 1.0);
  const double pulmonary = volumeThrough(s, -20, 0), systemic = volumeThrough(s, 20, 0);
  const auto ratio = qpQs({{"Main pulmonary artery", pulmonary}, {"AAo", systemic}});
  ASSERT_TRUE(ratio.has_value());
  EXPECT_NEAR(*ratio, 1.5, 0.03);
  EXPECT_NEAR(*qpQs({{"Qp", 3.0}, {"qs", 2.0}}), 1.5, 1e-12);
  EXPECT_FALSE(qpQs({{"Qp", 3.0}}).has_value());  // no Qs
  EXPECT_FALSE(
      qpQs({{"Qp", 3.0}, {"ascending", 2.0}, {"ascending 2", 1.0}}).has_value());  // which?
  EXPECT_FALSE(qpQs({{"Qp", 3.0}, {"Qs", 0.0}}).has_value());
}
