// Cross-sections of measurement planes: the reformat against analytic fields, and the plane
// "perpendicular to the vessel here" on the oblique middle of the aorta phantom's arch against
// the phantom's own centreline, radius and flow.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "TestSupport.h"
#include "flowlens/core/Error.h"
#include "flowlens/phantom/GroundTruth.h"
#include "flowlens/phantom/Phantoms.h"
#include "flowlens/pipeline/PlaneFlow.h"
#include "flowlens/review/CrossSection.h"

using namespace flowlens;

namespace {

std::vector<std::uint8_t> bloodOf(const phantom::SimulatedAcquisition& acq) {
  std::vector<std::uint8_t> lumen(acq.tissueClass.size());
  for (std::size_t v = 0; v < lumen.size(); ++v)
    lumen[v] = acq.tissueClass[v] == static_cast<std::uint8_t>(phantom::TissueClass::Blood);
  return lumen;
}

double degreesBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180.0 /
         std::numbers::pi;
}

double polygonArea(const std::vector<Eigen::Vector2d>& p) {
  double twice = 0.0;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    twice += p[j].x() * p[i].y() - p[i].x() * p[j].y();
  return 0.5 * std::abs(twice);
}

struct ArchStudy {
  FlowSeries series;
  std::vector<std::uint8_t> lumen;
  phantom::AorticArchParams params;
  Eigen::Vector3d phantomCentre{4.0, -12.0, 20.0};  // the test studies' phantom centre
  // The arch's middle between the ascending leg and its top, 45 degrees round: the vessel runs
  // obliquely (along P and S at once) through every axial and coronal slice there.
  Eigen::Vector3d obliquePoint() const {
    const double r = params.archRadiusMm, s = 0.5 * (params.legLengthMm - r);
    const double c = std::cos(std::numbers::pi / 4);
    return phantomCentre + Eigen::Vector3d(0.0, -r * c, s + r * c);
  }
  double strokeVolumeMl(double rrMs) const {  // Poiseuille: Q = v_peak w(t) pi R^2 / 2
    double volume = 0.0;
    for (std::size_t f = 0; f < series.frameCount(); ++f) {
      const double phase = static_cast<double>(f) / static_cast<double>(series.frameCount());
      volume += 0.5 * params.peakAxialCmS * phantom::systolicWaveform(phase) * std::numbers::pi *
                params.tubeRadiusMm * params.tubeRadiusMm * 0.01 * rrMs /
                static_cast<double>(series.frameCount()) / 1000.0;
    }
    return volume;
  }
};

ArchStudy archStudy(double snr) {
  test::SmallStudySpec spec;
  spec.size = {60, 80, 14};
  spec.spacingMm = {2.0, 2.0, 2.2};
  spec.frames = 16;
  spec.snr = snr;
  const auto acq = test::simulateSmallStudy(spec);
  ArchStudy study{phantom::measuredSeries(acq), bloodOf(acq), {}};
  study.params =
      dynamic_cast<const phantom::AorticArchPhantom&>(*phantom::makePhantom("aorta", spec.peakCmS))
          .params();
  return study;
}

}  // namespace

TEST(CrossSection, TheReformatSamplesTheVolumeOnThePlane) {
  const VolumeGeometry g = test::obliqueTestGrid();
  FlowSeries s;
  s.allocate(g, 1);
  std::vector<float> lCoordinate(g.voxelCount());
  for (std::size_t v = 0; v < g.voxelCount(); ++v) {
    const auto ijk = g.ijkOf(v);
    lCoordinate[v] = static_cast<float>(g.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2])).x());
    s.velocityCmS[0][0][v] = 30.0f;  // 30 cm/s along L, 40 along S
    s.velocityCmS[0][2][v] = 40.0f;
  }
  pipeline::MeasurementPlaneParameters plane;
  plane.centreLpsMm = g.lpsFromIjk(Eigen::Vector3d(20, 18, 15));
  plane.normalLps = Eigen::Vector3d(1, 2, 2).normalized();
  plane.radiusMm = 6.0;
  const auto grid = review::crossSectionGrid(plane, g);
  EXPECT_NEAR(grid.pixelMm, 0.6, 1e-12);  // half the finest spacing (1.2 mm)
  EXPECT_GE(grid.sizePixels * grid.pixelMm, 2 * 1.25 * plane.radiusMm);
  // A field linear in L is read back exactly (trilinear interpolation of a linear field), and
  // the pixel's position lies in the plane.
  const auto values = review::sampleOnGrid(grid, g, lCoordinate.data());
  for (int row = 0; row < grid.sizePixels; row += 3)
    for (int column = 0; column < grid.sizePixels; column += 3) {
      const Eigen::Vector3d at = grid.lpsAt(grid.inPlaneAtPixel(column, row));
      EXPECT_NEAR((at - plane.centreLpsMm).dot(plane.normalLps), 0.0, 1e-9);
      EXPECT_NEAR(values[static_cast<std::size_t>(row) * grid.sizePixels + column], at.x(), 1e-3);
    }
  EXPECT_TRUE(grid.pixelAt(grid.inPlaneAtPixel(7, 11)).isApprox(Eigen::Vector2d(7, 11)));
  // Through the plane: n . v = (30 + 80) / 3.
  const auto through = review::throughPlaneVelocityOnGrid(grid, s, 0, plane.normalLps);
  const int middle = grid.sizePixels / 2;
  EXPECT_NEAR(through[static_cast<std::size_t>(middle) * grid.sizePixels + middle], 110.0 / 3.0,
              1e-3);
  // Far outside the volume there is nothing to show.
  plane.centreLpsMm += 500.0 * plane.normalLps;
  EXPECT_TRUE(std::isnan(
      review::sampleOnGrid(review::crossSectionGrid(plane, g), g, lCoordinate.data())[0]));
}

TEST(CrossSection, APlanesOutlineInThePatientIsItsContourOrItsRim) {
  pipeline::MeasurementPlaneParameters plane;
  plane.centreLpsMm = {10, -20, 30};
  plane.normalLps = Eigen::Vector3d(0, 0.6, 0.8);
  plane.radiusMm = 7.0;
  const auto rim = review::planeOutlineLps(plane, 12);
  ASSERT_EQ(rim.size(), 12u);
  for (const auto& p : rim) {
    EXPECT_NEAR((p - plane.centreLpsMm).dot(plane.normalLps), 0.0, 1e-9);
    EXPECT_NEAR((p - plane.centreLpsMm).norm(), 7.0, 1e-9);
  }
  // A contour point (3, 4) lies 3 mm along u and 4 along v from the centre.
  plane.lumenContourMm = {{3, 4}, {-2, 0}, {0, -5}};
  const auto axes = analysis::planeAxes(plane.normalLps);
  const auto outline = review::planeOutlineLps(plane);
  ASSERT_EQ(outline.size(), 3u);
  EXPECT_TRUE(outline[0].isApprox(plane.centreLpsMm + 3 * axes.u + 4 * axes.v));
}

TEST(CrossSection, AnObliqueDirectionIsNamedByItsLargestPatientDirections) {
  EXPECT_EQ(review::directionLabel({0, 0, 1}), "S");
  EXPECT_EQ(review::directionLabel({0, -0.8, 0.6}), "AS");
  EXPECT_EQ(review::directionLabel({-0.1, 0.6, -0.8}), "IP");  // L's 0.1: under a quarter
  EXPECT_EQ(review::directionLabel({-2, 0, 0}), "R");
}

TEST(CrossSection, APlanePerpendicularToTheObliqueArchMeasuresItsTrueFlow) {
  for (const double snr : {0.0, 15.0}) {
    const ArchStudy study = archStudy(snr);
    const phantom::AorticArchPhantom truth(study.params);
    const double rr = 1000.0;
    // The cursor 4 mm off the centreline, where a reader might click.
    const Eigen::Vector3d onLine = study.obliquePoint();
    const Eigen::Vector3d cursor = onLine + Eigen::Vector3d(4.0, 0.0, 0.0);
    const auto plane = review::planePerpendicularToVessel(cursor, study.series, study.lumen, rr);
    const auto centreline = truth.closestCentrelinePoint(plane.centreLpsMm - study.phantomCentre);
    const double tilt = degreesBetween(plane.normalLps, centreline.tangent);
    const auto flow = pipeline::planeFlow(study.series, study.lumen, plane, rr);
    const double area = polygonArea(plane.lumenContourMm);
    const double trueArea = std::numbers::pi * std::pow(study.params.tubeRadiusMm, 2);
    std::cout << "[ score    ] SNR " << snr << ": normal " << tilt << " deg off the centreline, "
              << "centre " << centreline.distanceMm << " mm from it, lumen " << area
              << " mm^2 (truth " << trueArea << "), stroke volume " << flow.strokeVolumeMl
              << " ml (truth " << study.strokeVolumeMl(rr) << ")\n";
    EXPECT_LT(tilt, 5.0);
    EXPECT_LT(centreline.distanceMm, 1.0);  // half a voxel
    EXPECT_NEAR(area, trueArea, 0.1 * trueArea);
    EXPECT_NEAR(flow.strokeVolumeMl, study.strokeVolumeMl(rr), 0.05 * study.strokeVolumeMl(rr));
    EXPECT_GT(plane.normalLps.dot(centreline.tangent), 0.0);  // along the blood
    EXPECT_GT(plane.radiusMm, study.params.tubeRadiusMm);
  }
}

TEST(CrossSection, ACursorOutsideTheVesselIsToldSo) {
  const ArchStudy study = archStudy(0.0);
  const Eigen::Vector3d outside =
      study.obliquePoint() + Eigen::Vector3d(13.0, 0.0, 0.0);  // the tube: 11 mm
  try {
    review::planePerpendicularToVessel(outside, study.series, study.lumen, 1000.0);
    FAIL() << "a plane outside the vessel";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not in the vessel"), std::string::npos) << e.what();
  }
}

TEST(CrossSection, TurningAPlaneByItsHandleTurnsItsNormalAndFindsItsLumenAgain) {
  const ArchStudy study = archStudy(0.0);
  const auto square =
      review::planePerpendicularToVessel(study.obliquePoint(), study.series, study.lumen, 1000.0);
  // The handle at the plane's trace in a sagittal slice (normal L), dragged 30 degrees round.
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d trace = axis.cross(square.normalLps).normalized();
  const Eigen::Vector3d from = square.centreLpsMm + 10.0 * trace;
  const Eigen::Vector3d to =
      square.centreLpsMm + 10.0 * (Eigen::AngleAxisd(std::numbers::pi / 6, axis) * trace);
  const auto turned =
      review::planeTurned(square, axis, from, to, study.series.geometry, study.lumen);
  // (A normal not quite square to L turns on a cone: a few thousandths of a degree less.)
  EXPECT_NEAR(degreesBetween(turned.normalLps, square.normalLps), 30.0, 0.02);
  EXPECT_TRUE(turned.centreLpsMm.isApprox(square.centreLpsMm));
  // The oblique cut through the tube is an ellipse of area pi R^2 / cos 30.
  EXPECT_NEAR(polygonArea(turned.lumenContourMm) / polygonArea(square.lumenContourMm),
              1.0 / std::cos(std::numbers::pi / 6), 0.08);
}

// A phantom the defaults were not chosen on: the Womersley tube, whose flow reverses near the
// wall late in the cycle, on a grid tilted against the patient's axes. "Perpendicular" must
// still stand square to the tube (v v^T does not cancel reversed flow) and the forward and
// backward volumes must be the analytic ones (the flow rate integrated from the phantom's own
// profile, as FlowQuantificationTest does).
TEST(CrossSection, APlanePerpendicularToATiltedGridsWomersleyTubeMeasuresItsBackflow) {
  test::SmallStudySpec spec;
  spec.shape = "tube-womersley";
  spec.size = {36, 64, 14};
  spec.spacingMm = {2.0, 2.0, 2.2};
  spec.tiltDeg = {20.0, 10.0, 0.0};
  spec.frames = 20;
  spec.peakCmS = 100.0;
  spec.snr = 15.0;
  const auto acq = test::simulateSmallStudy(spec);
  const FlowSeries s = phantom::measuredSeries(acq);
  phantom::WomersleyParams params;
  params.peakAxialCmS = spec.peakCmS;
  const phantom::WomersleyTubePhantom tube(params);
  const double rr = 1000.0;
  double forward = 0.0, backward = 0.0;
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    const double phase = static_cast<double>(f) / static_cast<double>(s.frameCount());
    const double volume = test::womersleyFlowAt(tube, params.radiusMm, phase).flowRateMlS * rr /
                          static_cast<double>(s.frameCount()) / 1000.0;
    (volume >= 0.0 ? forward : backward) += std::abs(volume);
  }
  const auto& g = acq.geometry;
  const Eigen::Vector3d centre =
      g.lpsFromIjk(Eigen::Vector3d(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) / 2);
  const std::vector<std::uint8_t> lumen = bloodOf(acq);
  const auto plane =
      review::planePerpendicularToVessel(centre + Eigen::Vector3d(3, 0, 0), s, lumen, rr);
  const auto flow = pipeline::planeFlow(s, lumen, plane, rr);
  std::cout << "[ score    ] tilted Womersley tube: normal "
            << degreesBetween(plane.normalLps, Eigen::Vector3d::UnitZ()) << " deg off S, forward "
            << flow.forwardVolumeMl << " ml (truth " << forward << "), backward "
            << flow.backwardVolumeMl << " ml (truth " << backward << "), regurgitant fraction "
            << flow.regurgitantFraction << " (truth " << backward / forward << ")\n";
  EXPECT_LT(degreesBetween(plane.normalLps, Eigen::Vector3d::UnitZ()), 5.0);
  EXPECT_GT(plane.normalLps.z(), 0.0);  // along the net flow
  EXPECT_NEAR(flow.forwardVolumeMl, forward, 0.05 * forward);
  EXPECT_NEAR(flow.backwardVolumeMl, backward, 0.05 * forward);
  EXPECT_NEAR(flow.regurgitantFraction, backward / forward, 0.03);
}
