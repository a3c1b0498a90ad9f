// Flow rate and stroke volume through planes of the aorta phantom against the analytic flow.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "TestSupport.h"
#include "flowlens/analysis/FlowQuantification.h"
#include "flowlens/core/Error.h"
#include "flowlens/phantom/GroundTruth.h"
#include "flowlens/phantom/Phantoms.h"

using namespace flowlens;

namespace {

struct Case {
  double snr;
};

class AortaFlow : public ::testing::TestWithParam<Case> {};

// The phantom's true lumen.
std::vector<std::uint8_t> bloodOf(const phantom::SimulatedAcquisition& acq) {
  std::vector<std::uint8_t> lumen(acq.tissueClass.size());
  for (std::size_t v = 0; v < lumen.size(); ++v)
    lumen[v] = acq.tissueClass[v] == static_cast<std::uint8_t>(phantom::TissueClass::Blood);
  return lumen;
}

Eigen::Vector3d gridCentre(const VolumeGeometry& g) {
  return g.lpsFromIjk(
      Eigen::Vector3d(0.5 * (g.size[0] - 1), 0.5 * (g.size[1] - 1), 0.5 * (g.size[2] - 1)));
}

}  // namespace

// Poiseuille flow through a tube of radius R: Q = v_peak w(t) pi R^2 / 2 (the swirl carries no
// net flux). Planes across the ascending leg, the arch top and the descending leg must see it,
// within 5 % (conservation along the vessel) and the stroke volume within 5 % of the truth.
TEST_P(AortaFlow, ConservedAlongTheVesselAndMatchesTheAnalyticStrokeVolume) {
  test::SmallStudySpec spec;
  spec.size = {60, 80, 14};
  spec.spacingMm = {2.0, 2.0, 2.2};
  spec.frames = 16;
  spec.snr = GetParam().snr;
  spec.peakCmS = 120.0;
  const auto acq = test::simulateSmallStudy(spec);
  const FlowSeries s = phantom::measuredSeries(acq);
  const auto flow = phantom::makePhantom("aorta", spec.peakCmS);
  const auto& p = dynamic_cast<const phantom::AorticArchPhantom&>(*flow).params();
  const Eigen::Vector3d centre(4.0, -12.0, 20.0);  // the test studies' phantom centre
  const double archCentreS = 0.5 * (p.legLengthMm - p.archRadiusMm);

  const std::vector<std::uint8_t> lumen = bloodOf(acq);
  const double rr = 1000.0;
  std::vector<double> truth;
  double trueStroke = 0.0;
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    const double phase = static_cast<double>(f) / static_cast<double>(s.frameCount());
    truth.push_back(0.5 * p.peakAxialCmS * phantom::systolicWaveform(phase) * std::numbers::pi *
                    p.tubeRadiusMm * p.tubeRadiusMm * 0.01);
    trueStroke += truth.back() * rr / static_cast<double>(s.frameCount()) / 1000.0;
  }
  const struct {
    const char* name;
    Eigen::Vector3d point, normal;
  } planes[] = {
      {"ascending", Eigen::Vector3d(0, -p.archRadiusMm, archCentreS - 25),
       Eigen::Vector3d::UnitZ()},
      {"arch top", Eigen::Vector3d(0, 0, archCentreS + p.archRadiusMm), Eigen::Vector3d::UnitY()},
      {"descending", Eigen::Vector3d(0, p.archRadiusMm, archCentreS - 25),
       -Eigen::Vector3d::UnitZ()},
  };
  const std::size_t systole = 3;  // phase 0.1875, near the peak at 0.2
  for (const auto& plane : planes) {
    analysis::MeasurementPlane m;
    m.centreLps = centre + plane.point;
    m.normalLps = plane.normal;
    m.radiusMm = 1.5 * p.tubeRadiusMm;
    m.mask = &lumen;
    const auto result = analysis::flowThroughPlane(s, m, rr);
    std::cout << "[ score    ] SNR " << spec.snr << " " << plane.name << ": systolic flow "
              << result.flowRateMlS[systole] << " ml/s (truth " << truth[systole]
              << "), stroke volume " << result.strokeVolumeMl << " ml (truth " << trueStroke
              << ")\n";
    EXPECT_NEAR(result.flowRateMlS[systole], truth[systole], 0.05 * truth[systole]) << plane.name;
    EXPECT_NEAR(result.strokeVolumeMl, trueStroke, 0.05 * trueStroke) << plane.name;
  }
}

INSTANTIATE_TEST_SUITE_P(NoiselessAndNoisy, AortaFlow, ::testing::Values(Case{0.0}, Case{15.0}),
                         [](const auto& testInfo) {
                           return "snr" + std::to_string(static_cast<int>(testInfo.param.snr));
                         });

TEST(FlowThroughPlane, UniformFlowThroughADiskIsVelocityTimesArea) {
  VolumeGeometry g;
  g.size = {30, 30, 30};
  g.spacingMm = {1.0, 1.5, 2.0};
  g.originLps = {-15, -22, -29};
  FlowSeries s;
  s.allocate(g, 2);
  s.triggerTimesMs = {0.0, 400.0};
  for (auto& frame : s.velocityCmS) {
    std::fill(frame[0].begin(), frame[0].end(), 10.0f);  // 10 cm/s along L everywhere
  }
  analysis::MeasurementPlane m;
  m.normalLps = Eigen::Vector3d(1, 1, 0);  // 45 degrees to the flow: cos 45 of it crosses
  m.radiusMm = 8.0;
  const auto r = analysis::flowThroughPlane(s, m, 800.0);
  const double expected = 10.0 * std::cos(std::numbers::pi / 4) * std::numbers::pi * 64.0 * 0.01;
  EXPECT_NEAR(r.flowRateMlS[0], expected, 0.01 * expected);  // disk area on a 0.25 mm grid: 1 %
  EXPECT_NEAR(r.strokeVolumeMl, expected * 0.8, 0.01 * expected);
  EXPECT_THROW(analysis::flowThroughPlane(s, m, 300.0), InputError);
}

// Womersley flow reverses in part of the cycle: the plane's flow must keep its sign, frame by
// frame, against the analytic flow rate Q(t) = 2 pi R^2 integral_0^1 u(x, t) x dx of the
// phantom's profile (a midpoint sum, not our plane integration), and the forward and backward
// volumes and the regurgitant fraction must follow.
TEST(FlowThroughPlane, BackflowKeepsItsSignAndGivesTheRegurgitantFraction) {
  test::SmallStudySpec spec;
  spec.shape = "tube-womersley";
  spec.size = {36, 64, 14};
  spec.spacingMm = {2.0, 2.0, 2.2};
  spec.frames = 20;
  spec.vencCmS = 150.0;
  spec.peakCmS = 100.0;
  const auto acq = test::simulateSmallStudy(spec);
  const FlowSeries s = phantom::measuredSeries(acq);
  phantom::WomersleyParams params;
  params.peakAxialCmS = spec.peakCmS;
  const phantom::WomersleyTubePhantom tube(params);
  const double rr = 1000.0;
  std::vector<double> truth;
  double forward = 0.0, backward = 0.0, peak = 0.0, peakVelocity = 0.0;
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    const double phase = static_cast<double>(f) / static_cast<double>(s.frameCount());
    const test::WomersleyFlow flow = test::womersleyFlowAt(tube, params.radiusMm, phase);
    peakVelocity = std::max(peakVelocity, flow.peakVelocityCmS);
    truth.push_back(flow.flowRateMlS);
    peak = std::max(peak, std::abs(truth.back()));
    const double volume = truth.back() * rr / static_cast<double>(s.frameCount()) / 1000.0;
    (volume >= 0.0 ? forward : backward) += std::abs(volume);
  }
  ASSERT_GT(backward, 0.05 * forward) << "the phantom has too little backflow to test";
  const std::vector<std::uint8_t> lumen = bloodOf(acq);
  const auto& g = acq.geometry;
  const Eigen::Vector3d centre = gridCentre(g);
  const auto result = analysis::flowThroughPlane(
      s, {centre, Eigen::Vector3d::UnitZ(), params.radiusMm + 3.0, &lumen}, rr);
  for (std::size_t f = 0; f < truth.size(); ++f)
    EXPECT_NEAR(result.flowRateMlS[f], truth[f], 0.04 * peak) << "frame " << f;
  const double regurgitant = backward / forward;
  std::cout << "[ score    ] Womersley tube: forward " << result.forwardVolumeMl << " ml (truth "
            << forward << "), backward " << result.backwardVolumeMl << " ml (truth " << backward
            << "), regurgitant fraction " << result.regurgitantFraction << " (truth " << regurgitant
            << ")\n";
  EXPECT_NEAR(result.forwardVolumeMl, forward, 0.05 * forward);
  EXPECT_NEAR(result.backwardVolumeMl, backward, 0.05 * forward);
  EXPECT_NEAR(result.regurgitantFraction, regurgitant, 0.02);
  EXPECT_NEAR(result.strokeVolumeMl, forward - backward, 0.05 * forward);

  // Forward is the net flow's way: the same plane with its normal reversed gives the same
  // numbers, and the peak through-plane velocity is the forward one, near the profile's peak.
  const auto reversed = analysis::flowThroughPlane(
      s, {centre, -Eigen::Vector3d::UnitZ(), params.radiusMm + 3.0, &lumen}, rr);
  EXPECT_TRUE(result.forwardAlongGivenNormal);
  EXPECT_FALSE(reversed.forwardAlongGivenNormal);
  EXPECT_NEAR(reversed.forwardDirectionLps.z(), 1.0, 1e-12);
  EXPECT_NEAR(reversed.strokeVolumeMl, result.strokeVolumeMl, 1e-9);
  EXPECT_NEAR(reversed.forwardVolumeMl, result.forwardVolumeMl, 1e-9);
  EXPECT_NEAR(reversed.backwardVolumeMl, result.backwardVolumeMl, 1e-9);
  EXPECT_NEAR(reversed.regurgitantFraction, result.regurgitantFraction, 1e-12);
  EXPECT_NEAR(reversed.peakFlowRateMlS, result.peakFlowRateMlS, 1e-9);
  EXPECT_NEAR(result.peakFlowRateMlS, peak, 0.05 * peak);
  EXPECT_NEAR(reversed.peakThroughPlaneVelocityCmS, result.peakThroughPlaneVelocityCmS, 1e-9);
  EXPECT_NEAR(result.peakThroughPlaneVelocityCmS, peakVelocity, 0.1 * peakVelocity);
  EXPECT_FALSE(result.netFlowNearZero());
}

// A plane along the vessel sees no net flow: its forward direction is not to be trusted, and
// it says so.
TEST(FlowThroughPlane, APlaneAlongTheVesselWarnsOfNoNetFlow) {
  test::SmallStudySpec spec;
  spec.shape = "tube-womersley";
  spec.size = {36, 64, 14};
  spec.spacingMm = {2.0, 2.0, 2.2};
  spec.frames = 10;
  spec.snr = 20.0;
  const auto acq = test::simulateSmallStudy(spec);
  const FlowSeries s = phantom::measuredSeries(acq);
  const auto& g = acq.geometry;
  const Eigen::Vector3d centre = gridCentre(g);
  const std::vector<std::uint8_t> lumen = bloodOf(acq);
  const auto along =
      analysis::flowThroughPlane(s, {centre, Eigen::Vector3d::UnitX(), 12.0, &lumen}, 1000.0);
  EXPECT_TRUE(along.netFlowNearZero()) << along.netFlowShare;
  const auto across =
      analysis::flowThroughPlane(s, {centre, Eigen::Vector3d::UnitZ(), 12.0, &lumen}, 1000.0);
  EXPECT_FALSE(across.netFlowNearZero()) << across.netFlowShare;
}

// One voxel cannot set the peak through-plane velocity: uniform 10 cm/s through a disk square
// to it, one voxel at its centre at 500 cm/s.
TEST(FlowThroughPlane, OneFastVoxelDoesNotSetThePeakThroughPlaneVelocity) {
  VolumeGeometry g;
  g.size = {21, 21, 21};
  g.originLps = {-10, -10, -10};
  FlowSeries s;
  s.allocate(g, 1);
  s.triggerTimesMs = {0.0};
  std::fill(s.velocityCmS[0][2].begin(), s.velocityCmS[0][2].end(), 10.0f);
  s.velocityCmS[0][2][g.linearIndex(10, 10, 10)] = 500.0f;
  const auto r = analysis::flowThroughPlane(s, {{0, 0, 0}, {0, 0, 1}, 6.0}, 1000.0);
  EXPECT_NEAR(r.peakThroughPlaneVelocityCmS, 10.0, 1e-4);
  // Two fast voxels side by side still do not (3 of 5 points must reach it); a plus of five does.
  s.velocityCmS[0][2][g.linearIndex(11, 10, 10)] = 500.0f;
  EXPECT_NEAR(analysis::flowThroughPlane(s, {{0, 0, 0}, {0, 0, 1}, 6.0}, 1000.0)
                  .peakThroughPlaneVelocityCmS,
              10.0, 1e-4);
  for (const auto& [i, j] : {std::pair{9, 10}, {10, 11}, {10, 9}})
    s.velocityCmS[0][2][g.linearIndex(i, j, 10)] = 500.0f;
  EXPECT_NEAR(analysis::flowThroughPlane(s, {{0, 0, 0}, {0, 0, 1}, 6.0}, 1000.0)
                  .peakThroughPlaneVelocityCmS,
              500.0, 1e-3);
}
