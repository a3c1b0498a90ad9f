// The file formats of modules/io: .vti (ours and other flavours), .pvd, study export, .vtp
// (meshes and polylines) and PNG, each written and read back.

#include <gtest/gtest.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSignedCharArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <fstream>

#include "TestSupport.h"
#include "flowlens/core/Error.h"
#include "flowlens/io/PngFile.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/StudyExport.h"
#include "flowlens/io/StudyJson.h"
#include "flowlens/io/VtiFile.h"
#include "flowlens/io/VtpFile.h"

using namespace flowlens;

namespace {

// A small oblique grid: every geometry field differs from the defaults and the direction matrix is
// not symmetric, so a transposed or dropped field shows.
VolumeGeometry obliqueGrid(const std::array<int, 3>& size) {
  VolumeGeometry g;
  g.size = size;
  g.spacingMm = {1.7, 1.9, 2.2};
  g.originLps = {-12.5, 30.25, 7.0};
  g.direction = rotationFromLpsAnglesDeg(15, -40, 70);
  return g;
}

}  // namespace

TEST(Vti, GeometryIncludingDirectionAndArraysSurviveARoundTrip) {
  test::TempDir dir("vti");
  const VolumeGeometry g = obliqueGrid({5, 4, 3});
  std::vector<float> a(g.voxelCount()), b(g.voxelCount()), c(g.voxelCount());
  std::vector<std::uint8_t> mask(g.voxelCount());
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = 0.5f * static_cast<float>(i);
    b[i] = -1.0f * static_cast<float>(i);
    c[i] = 3.0f;
    mask[i] = i % 2;
  }
  io::writeVti(dir / "x.vti", g, {{"velocity", {a, b, c}, {}}, {"mask", {}, mask}});
  const auto back = io::readVti(dir / "x.vti");
  EXPECT_EQ(back.geometry.size, g.size);
  EXPECT_LT((back.geometry.spacingMm - g.spacingMm).norm(), 1e-12);
  EXPECT_LT((back.geometry.originLps - g.originLps).norm(), 1e-12);
  EXPECT_LT((back.geometry.direction - g.direction).norm(), 1e-12);
  const auto& v = back.array("velocity");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], a);
  EXPECT_EQ(v[1], b);
  EXPECT_EQ(v[2], c);
  EXPECT_EQ(back.array("mask")[0][3], 1.0f);
  // The file itself carries the direction (ParaView 5.10+ reads it).
  std::ifstream in(dir / "x.vti");
  std::string head(400, '\0');
  in.read(head.data(), 400);
  EXPECT_NE(head.find("Direction="), std::string::npos);
}

TEST(Pvd, ListsFramesWithTheirTimes) {
  test::TempDir dir("pvd");
  io::writePvd(dir / "s.pvd", {{0.0, "frames/frame_000.vti"}, {52.5, "frames/frame_001.vti"}});
  const auto entries = io::readPvd(dir / "s.pvd");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[1].time, 52.5);
  EXPECT_EQ(entries[1].relativeFile, "frames/frame_001.vti");
}

TEST(StudyExport, WritesAndReadsBackAStudy) {
  test::TempDir dir("export");
  FlowSeries s;
  VolumeGeometry g;
  g.size = {3, 2, 2};
  s.allocate(g, 2);
  s.triggerTimesMs = {0.0, 40.0};
  s.velocityCmS[1][2][5] = -33.5f;
  s.magnitude[0][1] = 7.0f;
  s.encoding[1].vencCmS = 200.0;
  io::exportStudy(s, dir / "out");
  const FlowSeries back = io::importExportedStudy(dir / "out");
  EXPECT_EQ(back.frameCount(), 2u);
  EXPECT_EQ(back.triggerTimesMs[1], 40.0);
  EXPECT_EQ(back.velocityCmS[1][2][5], -33.5f);
  EXPECT_EQ(back.magnitude[0][1], 7.0f);
  EXPECT_EQ(back.encoding[1].vencCmS, 200.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "study.json"));
}

TEST(Vtp, TrianglesNormalsAndPointScalarsSurviveARoundTripAndBadFilesAreRefused) {
  test::TempDir dir("vtp");
  TriangleMesh mesh;
  mesh.pointsLps = {{0, 0, 0}, {10.5f, 0, 0}, {0, -7.25f, 3}, {1, 2, 3}};
  mesh.normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0, 0, -1}};
  mesh.triangles = {{0, 1, 2}, {1, 3, 2}};
  io::writeVtp(dir / "m.vtp", mesh, {{"track", {1, 1, 2, 5}}});
  const auto back = io::readVtp(dir / "m.vtp");
  ASSERT_EQ(back.mesh.pointsLps.size(), 4u);
  for (std::size_t p = 0; p < 4; ++p) {
    EXPECT_EQ(back.mesh.pointsLps[p], mesh.pointsLps[p]);
    EXPECT_EQ(back.mesh.normals[p], mesh.normals[p]);
  }
  EXPECT_EQ(back.mesh.triangles, mesh.triangles);
  ASSERT_EQ(back.pointScalars.size(), 1u);
  EXPECT_EQ(back.pointScalars[0].name, "track");
  EXPECT_EQ(back.pointScalars[0].values, (std::vector<float>{1, 1, 2, 5}));
  // An empty mesh is a valid file; a wrong-length array and a missing file are refused.
  io::writeVtp(dir / "empty.vtp", TriangleMesh{});
  EXPECT_TRUE(io::readVtp(dir / "empty.vtp").mesh.triangles.empty());
  EXPECT_THROW(io::writeVtp(dir / "bad.vtp", mesh, {{"x", {1}}}), std::logic_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.vtp"));
  EXPECT_THROW(io::readVtp(dir / "none.vtp"), InputError);
  std::ofstream(dir / "text.vtp") << "not xml";
  EXPECT_THROW(io::readVtp(dir / "text.vtp"), InputError);
}

TEST(Vtp, PolylinesSurviveARoundTrip) {
  test::TempDir dir("vtp-lines");
  PolylineSet lines;
  lines.pointsLps = {{0, 0, 0}, {1, 2, 3}, {4, 5, 6}, {-1, -2, -3.5f}, {7, 8, 9}};
  lines.lines = {{0, 1, 2}, {3, 4}};
  io::writePolylinesVtp(dir / "l.vtp", lines);
  const auto back = io::readPolylinesVtp(dir / "l.vtp");
  EXPECT_EQ(back.pointsLps, lines.pointsLps);
  EXPECT_EQ(back.lines, lines.lines);
  io::writePolylinesVtp(dir / "empty.vtp", PolylineSet{});
  EXPECT_TRUE(io::readPolylinesVtp(dir / "empty.vtp").lines.empty());
}

TEST(Vtp, PolylinesCarryTheirPointArraysForVtksReader) {
  test::TempDir dir("vtp-traces");
  PolylineSet lines;
  lines.pointsLps = {{0, 0, 0}, {1, 2, 3}, {4, 5, 6}};
  lines.lines = {{0, 1, 2}};
  io::writePolylinesVtp(dir / "t.vtp", lines, {{"time_ms", {0, 5, 10}}, {"seed", {2, 2, 2}}});
  vtkNew<vtkXMLPolyDataReader> reader;  // what ParaView reads it with
  reader->SetFileName((dir / "t.vtp").c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 3);
  EXPECT_EQ(poly->GetNumberOfLines(), 1);
  vtkDataArray* time = poly->GetPointData()->GetArray("time_ms");
  ASSERT_NE(time, nullptr);
  EXPECT_EQ(time->GetComponent(2, 0), 10.0);
  ASSERT_NE(poly->GetPointData()->GetArray("seed"), nullptr);
  EXPECT_THROW(io::writePolylinesVtp(dir / "bad.vtp", lines, {{"x", {1}}}), std::logic_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.vtp"));
}

TEST(Png, PixelsSurviveARoundTripTopRowFirst) {
  test::TempDir dir("png");
  io::PngImage image{3, 2, {}};
  for (int i = 0; i < 24; ++i) image.rgba.push_back(static_cast<std::uint8_t>(10 * i));
  io::writePng(dir / "a.png", image);
  const auto back = io::readPng(dir / "a.png");
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgba, image.rgba);
  EXPECT_THROW(io::writePng(dir / "b.png", {3, 3, image.rgba}), std::logic_error);
  EXPECT_THROW(io::readPng(dir / "none.png"), InputError);
}

TEST(Vti, OtherFlavoursGoThroughVtkAndTruncatedFilesAreRefused) {
  test::TempDir dir("vti-flavours");
  // An ASCII .vti (as other tools write them): not our raw appended layout, read through VTK.
  std::ofstream(dir / "ascii.vti") << R"(<?xml version="1.0"?>
<VTKFile type="ImageData" version="0.1" byte_order="LittleEndian">
  <ImageData WholeExtent="0 1 0 1 0 0" Origin="1 2 3" Spacing="0.5 0.5 1">
    <Piece Extent="0 1 0 1 0 0">
      <PointData>
        <DataArray type="Float32" Name="speed" format="ascii">1.5 2.5 3.5 4.5</DataArray>
      </PointData>
    </Piece>
  </ImageData>
</VTKFile>
)";
  const auto ascii = io::readVti(dir / "ascii.vti");
  EXPECT_EQ(ascii.geometry.size, (std::array<int, 3>{2, 2, 1}));
  EXPECT_EQ(ascii.array("speed")[0], (std::vector<float>{1.5f, 2.5f, 3.5f, 4.5f}));
  // Our own file cut short: the array block no longer matches the grid.
  VolumeGeometry g;
  g.size = {8, 8, 8};
  std::vector<float> values(g.voxelCount(), 1.0f);
  io::writeVti(dir / "full.vti", g, {{"v", {values}, {}, {}}});
  const auto text = test::readFile(dir / "full.vti");
  std::ofstream(dir / "cut.vti", std::ios::binary) << text.substr(0, text.size() - 100);
  EXPECT_THROW(io::readVti(dir / "cut.vti"), InputError);
}

// Header text that no character set decoded (here a Latin-1 byte) cannot make an output invalid:
// its bad bytes become U+FFFD, and the text parses as JSON.
TEST(StudyJson, TextThatIsNotUtf8IsWrittenWithReplacementCharacters) {
  const nlohmann::json j = {{"name", std::string("M\xFCller")}};
  EXPECT_THROW((void)j.dump(), nlohmann::json::type_error);
  const std::string text = io::jsonText(j);
  EXPECT_EQ(nlohmann::json::parse(text)["name"], "M\xEF\xBF\xBDller");
}

// JSON has no NaN or infinity: such a number is written as null, and where it was is listed, so a
// reader can tell a value that could not be computed from one that was never there.
TEST(StudyJson, NonFiniteNumbersAreWrittenAsNullAndListed) {
  const nlohmann::json j = {{"venc_cm_per_s", std::numeric_limits<double>::infinity()},
                            {"frames", {{{"mean", 1.5}}, {{"mean", std::nan("")}}}},
                            {"count", 3}};
  const auto parsed = nlohmann::json::parse(io::jsonText(j));
  EXPECT_TRUE(parsed["venc_cm_per_s"].is_null());
  EXPECT_TRUE(parsed["frames"][1]["mean"].is_null());
  EXPECT_EQ(parsed["frames"][0]["mean"], 1.5);
  EXPECT_EQ(parsed["count"], 3);
  EXPECT_EQ(parsed[io::kNonFiniteNumbersKey],
            nlohmann::json::array({"/frames/1/mean", "/venc_cm_per_s"}));
  EXPECT_FALSE(
      nlohmann::json::parse(io::jsonText({{"a", 1.0}})).contains(io::kNonFiniteNumbersKey));
}

// What writeVti writes is what VTK's own XML reader (the reader ParaView uses) reads: geometry,
// direction, and every array with its type, components and values, interleaved as VTK expects.
TEST(Vti, VtksOwnReaderReadsWhatWeWrite) {
  test::TempDir dir("vti-vtk");
  const VolumeGeometry g = obliqueGrid({6, 5, 4});
  const std::size_t n = g.voxelCount();
  std::vector<float> a(n), b(n), c(n), scalar(n);
  std::vector<std::uint8_t> mask(n);
  std::vector<std::int8_t> w0(n), w1(n), w2(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = 0.5f * static_cast<float>(i);
    b[i] = -1.0f * static_cast<float>(i) + 0.25f;
    c[i] = 1e-7f * static_cast<float>(i);
    scalar[i] = static_cast<float>(i % 7) - 3.0f;
    mask[i] = static_cast<std::uint8_t>(i % 3);
    w0[i] = static_cast<std::int8_t>(static_cast<int>(i % 5) - 2);
    w1[i] = static_cast<std::int8_t>(-static_cast<int>(i % 4));
    w2[i] = 1;
  }
  io::writeVti(dir / "x.vti", g,
               {{"velocity", {a, b, c}},
                {"magnitude", {scalar}},
                {"mask", {}, mask},
                {"wrap_count", {}, {}, {w0, w1, w2}}});
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName((dir / "x.vti").c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 6);
  EXPECT_EQ(dims[1], 5);
  EXPECT_EQ(dims[2], 4);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(image->GetSpacing()[i], g.spacingMm[i]);
    EXPECT_DOUBLE_EQ(image->GetOrigin()[i], g.originLps[i]);
    for (int j = 0; j < 3; ++j)
      EXPECT_DOUBLE_EQ(image->GetDirectionMatrix()->GetElement(i, j), g.direction(i, j));
  }
  vtkPointData* pd = image->GetPointData();
  auto* velocity = vtkFloatArray::SafeDownCast(pd->GetArray("velocity"));
  auto* magnitude = vtkFloatArray::SafeDownCast(pd->GetArray("magnitude"));
  auto* maskArray = vtkUnsignedCharArray::SafeDownCast(pd->GetArray("mask"));
  auto* wraps = vtkSignedCharArray::SafeDownCast(pd->GetArray("wrap_count"));
  ASSERT_TRUE(velocity && magnitude && maskArray && wraps);
  ASSERT_EQ(velocity->GetNumberOfComponents(), 3);
  ASSERT_EQ(wraps->GetNumberOfComponents(), 3);
  ASSERT_EQ(velocity->GetNumberOfTuples(), static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto t = static_cast<vtkIdType>(i);
    EXPECT_EQ(velocity->GetTypedComponent(t, 0), a[i]);
    EXPECT_EQ(velocity->GetTypedComponent(t, 1), b[i]);
    EXPECT_EQ(velocity->GetTypedComponent(t, 2), c[i]);
    EXPECT_EQ(magnitude->GetValue(t), scalar[i]);
    EXPECT_EQ(maskArray->GetValue(t), mask[i]);
    EXPECT_EQ(wraps->GetTypedComponent(t, 0), w0[i]);
    EXPECT_EQ(wraps->GetTypedComponent(t, 1), w1[i]);
    EXPECT_EQ(wraps->GetTypedComponent(t, 2), w2[i]);
  }
}
