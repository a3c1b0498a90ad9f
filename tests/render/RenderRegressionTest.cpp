// Image regression: every style on the cylinder scene and on a processed phantom case, rendered
// headless and compared with stored baselines (metric in ImageComparison.h).

#include <gtest/gtest.h>

#include <cmath>

#include "ImageComparison.h"
#include "RenderTestSupport.h"
#include "TestSupport.h"
#include "flowlens/io/PngFile.h"
#include "flowlens/render/Shapes.h"

using namespace flowlens;
using namespace flowlens::render;

namespace {

const char* kStyles[] = {"phong", "gooch", "blended", "constant", "angle", "normal-variation",
                         "smart", "lic"};

RgbaImage renderStyle(const Scene& scene, const Camera& camera, const std::string& style) {
  auto& r = render::test::sharedRenderer();
  if (style == "phong") return r.renderOpaque(scene, camera, 160, 120, OpaqueStyle::Phong);
  if (style == "gooch") return r.renderOpaque(scene, camera, 160, 120, OpaqueStyle::Gooch);
  if (style == "blended") return r.renderAlphaBlended(scene, camera, 160, 120, 0.4f);
  if (style == "lic") {
    // Two layers with a helical field, on black as the CLI draws it.
    Scene helical = scene;
    for (auto& m : helical.meshes)
      for (const auto& p : m.mesh.pointsLps)
        m.vectorsLps.push_back(glm::vec3(-p[1], p[0], 0.0f) / std::hypot(p[0], p[1]) +
                               glm::vec3(0, 0, 0.5f));
    LicParameters p;
    p.iterations = 100;
    return r.renderLic(helical, camera, 160, 120, p, glm::vec3(0.0f)).image;
  }
  TransparencyParameters p;
  p.style = parseTransparencyStyle(style);
  return r.renderTransparent(scene, camera, 160, 120, p).image;
}

}  // namespace

TEST(RenderRegression, CylinderSceneInEveryStyle) {
  const Scene scene = concentricCylinders();
  const auto [low, high] = scene.bounds();
  Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  camera.orbit(20.0f, 25.0f);
  for (const char* style : kStyles) {
    const std::string failure = render::test::checkAgainstBaseline(
        std::string("cylinders_") + style, renderStyle(scene, camera, style));
    EXPECT_TRUE(failure.empty()) << failure;
  }
}

TEST(RenderRegression, ProcessedPhantomInEveryStyleThroughTheCli) {
  flowlens::test::TempDir dir("render-phantom");
  const std::string cli = FLOWLENS_CLI;
  std::string log;
  ASSERT_EQ(flowlens::test::runCommand(cli + " phantom --out " + (dir / "case").string() +
                                           " --size 64x80x16 --spacing 2x2x2 --frames 8 --venc 150"
                                           " --peak-velocity 120 --snr 15 --quiet",
                                       &log),
            0)
      << log;
  ASSERT_EQ(
      flowlens::test::runCommand(cli + " process " + (dir / "case" / "dicom").string() + " --out " +
                                     (dir / "out").string() + " --no-cache --quiet",
                                 &log),
      0)
      << log;
  for (const char* style : kStyles) {
    const auto png = dir / (std::string(style) + ".png");
    ASSERT_EQ(flowlens::test::runCommand(cli + " render " + (dir / "out").string() + " --out " +
                                             png.string() + " --view left --size 160x120 --style " +
                                             style + " --quiet",
                                         &log),
              0)
        << log;
    const auto image = io::readPng(png);
    const std::string failure = render::test::checkAgainstBaseline(
        std::string("phantom_") + style, RgbaImage{image.width, image.height, image.rgba});
    EXPECT_TRUE(failure.empty()) << failure;
  }
}
