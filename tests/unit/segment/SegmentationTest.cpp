// PCMRA segmentation and the vessel surface against the aorta phantom's true lumen and wall.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "TestSupport.h"
#include "flowlens/core/Error.h"
#include "flowlens/phantom/GroundTruth.h"
#include "flowlens/phantom/Phantoms.h"
#include "flowlens/segment/VesselSegmentation.h"
#include "flowlens/segment/VesselSurface.h"

using namespace flowlens;

namespace {

test::SmallStudySpec aortaSpec() {
  test::SmallStudySpec spec;
  spec.size = {60, 80, 14};
  spec.spacingMm = {2.0, 2.0, 2.2};
  spec.frames = 16;
  spec.snr = 15.0;
  spec.peakCmS = 120.0;
  return spec;
}

// The vortex score's transient sac (bench/vortex_detection_score): 2 mm voxels, 16 frames,
// noiseless unless set.
test::SmallStudySpec transientSacSpec() {
  test::SmallStudySpec spec;
  spec.shape = "aneurysm-transient";
  spec.size = {64, 80, 24};
  spec.spacingMm = {2.0, 2.0, 2.0};
  spec.frames = 16;
  spec.peakCmS = 100.0;
  return spec;
}

std::vector<std::uint8_t> trueLumen(const phantom::SimulatedAcquisition& acq) {
  std::vector<std::uint8_t> lumen(acq.tissueClass.size());
  for (std::size_t v = 0; v < lumen.size(); ++v) {
    lumen[v] = acq.tissueClass[v] == static_cast<std::uint8_t>(phantom::TissueClass::Blood);
  }
  return lumen;
}

}  // namespace

// Goal: Dice >= 0.90 against the true lumen at SNR 15, surface within one voxel of the true wall.
// Reached with the default (PCMRA above 1.4 x its noise level, grown along flow that follows the
// vessel): Dice 0.965, mean distance 0.39 mm at 2 mm voxels. Otsu reaches only 0.74 here: the
// Poiseuille profile makes blood at the wall as slow as the phase noise of static tissue, and Otsu
// splits between the class means.
TEST(Segmentation, PcmraAboveNoiseFindsTheLumenAndTheSurfaceLiesOnTheWall) {
  const auto spec = aortaSpec();
  const auto acq = test::simulateSmallStudy(spec);
  const FlowSeries s = phantom::measuredSeries(acq);
  const auto segmentation = segment::segmentVessels(s);
  const auto lumen = trueLumen(acq);
  const double score = segment::dice(segmentation.mask, lumen);

  const auto mesh = segment::vesselSurface(s.geometry, segmentation.mask);
  ASSERT_GT(mesh.triangles.size(), 500u);
  auto flow = phantom::makePhantom("aorta", spec.peakCmS);
  flow->setCentre(Eigen::Vector3d(4.0, -12.0, 20.0));
  const auto& arch = dynamic_cast<const phantom::AorticArchPhantom&>(*flow);
  double sum = 0.0;
  for (const auto& p : mesh.pointsLps) {
    sum += std::abs(arch.closestCentrelinePoint(p.cast<double>()).distanceMm -
                    arch.params().tubeRadiusMm);
  }
  const double meanDistance = sum / static_cast<double>(mesh.pointsLps.size());
  std::cout << "[ score    ] Dice " << score << ", " << segmentation.voxels << " voxels (true "
            << std::count(lumen.begin(), lumen.end(), 1) << "), surface " << mesh.triangles.size()
            << " triangles, mean distance to the true wall " << meanDistance
            << " mm (voxel 2 mm)\n";
  EXPECT_GE(score, 0.90);
  EXPECT_LT(meanDistance, 2.0);
  // Normals point out of the vessel: away from the centreline.
  std::size_t outward = 0;
  for (std::size_t p = 0; p < mesh.pointsLps.size(); ++p) {
    const auto c = arch.closestCentrelinePoint(mesh.pointsLps[p].cast<double>());
    outward +=
        (mesh.pointsLps[p].cast<double>() - c.point).dot(mesh.normals[p].cast<double>()) > 0.0;
  }
  EXPECT_GT(static_cast<double>(outward), 0.95 * static_cast<double>(mesh.pointsLps.size()));
}

TEST(Segmentation, ThresholdsAndMorphologyDoWhatTheySay) {
  FloatVolume values;
  for (int i = 0; i < 1000; ++i) values.push_back(i < 700 ? 1.0f : 10.0f);  // two classes
  const double otsu = segment::threshold(values, segment::ThresholdMethod::Otsu);
  EXPECT_GT(otsu, 1.0);
  EXPECT_LE(otsu, 10.0);
  EXPECT_NEAR(segment::threshold(values, segment::ThresholdMethod::FractionOfMax, 0.3), 3.0, 1e-6);
  EXPECT_EQ(segment::threshold(values, segment::ThresholdMethod::Percentile, 50), 1.0f);
  EXPECT_THROW(segment::threshold(values, segment::ThresholdMethod::FractionOfMax, 1.5),
               InputError);

  VolumeGeometry g;
  g.size = {14, 10, 10};
  std::vector<std::uint8_t> mask(g.voxelCount(), 0);
  for (int k = 2; k < 8; ++k)
    for (int j = 2; j < 8; ++j)
      for (int i = 2; i < 8; ++i) mask[g.linearIndex(i, j, k)] = 1;
  mask[g.linearIndex(4, 4, 4)] = 0;  // a hole inside the cube
  mask[g.linearIndex(0, 0, 0)] = 1;  // a speck far away
  for (int k = 0; k < 2; ++k)        // a second, small vessel of 8 voxels
    for (int j = 8; j < 10; ++j)
      for (int i = 11; i < 13; ++i) mask[g.linearIndex(i, j, k)] = 1;
  const auto filled = segment::detail::fillHoles(g, mask);
  EXPECT_EQ(filled[g.linearIndex(4, 4, 4)], 1);
  const auto labels = segment::detail::labelComponents(g, mask, 5);
  EXPECT_EQ(labels[g.linearIndex(0, 0, 0)], 0);  // below 5 voxels
  EXPECT_EQ(labels[g.linearIndex(3, 3, 3)], 1);  // the largest
  EXPECT_EQ(labels[g.linearIndex(12, 9, 1)], 2);
  EXPECT_EQ(labels[g.linearIndex(4, 4, 4)], 0);  // the hole
  EXPECT_EQ(segment::dice(mask, mask), 1.0);
}

// A recirculation that flows for a few frames only has a mean velocity near 0 and a PCMRA near
// the threshold at SNR 10: the sac's rim was lost (round 2's held-out case, docs/methods/
// vortex-regions.md section 5). Growing along flow that follows the vessel frame by frame keeps
// it; static tissue's noise does not follow the vessel, so the mask stays in the lumen. Growth
// by the cycle's mean velocity (before 2026-12-23): 0.71 of the lumen, 3.3 % of the mask outside
// it; now 0.82 and 3.6 % (no growth: 0.63 and 1.9 %).
TEST(Segmentation, ATransientSacsSlowFlowIsGrownIntoAndStaticTissueIsNot) {
  auto spec = transientSacSpec();
  spec.tiltDeg = {-15.0, 25.0, 5.0};
  spec.snr = 10.0;
  spec.seed = 2;
  const auto acq = test::simulateSmallStudy(spec);
  const FlowSeries s = phantom::measuredSeries(acq);
  const auto lumen = trueLumen(acq);
  const auto coverage = [&](const segment::Segmentation& seg) {
    std::size_t inside = 0, outside = 0;
    for (std::size_t v = 0; v < lumen.size(); ++v) (lumen[v] ? inside : outside) += seg.mask[v];
    return std::pair{static_cast<double>(inside) /
                         static_cast<double>(std::count(lumen.begin(), lumen.end(), 1)),
                     static_cast<double>(outside) / static_cast<double>(seg.voxels)};
  };
  segment::SegmentationOptions noGrowth;
  noGrowth.coherentFlowFactor = 0.0;
  const auto [lumenWithout, outsideWithout] = coverage(segment::segmentVessels(s, noGrowth));
  const auto grown = segment::segmentVessels(s);
  const auto [lumenKept, outsideShare] = coverage(grown);
  std::cout << "[ score    ] lumen in the mask " << lumenKept << " (without growth " << lumenWithout
            << "), mask outside the lumen " << outsideShare << " (without " << outsideWithout
            << "), grown voxels " << grown.coherentFlowOnlyVoxels << "\n";
  EXPECT_GE(lumenKept, 0.80);
  EXPECT_LE(outsideShare, 0.05);
}

// Noiseless data leave sigma_v at the phase quantisation's floor, so a residual background
// offset in static tissue would follow the vessel by hundreds of sigmas wherever it points along
// its flow: the projection must also pass twice the acceptable offset (1.2 cm/s RMS). Here an
// uncorrected constant offset of 0.5 cm/s per component lies under the tissue.
TEST(Segmentation, AResidualOffsetInNoiselessTissueIsNotGrownInto) {
  auto spec = transientSacSpec();
  spec.eddyOrder = 0;
  spec.eddyAmplitudeCmS = 0.5;
  const auto acq = test::simulateSmallStudy(spec);
  const FlowSeries s = phantom::measuredSeries(acq);
  const auto lumen = trueLumen(acq);
  const auto seg = segment::segmentVessels(s);
  std::size_t outside = 0;
  for (std::size_t v = 0; v < lumen.size(); ++v) outside += seg.mask[v] && !lumen[v];
  std::cout << "[ score    ] mask outside the lumen " << outside << " of " << seg.voxels
            << " voxels, Dice " << segment::dice(seg.mask, lumen) << "\n";
  EXPECT_LE(static_cast<double>(outside), 0.05 * static_cast<double>(seg.voxels));
  EXPECT_GE(segment::dice(seg.mask, lumen), 0.9);
}
