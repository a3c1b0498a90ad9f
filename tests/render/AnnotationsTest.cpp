// The annotations a render carries (render/Annotations.h): the triad shows the patient's axes
// as the camera sees them, the scale bar is as long as its label says at the target's depth,
// the legend's colours are the flow texture's map.

#include <gtest/gtest.h>

#include <cmath>

#include "flowlens/render/Annotations.h"

using namespace flowlens::render;

namespace {

RgbaImage whiteImage(int width, int height) {
  return {width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4, 255)};
}

bool isColour(const RgbaImage& image, int x, int y, glm::vec3 colour) {
  const auto* p = image.at(x, y);
  return std::abs(p[0] - colour.r * 255) < 3 && std::abs(p[1] - colour.g * 255) < 3 &&
         std::abs(p[2] - colour.b * 255) < 3;
}

}  // namespace

TEST(Annotations, ScaleBarIsARoundLengthOfAtMostAFifthOfTheWidth) {
  EXPECT_DOUBLE_EQ(scaleBarMm(0.5, 640), 50.0);   // 64 mm fit: 50
  EXPECT_DOUBLE_EQ(scaleBarMm(0.3, 640), 20.0);   // 38.4 mm: 20
  EXPECT_DOUBLE_EQ(scaleBarMm(0.05, 640), 5.0);   // 6.4 mm: 5
  EXPECT_DOUBLE_EQ(scaleBarMm(2.0, 640), 200.0);  // 256 mm: 200
}

// From the front (anterior view), L points right and S up: the triad's red L arm runs right of
// its origin, the blue S arm above it, and P (into the image) is a dot.
TEST(Annotations, TheTriadShowsTheAxesAsTheCameraSeesThem) {
  const Camera camera = Camera::fit(ViewPreset::Anterior, glm::vec3(-50.0f), glm::vec3(50.0f));
  RgbaImage image = whiteImage(320, 240);
  annotateImage(image, camera, {}, glm::vec3(1.0f));
  const int ox = 12 + 34, oy = 240 - 12 - 34;  // the triad's origin
  const glm::vec3 red(0.85f, 0.15f, 0.15f), blue(0.15f, 0.30f, 0.90f);
  EXPECT_TRUE(isColour(image, ox + 20, oy, red));
  EXPECT_FALSE(isColour(image, ox - 20, oy, red));
  EXPECT_TRUE(isColour(image, ox, oy - 20, blue));
  EXPECT_FALSE(isColour(image, ox, oy + 20, blue));
  // The scale bar: a dark line whose length is its label's mm at the target's depth.
  const double mmPerPixel = camera.mmPerPixelAt(camera.targetLps, 240.0f);
  const int expected = static_cast<int>(std::lround(scaleBarMm(mmPerPixel, 320) / mmPerPixel));
  const int y = 240 - 12 - 4;
  int dark = 0;
  for (int x = 0; x < 320; ++x) dark += image.at(x, y)[0] < 100;
  EXPECT_NEAR(dark, expected + 2, 3);  // the bar and its two end ticks
}

TEST(Annotations, TheLegendUsesTheFlowTexturesColourMap) {
  EXPECT_EQ(scalarColour(0.0f), kScalarLowColour);
  EXPECT_EQ(scalarColour(0.5f), kScalarMiddleColour);
  EXPECT_EQ(scalarColour(1.0f), kScalarHighColour);
  const Camera camera = Camera::fit(ViewPreset::Left, glm::vec3(-50.0f), glm::vec3(50.0f));
  RgbaImage image = whiteImage(320, 240);
  annotateImage(image, camera, {"", ColourLegend{0.0f, 100.0f, "cm/s"}}, glm::vec3(0.0f));
  // The bar's ends, top right.
  EXPECT_TRUE(isColour(image, 320 - 12 - 120, 14, kScalarLowColour));
  EXPECT_TRUE(isColour(image, 320 - 12 - 1, 14, kScalarHighColour));
}
