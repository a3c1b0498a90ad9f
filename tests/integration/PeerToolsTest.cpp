// External readers and converters must agree with what FlowLens writes and reads:
// dcm2niix (geometry), pydicom (every file), dciodvfy (Enhanced MR IOD), DCMTK transcoders.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "TestSupport.h"
#include "flowlens/dicom/FlowImporter.h"

using namespace flowlens;
using dicom::VendorStyle;
namespace fs = std::filesystem;

namespace {

const VendorStyle kStyles[] = {VendorStyle::Siemens, VendorStyle::GE, VendorStyle::Philips,
                               VendorStyle::Enhanced};

test::SmallStudySpec obliqueSpec(VendorStyle style) {
  test::SmallStudySpec spec;
  spec.style = style;
  spec.tiltDeg = {14, -22, 9};
  return spec;
}

// The 8 corner voxel centres of a grid, in LPS.
std::vector<Eigen::Vector3d> corners(
    const std::array<int, 3>& size,
    const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& toLps) {
  std::vector<Eigen::Vector3d> out;
  for (int c = 0; c < 8; ++c) {
    out.push_back(toLps(Eigen::Vector3d((c & 1) ? size[0] - 1 : 0, (c & 2) ? size[1] - 1 : 0,
                                        (c & 4) ? size[2] - 1 : 0)));
  }
  return out;
}

// Whether every point of `a` has a partner in `b` within `tolerance` (mm).
bool sameCornerSet(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                   double tolerance, double* worst) {
  *worst = 0.0;
  for (const auto& p : a) {
    double best = 1e300;
    for (const auto& q : b) best = std::min(best, (p - q).norm());
    *worst = std::max(*worst, best);
  }
  return *worst <= tolerance;
}

struct Nifti {
  std::array<int, 3> size{};
  Eigen::Matrix<double, 3, 4> sform;
};

Nifti readNiftiHeader(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char h[348];
  in.read(h, sizeof h);
  Nifti n;
  std::int16_t dim[8];
  std::memcpy(dim, h + 40, sizeof dim);
  n.size = {dim[1], dim[2], dim[3]};
  float rows[12];
  std::memcpy(rows, h + 280, sizeof rows);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) n.sform(r, c) = rows[4 * r + c];
  }
  return n;
}

}  // namespace

TEST(Dcm2niix, ConvertsEveryStyleAndAgreesOnGeometry) {
  if (!test::toolAvailable("dcm2niix"))
    GTEST_SKIP() << "dcm2niix is not installed: geometry not compared";
  for (VendorStyle style : kStyles) {
    SCOPED_TRACE(dicom::styleName(style));
    test::TempDir dir("dcm2niix");
    const auto acq = test::writeSmallStudy(obliqueSpec(style), dir / "dicom");
    fs::create_directories(dir / "nii");
    std::string log;
    const int rc = test::runCommand("dcm2niix -z n -b n -f fl_%s_%z -o " + (dir / "nii").string() +
                                        " " + (dir / "dicom").string(),
                                    &log);
    ASSERT_EQ(rc, 0) << log;
    EXPECT_EQ(log.find("Error"), std::string::npos) << log;
    const auto ours = corners(acq.geometry.size, [&](const Eigen::Vector3d& ijk) {
      return acq.geometry.lpsFromIjk(ijk);
    });
    int converted = 0;
    for (const auto& e : fs::directory_iterator(dir / "nii")) {
      if (e.path().extension() != ".nii") continue;
      const Nifti n = readNiftiHeader(e.path());
      const auto theirs = corners(n.size, [&](const Eigen::Vector3d& ijk) {
        const Eigen::Vector3d ras = n.sform * ijk.homogeneous();
        return Eigen::Vector3d(-ras[0], -ras[1], ras[2]);  // RAS -> LPS
      });
      double worst = 0.0;
      // NIfTI stores the sform in float32: 0.01 mm is well above its rounding at these sizes.
      EXPECT_TRUE(sameCornerSet(ours, theirs, 0.01, &worst))
          << e.path() << ": corner distance " << worst << " mm";
      ++converted;
    }
    EXPECT_GE(converted, 1) << log;
  }
}

TEST(Pydicom, ReadsEveryFileOfEveryStyle) {
  if (!fs::exists("/usr/bin/python3") ||
      test::runCommand("/usr/bin/python3 -c 'import pydicom, numpy'") != 0) {
    GTEST_SKIP() << "Debian's python3-pydicom / python3-numpy are not installed";
  }
  for (VendorStyle style : kStyles) {
    SCOPED_TRACE(dicom::styleName(style));
    test::TempDir dir("pydicom");
    test::writeSmallStudy(obliqueSpec(style), dir.path());
    std::string log;
    EXPECT_EQ(test::runCommand("/usr/bin/python3 " FLOWLENS_TEST_SCRIPTS "/read_with_pydicom.py " +
                                   dir.path().string(),
                               &log),
              0)
        << log;
  }
}

TEST(Dciodvfy, EnhancedMrObjectsHaveNoErrors) {
  if (!test::toolAvailable("dciodvfy")) GTEST_SKIP() << "dciodvfy (dicom3tools) is not installed";
  test::TempDir dir("dciodvfy");
  test::writeSmallStudy(obliqueSpec(VendorStyle::Enhanced), dir.path());
  int checked = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    std::string log;
    test::runCommand("dciodvfy " + e.path().string(), &log);
    EXPECT_EQ(log.find("Error"), std::string::npos) << e.path() << ":\n" << log;
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

TEST(TransferSyntaxes, ReEncodedStudiesImportToIdenticalValues) {
  struct Transcoder {
    const char* tool;
    const char* arguments;
    const char* name;
  };
  const Transcoder transcoders[] = {
      {"dcmcjpls", "", "JPEG-LS lossless"},
      {"dcmcjpeg", "--encode-lossless-sv1", "JPEG lossless SV1"},
      {"dcmcrle", "", "RLE lossless"},
      {"dcmconv", "+td", "deflated explicit little endian"},
      {"dcmconv", "+tb", "explicit big endian"},
      {"dcmconv", "+ti", "implicit little endian"},
  };
  for (VendorStyle style : {VendorStyle::Siemens, VendorStyle::GE, VendorStyle::Enhanced}) {
    test::TempDir dir("xfer");
    auto spec = obliqueSpec(style);
    spec.frames = 2;  // each file is transcoded by its own process: keep the count small
    spec.size[2] = 4;
    test::writeSmallStudy(spec, dir / "native");
    const FlowSeries reference = dicom::importFlowStudy(dir / "native", {});
    for (const auto& t : transcoders) {
      SCOPED_TRACE(dicom::styleName(style) + " / " + t.name);
      // DCMTK's tools come with .ci/install-deps.sh: a missing one is a broken install.
      ASSERT_TRUE(test::toolAvailable(t.tool)) << t.tool << " is not installed";
      const fs::path out = dir / (std::string(t.tool) + t.arguments);
      fs::create_directories(out);
      for (const auto& e : fs::directory_iterator(dir / "native")) {
        std::string log;
        ASSERT_EQ(
            test::runCommand(std::string(t.tool) + " " + t.arguments + " " + e.path().string() +
                                 " " + (out / e.path().filename()).string(),
                             &log),
            0)
            << log;
      }
      const FlowSeries s = dicom::importFlowStudy(out, {});
      ASSERT_EQ(s.frameCount(), reference.frameCount());
      for (std::size_t f = 0; f < s.frameCount(); ++f) {
        EXPECT_EQ(s.magnitude[f], reference.magnitude[f]);
        for (int c = 0; c < 3; ++c) EXPECT_EQ(s.velocityCmS[f][c], reference.velocityCmS[f][c]);
      }
      EXPECT_LT((s.geometry.originLps - reference.geometry.originLps).norm(), 1e-9);
    }
  }
}

namespace {

// Every file of `from` through `command FILE OUT` into `to`.
void transcodeAll(const fs::path& from, const fs::path& to, const std::string& command) {
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from)) {
    std::string log;
    ASSERT_EQ(
        test::runCommand(
            command + " " + e.path().string() + " " + (to / e.path().filename()).string(), &log),
        0)
        << log;
  }
}

}  // namespace

// JPEG 2000 through OpenJPEG: lossless files give the original values exactly; lossy ones give
// exactly what GDCM's own decoder makes of them, and stay within the codec's error of the original.
TEST(TransferSyntaxes, Jpeg2000DecodesLikeGdcm) {
  ASSERT_TRUE(test::toolAvailable("gdcmconv")) << "gdcmconv (libgdcm-tools, .ci/install-deps.sh)";
  for (VendorStyle style : {VendorStyle::Siemens, VendorStyle::Enhanced}) {
    SCOPED_TRACE(dicom::styleName(style));
    test::TempDir dir("j2k");
    auto spec = obliqueSpec(style);
    spec.frames = 2;
    spec.size[2] = 4;
    spec.snr = 15;  // noise, as in real images: noiseless phantoms compress without loss
    test::writeSmallStudy(spec, dir / "native");
    const FlowSeries reference = dicom::importFlowStudy(dir / "native", {});

    transcodeAll(dir / "native", dir / "lossless", "gdcmconv --j2k");
    const FlowSeries lossless = dicom::importFlowStudy(dir / "lossless", {});
    for (std::size_t f = 0; f < reference.frameCount(); ++f) {
      EXPECT_EQ(lossless.magnitude[f], reference.magnitude[f]);
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(lossless.velocityCmS[f][c], reference.velocityCmS[f][c]);
    }

    // Compression ratio 2: GDCM's lossy coder at a rate a PACS might choose. Its values overshoot
    // Bits Stored by a few steps near the ends of the range: GDCM's decoder keeps them, ours
    // clamps them to the range the header declares, so the two agree within that overshoot.
    transcodeAll(dir / "native", dir / "lossy", "gdcmconv --j2k --lossy -r 2 --quiet");
    transcodeAll(dir / "lossy", dir / "lossy-by-gdcm", "gdcmconv --raw");
    const FlowSeries lossy = dicom::importFlowStudy(dir / "lossy", {});
    const FlowSeries byGdcm = dicom::importFlowStudy(dir / "lossy-by-gdcm", {});
    const double perStep = spec.vencCmS / 2048.0;  // Siemens and Enhanced: 12 bits over 2 VENC
    const double lossyError = test::largestVelocityDifference(lossy, reference);
    const double fromGdcm = test::largestVelocityDifference(lossy, byGdcm);
    std::cout << dicom::styleName(style) << ": JPEG 2000 at ratio 2 moves velocity by at most "
              << lossyError << " cm/s; GDCM's decoding differs from ours by at most " << fromGdcm
              << " cm/s\n";
    // The codec's error: measured 1.79 cm/s (about 8 stored steps in each of the three encoded
    // components an LPS component mixes); the bound allows 12 steps each.
    EXPECT_LE(lossyError, 3 * 12 * perStep);
    EXPECT_LE(fromGdcm, 3 * 12 * perStep);
    EXPECT_GT(lossyError, 0.0) << "the lossy coder changed nothing";
  }
}
