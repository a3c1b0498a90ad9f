// phantom -> DICOM (every vendor style and header variant, plain and oblique) -> shuffled, renamed
// copy -> import must give back the true velocity (cm/s, LPS) within the quantisation of the
// stored pixels. (Our writer and reader agreeing; the vendor conventions themselves are checked
// against studies written independently with pydicom, in VendorConventionsTest.)

#include <gtest/gtest.h>

#include <cmath>

#include "TestSupport.h"
#include "flowlens/dicom/FlowImporter.h"
#include "flowlens/dicom/StudyScanner.h"

using namespace flowlens;
using dicom::VendorStyle;

namespace {

// Half the step between two stored velocity values of a style, cm/s.
double velocityQuantisation(VendorStyle style, double venc) {
  switch (style) {
    case VendorStyle::Siemens:
    case VendorStyle::Enhanced:
      return 0.5 * venc / 2048.0;
    case VendorStyle::GE:
      return 0.05;  // stored in whole mm/s
    case VendorStyle::Philips:
      return 0.5 * 2.0 * venc * 1.04 / 4095.0;  // widest per-image rescale
  }
  return 0.0;
}

// Magnitude: scanner units per unit signal, and half a stored step in those units.
std::pair<double, double> magnitudeScale(VendorStyle style) {
  if (style == VendorStyle::Philips) return {1.0, 0.5 * 2.0 * 2.0 * 1.04 / 4095.0};
  return {1000.0, 0.5};
}

double wrapToVenc(double v, double venc) {
  return v - 2.0 * venc * std::floor((v + venc) / (2.0 * venc));
}

struct Case {
  VendorStyle style;
  Eigen::Vector3d tiltDeg;
  const char* name;
  dicom::StudyVariant variant = dicom::StudyVariant::Usual;
  std::string importedStyle = "";  // empty: the style's name
  std::string expectedNote = "";   // a note the import must make
  std::string vencSource = "";     // where the velocity series' VENC must come from
};

class RoundTrip : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(RoundTrip, ReproducesTrueVelocityAndGeometry) {
  const Case c = GetParam();
  test::TempDir dir(c.name);
  test::SmallStudySpec spec;
  spec.style = c.style;
  spec.tiltDeg = c.tiltDeg;
  spec.variant = c.variant;
  const auto acq = test::writeSmallStudy(spec, dir / "written");
  test::copyShuffledRenamed(dir / "written", dir / "shuffled", 17);

  const FlowSeries s = dicom::importFlowStudy(dir / "shuffled", {});
  const auto& g = acq.geometry;
  ASSERT_EQ(s.geometry.size, g.size);
  ASSERT_EQ(s.frameCount(), acq.triggerTimesMs.size());
  EXPECT_LT((s.geometry.spacingMm - g.spacingMm).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((s.geometry.originLps - g.originLps).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((s.geometry.direction - g.direction).cwiseAbs().maxCoeff(), 1e-4);
  // The importer orders the axes like L, P, S; the set of directions (with sign) must match.
  for (int e = 0; e < 3; ++e) {
    EXPECT_NEAR(s.encoding[e].vencCmS, spec.vencCmS, 1e-6);
    double nearest = 1e300;
    for (const auto& written : acq.encoding) {
      nearest = std::min(nearest, (s.encoding[e].directionLps - written.directionLps).norm());
    }
    EXPECT_LT(nearest, 1e-4) << "encoding axis " << e;
  }
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    EXPECT_NEAR(s.triggerTimesMs[f], acq.triggerTimesMs[f], 1e-3);
  }

  // Each LPS component mixes up to three encoded components, each off by at most q.
  const double q = velocityQuantisation(c.style, spec.vencCmS);
  const double tolerance = std::sqrt(3.0) * q + 1e-3;
  const auto [magScale, magQ] = magnitudeScale(c.style);
  double worst = 0.0, worstMagnitude = 0.0;
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    for (std::size_t v = 0; v < g.voxelCount(); ++v) {
      for (int a = 0; a < 3; ++a) {
        worst = std::max(worst,
                         std::abs(double(s.velocityCmS[f][a][v]) - acq.trueVelocityCmS[f][a][v]));
      }
      worstMagnitude =
          std::max(worstMagnitude, std::abs(s.magnitude[f][v] - magScale * acq.magnitude[f][v]));
    }
  }
  EXPECT_LE(worst, tolerance) << "largest velocity error (cm/s)";
  EXPECT_LE(worstMagnitude, magQ + 1e-3) << "largest magnitude error (scanner units)";
  EXPECT_EQ(s.patient.name, "PHANTOM^FLOWLENS");
  EXPECT_EQ(s.provenance.vendorStyle,
            c.importedStyle.empty() ? dicom::styleName(c.style) : c.importedStyle);
  const dicom::ScanResult scan = dicom::scanDirectory(dir / "shuffled");
  if (!c.vencSource.empty()) {
    for (const auto& series : scan.series) {
      if (series.velocityImages > 0) {
        EXPECT_EQ(series.vencSource, c.vencSource);
      }
    }
  }
  if (c.variant == dicom::StudyVariant::GeComplexDifference) {
    // One complex-difference file per magnitude image, read and left out.
    EXPECT_EQ(scan.filesSeen, 5 * acq.triggerTimesMs.size() * g.size[2]);
    EXPECT_EQ(scan.images.size(), 4 * acq.triggerTimesMs.size() * g.size[2]);
  }
  if (!c.expectedNote.empty()) {
    bool noted = false;
    for (const auto& n : s.provenance.notes) noted |= n.find(c.expectedNote) != std::string::npos;
    EXPECT_TRUE(noted) << "no note containing '" << c.expectedNote << "'";
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllStyles, RoundTrip,
    ::testing::Values(Case{VendorStyle::Siemens, {0, 0, 0}, "siemens"},
                      Case{VendorStyle::Siemens, {17, -24, 33}, "siemens_oblique"},
                      Case{VendorStyle::GE, {0, 0, 0}, "ge"},
                      Case{VendorStyle::GE, {-12, 31, 8}, "ge_oblique"},
                      Case{VendorStyle::Philips, {0, 0, 0}, "philips"},
                      Case{VendorStyle::Philips, {25, 10, -40}, "philips_oblique"},
                      Case{VendorStyle::Enhanced, {0, 0, 0}, "enhanced"},
                      Case{VendorStyle::Enhanced, {-30, 15, 22}, "enhanced_oblique"},
                      Case{VendorStyle::Siemens,
                           {14, -21, 9},
                           "siemens_private_flow_code",
                           dicom::StudyVariant::SiemensPrivateFlowCode,
                           "",
                           "",
                           "Siemens (0051,xx14)"},
                      Case{VendorStyle::Siemens,
                           {-18, 12, 27},
                           "siemens_xa_enhanced",
                           dicom::StudyVariant::SiemensXaEnhanced,
                           "siemens-xa-enhanced",
                           "",
                           "Siemens (0021,xxFE) FlowVENC"},
                      Case{VendorStyle::GE,
                           {9, 0, -15},
                           "ge_complex_difference",
                           dicom::StudyVariant::GeComplexDifference,
                           "",
                           "",
                           "GE VelocityEncoding (0019,xxCC), mm/s"},
                      Case{VendorStyle::GE,
                           {0, 0, 0},
                           "ge_scale_disagrees",
                           dicom::StudyVariant::GeScaleDisagrees,
                           "",
                           "disagrees with the VENC"},
                      Case{VendorStyle::Philips,
                           {20, -10, 5},
                           "philips_pc_velocity_only",
                           dicom::StudyVariant::PhilipsPcVelocityOnly,
                           "",
                           "encoding direction from PC Velocity"}),
    [](const auto& testInfo) { return std::string(testInfo.param.name); });

TEST(RoundTripWrapped, AliasedVelocityImportsAsTheWrappedValue) {
  test::TempDir dir("wrapped");
  test::SmallStudySpec spec;
  spec.peakCmS = 1.5 * spec.vencCmS;
  const auto acq = test::writeSmallStudy(spec, dir.path());
  const FlowSeries s = dicom::importFlowStudy(dir.path(), {});
  const double tolerance = velocityQuantisation(VendorStyle::Siemens, spec.vencCmS) + 1e-3;
  std::size_t aliased = 0;
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    for (std::size_t v = 0; v < acq.geometry.voxelCount(); ++v) {
      for (int a = 0; a < 3; ++a) {
        const double truth = acq.trueVelocityCmS[f][a][v];
        aliased += std::abs(truth) >= spec.vencCmS;
        const double d = s.velocityCmS[f][a][v] - wrapToVenc(truth, spec.vencCmS);
        const double residual =
            std::min({std::abs(d), std::abs(d - 2 * spec.vencCmS), std::abs(d + 2 * spec.vencCmS)});
        ASSERT_LE(residual, tolerance) << "frame " << f << " voxel " << v << " component " << a;
      }
    }
  }
  EXPECT_GT(aliased, 10u);
}

TEST(ImportOptions, FlipAndVencOverrideAreApplied) {
  test::TempDir dir("options");
  test::SmallStudySpec spec;
  test::writeSmallStudy(spec, dir.path());
  const FlowSeries plain = dicom::importFlowStudy(dir.path(), {});
  dicom::ImportOptions options;
  options.flip = {false, false, true};
  options.vencOverrideCmS = {100.0};
  const FlowSeries changed = dicom::importFlowStudy(dir.path(), options);
  // Siemens stores phase as a fraction of VENC: a new VENC rescales, the flip negates S.
  const double ratio = 100.0 / spec.vencCmS;
  std::size_t compared = 0;
  for (std::size_t v = 0; v < plain.geometry.voxelCount(); ++v) {
    if (std::abs(plain.velocityCmS[1][2][v]) < 1.0) continue;
    EXPECT_NEAR(changed.velocityCmS[1][2][v], -ratio * plain.velocityCmS[1][2][v], 1e-3);
    EXPECT_NEAR(changed.velocityCmS[1][1][v], ratio * plain.velocityCmS[1][1][v], 1e-3);
    ++compared;
  }
  EXPECT_GT(compared, 50u);
  EXPECT_EQ(changed.encoding[0].vencCmS, 100.0);
  bool noted = false;
  for (const auto& n : changed.provenance.notes) noted |= n.find("overridden") != std::string::npos;
  EXPECT_TRUE(noted);
}
