// Studies written by an independent pydicom writer (tests/integration/vendor_studies, written from
// the published vendor conventions without reading our writer or reader) import to their
// analytic truth: geometry, trigger times and velocity in cm/s along LPS.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "TestSupport.h"
#include "flowlens/dicom/FlowImporter.h"

using namespace flowlens;
namespace fs = std::filesystem;

namespace {

struct VendorCase {
  std::string name;
  std::string generatorArgs;  // style, variants, orientation, tilt
  std::vector<double> vencOverride;
  std::string expectedNote;  // a note the import must make ("" for none required)
};

std::ostream& operator<<(std::ostream& out, const VendorCase& c) { return out << c.name; }

class VendorConventions : public ::testing::TestWithParam<VendorCase> {};

Eigen::Vector3d vec(const nlohmann::json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

// Writes a study with the independent writer into `dir` (its DICOM files in dir/dicom).
void writeIndependentStudy(const fs::path& dir, const std::string& generatorArgs) {
  std::string log;
  ASSERT_EQ(test::runCommand("/usr/bin/python3 " + std::string(FLOWLENS_TEST_SCRIPTS) +
                                 "/vendor_studies/make_vendor_study.py --out " + dir.string() +
                                 " " + generatorArgs,
                             &log),
            0)
      << log;
}

// The imported series against the writer's truth.json and truth_velocity.f32 in `dir`.
void expectMatchesTruth(const FlowSeries& s, const fs::path& dir) {
  const auto truth = nlohmann::json::parse(test::readFile(dir / "truth.json"));
  const auto& g = s.geometry;
  const auto size = truth["size_ijk"];
  ASSERT_EQ(g.size[0], size[0].get<int>());
  ASSERT_EQ(g.size[1], size[1].get<int>());
  ASSERT_EQ(g.size[2], size[2].get<int>());
  EXPECT_LT((g.originLps - vec(truth["origin_lps_mm"])).norm(), 1e-3);
  EXPECT_LT((Eigen::Vector3d(g.direction.col(0)) - vec(truth["row_direction_lps"])).norm(), 1e-4);
  EXPECT_LT((Eigen::Vector3d(g.direction.col(1)) - vec(truth["column_direction_lps"])).norm(),
            1e-4);
  EXPECT_LT((Eigen::Vector3d(g.direction.col(2)) - vec(truth["slice_normal_lps"])).norm(), 1e-4);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(g.spacingMm[a], truth["spacing_mm_ijk"][a].get<double>(), 1e-4);
  const std::size_t frames = truth["frames"];
  ASSERT_EQ(s.frameCount(), frames);
  for (std::size_t f = 0; f < frames; ++f)
    EXPECT_NEAR(s.triggerTimesMs[f], truth["trigger_times_ms"][f].get<double>(), 0.01);

  // Velocity: each LPS component mixes up to three stored components, each within half a step.
  const std::string raw = test::readFile(dir / "truth_velocity.f32");
  const std::size_t voxels = g.voxelCount();
  ASSERT_EQ(raw.size(), frames * 3 * voxels * sizeof(float));
  const double step = truth["quantisation_step_cm_s"];
  const double bound = std::sqrt(3.0) * step / 2 * 1.01 + 1e-3;
  double worst = 0.0;
  for (std::size_t f = 0; f < frames; ++f)
    for (int comp = 0; comp < 3; ++comp)
      for (std::size_t v = 0; v < voxels; ++v) {
        float expected;
        std::memcpy(&expected, raw.data() + ((f * 3 + comp) * voxels + v) * sizeof(float), 4);
        worst = std::max(worst, std::abs(double(s.velocityCmS[f][comp][v]) - expected));
      }
  EXPECT_LE(worst, bound) << "largest velocity error, cm/s";
}

// The case's import options (its VENC override).
dicom::ImportOptions optionsFor(const VendorCase& c) {
  dicom::ImportOptions options;
  options.vencOverrideCmS = c.vencOverride;
  return options;
}

}  // namespace

TEST_P(VendorConventions, ImportsToTheAnalyticTruth) {
  const VendorCase& c = GetParam();
  test::TempDir dir("vendor-" + c.name);
  writeIndependentStudy(dir.path(), c.generatorArgs);
  const FlowSeries s = dicom::importFlowStudy(dir / "dicom", optionsFor(c), {});
  expectMatchesTruth(s, dir.path());

  std::string notes;
  for (const auto& n : s.provenance.notes) notes += n + "\n";
  if (!c.expectedNote.empty()) {
    EXPECT_NE(notes.find(c.expectedNote), std::string::npos) << notes;
  }
}

INSTANTIATE_TEST_SUITE_P(
    IndependentWriter, VendorConventions,
    ::testing::Values(
        VendorCase{"ge", "--style ge-scale --tilt-deg=8,-5,12", {}, ""},
        VendorCase{"ge_scale_disagrees",
                   "--style ge-scale --variant scale-disagrees",
                   {},
                   "Velocity Encode Scale (0019,xxE2)"},
        VendorCase{"ge_complex_difference",
                   "--style ge-scale --variant with-complex-difference",
                   {},
                   "complex-difference image (vas_collapse 7)"},
        VendorCase{"ge_oblique_flags",
                   "--style ge-scale --variant oblique-flags --orientation axial "
                   "--tilt-deg=10,5,-8",
                   {},
                   "vas_collapse 9 (oblique)"},
        VendorCase{"philips_coronal_oblique",
                   "--style philips-vector --orientation coronal --tilt-deg=10,-15,20",
                   {},
                   ""},
        VendorCase{"philips_pc_velocity_only",
                   "--style philips-vector --variant pc-velocity-only --tilt-deg=5,10,0",
                   {},
                   "encoding direction from PC Velocity"},
        VendorCase{"philips_negative_pc_velocity",
                   "--style philips-vector --variant negative-pc-velocity",
                   {},
                   ""},
        // The sign of a negative PC Velocity element is the only direction information here.
        VendorCase{"philips_negative_pc_velocity_only",
                   "--style philips-vector --variant pc-velocity-only --variant "
                   "negative-pc-velocity",
                   {},
                   "encoding direction from PC Velocity"},
        VendorCase{"philips_description_only",
                   "--style philips-vector --variant description-only",
                   {150.0},
                   "encoding direction from the series description"},
        VendorCase{"siemens_sagittal_oblique",
                   "--style siemens-inplane --orientation sagittal --tilt-deg=12,-8,15",
                   {},
                   ""},
        VendorCase{"siemens_coronal_oblique",
                   "--style siemens-inplane --orientation coronal --tilt-deg=-10,14,8",
                   {},
                   ""},
        VendorCase{"siemens_private_string",
                   "--style siemens-inplane --variant private-string --tilt-deg=6,4,-9",
                   {},
                   ""},
        VendorCase{"siemens_no_star", "--style siemens-inplane --variant no-star", {}, ""},
        VendorCase{"siemens_xa_enhanced", "--style siemens-xa-enhanced --tilt-deg=7,-6,9", {}, ""},
        VendorCase{"siemens_xa_single_object",
                   "--style siemens-xa-enhanced --variant single-object --orientation coronal "
                   "--tilt-deg=-5,8,4",
                   {},
                   ""},
        VendorCase{"enhanced_standard", "--style enhanced-standard --tilt-deg=15,-10,20", {}, ""},
        VendorCase{"enhanced_pixel_value_transformation",
                   "--style enhanced-standard --variant pixel-value-transformation "
                   "--orientation axial --tilt-deg=20,10,30",
                   {},
                   ""}),
    [](const auto& testInfo) { return testInfo.param.name; });

// A PACS that receives a study over the network (implicit VR little endian, the default transfer
// syntax) often stores it so: every element loses its VR, private sequences such as Siemens'
// per-frame (0021,xxFE) and Philips' (2005,xx0F) then arrive as bytes, and an archive that
// re-encodes such files in explicit VR labels those elements UN. Each way, every style must import
// to the same truth as the files the writer made.
class PacsStored : public ::testing::TestWithParam<VendorCase> {};

TEST_P(PacsStored, ImplicitVrAndUnElementsImportToTheAnalyticTruth) {
  const VendorCase& c = GetParam();
  test::TempDir dir("pacs-" + c.name);
  writeIndependentStudy(dir.path(), c.generatorArgs);
  const dicom::ImportOptions options = optionsFor(c);
  // Where each direction and VENC came from must not change either (Philips' (2005,xx0F) gives
  // the same directions as PC Velocity, and only the notes tell which one was read).
  const FlowSeries asWritten = dicom::importFlowStudy(dir / "dicom", options, {});
  struct Conversion {
    const char* name;
    const char* command;  // FILE and OUT are appended; "{}" between two commands
  };
  const Conversion conversions[] = {
      {"dcmconv +ti (implicit VR)", "dcmconv +ti"},
      {"gdcmconv -M (implicit VR)", "gdcmconv -M"},
      {"implicit VR, then dcmconv +te (private elements UN)", "dcmconv +ti {} dcmconv +te"},
  };
  for (const auto& conversion : conversions) {
    SCOPED_TRACE(conversion.name);
    const std::string command = conversion.command;
    const auto then = command.find(" {} ");
    const fs::path out = dir / ("converted-" + std::to_string(&conversion - conversions));
    fs::create_directories(out);
    for (const auto& e : fs::directory_iterator(dir / "dicom")) {
      const fs::path target = out / e.path().filename();
      std::string log;
      if (then == std::string::npos) {
        ASSERT_TRUE(test::toolAvailable(command.substr(0, command.find(' '))));
        ASSERT_EQ(test::runCommand(command + " " + e.path().string() + " " + target.string(), &log),
                  0)
            << log;
      } else {
        const fs::path middle = target.string() + ".implicit";
        ASSERT_EQ(test::runCommand(command.substr(0, then) + " " + e.path().string() + " " +
                                       middle.string() + " && " + command.substr(then + 4) + " " +
                                       middle.string() + " " + target.string() + " && rm " +
                                       middle.string(),
                                   &log),
                  0)
            << log;
      }
    }
    const FlowSeries s = dicom::importFlowStudy(out, options, {});
    expectMatchesTruth(s, dir.path());
    EXPECT_EQ(s.provenance.notes, asWritten.provenance.notes);
  }
}

INSTANTIATE_TEST_SUITE_P(
    IndependentWriter, PacsStored,
    ::testing::Values(
        VendorCase{"siemens_xa_enhanced", "--style siemens-xa-enhanced --tilt-deg=7,-6,9", {}, ""},
        VendorCase{"siemens_xa_single_object",
                   "--style siemens-xa-enhanced --variant single-object --orientation coronal",
                   {},
                   ""},
        VendorCase{"siemens_private_string",
                   "--style siemens-inplane --variant private-string --frames 2",
                   {},
                   ""},
        VendorCase{"philips_negative_pc_velocity",
                   "--style philips-vector --variant negative-pc-velocity --frames 2 "
                   "--tilt-deg=5,10,0",
                   {},
                   ""},
        VendorCase{"ge", "--style ge-scale --frames 2 --tilt-deg=8,-5,12", {}, ""}),
    [](const auto& testInfo) { return testInfo.param.name; });
