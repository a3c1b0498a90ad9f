// What the slice views show, computed without a display: the quantities of a study known voxel
// by voxel, the phase each encoding measured, and windows set by the body, not by the air.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "flowlens/review/SliceQuantity.h"

using namespace flowlens;
using namespace flowlens::review;

namespace {

constexpr double kPi = std::numbers::pi;

// 10 x 10 x 4 voxels, 3 frames; encodings along L, P and S (VENC 100, 100, 50 cm/s). Voxels
// with index below 200 are "air" (magnitude 1, velocity noise up to 140 cm/s), the others are
// "body" (magnitude 100, speed at most 40 cm/s).
FlowSeries study() {
  FlowSeries s;
  VolumeGeometry g;
  g.size = {10, 10, 4};
  s.allocate(g, 3);
  s.triggerTimesMs = {0, 100, 200};
  s.encoding[0] = {Eigen::Vector3d::UnitX(), 100.0};
  s.encoding[1] = {Eigen::Vector3d::UnitY(), 100.0};
  s.encoding[2] = {Eigen::Vector3d::UnitZ(), 50.0};
  for (std::size_t f = 0; f < 3; ++f)
    for (std::size_t v = 0; v < g.voxelCount(); ++v) {
      const bool air = v < 200;
      s.magnitude[f][v] = air ? 1.0f : 100.0f;
      const float wobble = static_cast<float>((v * 37 + f * 11) % 100) / 100.0f;  // [0, 1)
      s.velocityCmS[f][0][v] = air ? 140.0f * (2 * wobble - 1) : 40.0f * wobble;
      s.velocityCmS[f][1][v] = 0.0f;
      s.velocityCmS[f][2][v] = 0.0f;
    }
  return s;
}

}  // namespace

TEST(SliceQuantity, NamesRoundTripAndKeepTheAttributesNames) {
  for (auto q : sliceQuantities()) EXPECT_EQ(sliceQuantityNamed(sliceQuantityName(q)), q);
  EXPECT_EQ(sliceQuantityNamed("magnitude"), SliceQuantity::Magnitude);  // older sessions
  EXPECT_EQ(sliceQuantityNamed("|v| (cm/s)"), SliceQuantity::Speed);
  EXPECT_FALSE(sliceQuantityNamed("colour"));
}

TEST(SliceQuantity, ComponentsSpeedAndThePhaseEachEncodingMeasured) {
  FlowSeries s = study();
  const std::size_t v = 250;
  s.velocityCmS[1][0][v] = 30.0f;
  s.velocityCmS[1][1][v] = -40.0f;
  s.velocityCmS[1][2][v] = 60.0f;  // 1.2 VENC along S: its phase wraps
  const SliceSources sources{&s, nullptr, nullptr};
  EXPECT_FLOAT_EQ(quantityFrame(SliceQuantity::VelocityL, sources, 1)[v], 30.0f);
  EXPECT_FLOAT_EQ(quantityFrame(SliceQuantity::VelocityP, sources, 1)[v], -40.0f);
  EXPECT_FLOAT_EQ(quantityFrame(SliceQuantity::Speed, sources, 1)[v],
                  static_cast<float>(std::sqrt(30.0 * 30 + 40 * 40 + 60 * 60)));
  EXPECT_NEAR(quantityFrame(SliceQuantity::Phase1, sources, 1)[v], 0.3 * kPi, 1e-6);
  EXPECT_NEAR(quantityFrame(SliceQuantity::Phase2, sources, 1)[v], -0.4 * kPi, 1e-6);
  EXPECT_NEAR(quantityFrame(SliceQuantity::Phase3, sources, 1)[v], 1.2 * kPi - 2 * kPi, 1e-6);
  EXPECT_FLOAT_EQ(quantityFrame(SliceQuantity::Magnitude, sources, 99)[v], 100.0f)
      << "a frame beyond the last is the last";
  // What needs a later stage is not there yet.
  EXPECT_FALSE(isAvailable(SliceQuantity::Pcmra, sources));
  EXPECT_FALSE(isAvailable(SliceQuantity::Lambda2, sources));
  EXPECT_TRUE(quantityFrame(SliceQuantity::Lambda2, sources, 0).empty());
  EXPECT_FALSE(isAvailable(SliceQuantity::Magnitude, SliceSources{}));
}

TEST(SliceQuantity, VelocityWindowsComeFromTheBodyOrTheVesselNotFromTheAir) {
  const FlowSeries s = study();
  SliceSources sources{&s, nullptr, nullptr};
  const auto [low, high] = defaultWindow(SliceQuantity::Speed, sources);
  EXPECT_EQ(low, 0.0);
  EXPECT_GT(high, 35.0);
  EXPECT_LE(high, 40.0) << "the air's noise (up to 140 cm/s) must not set the window";
  const auto [lowL, highL] = defaultWindow(SliceQuantity::VelocityL, sources);
  EXPECT_EQ(lowL, -highL);
  EXPECT_LE(highL, 40.0);
  // With a vessel: its voxels set it (here the voxels from 300 on, whose speeds are as high).
  segment::Segmentation vessel;
  vessel.mask.assign(s.geometry.voxelCount(), 0);
  for (std::size_t v = 300; v < vessel.mask.size(); ++v) vessel.mask[v] = 1;
  vessel.voxels = vessel.mask.size() - 300;
  vessel.pcmra.assign(s.geometry.voxelCount(), 2.0f);
  sources.segmentation = &vessel;
  EXPECT_LE(defaultWindow(SliceQuantity::Speed, sources).second, 40.0);
  EXPECT_EQ(defaultWindow(SliceQuantity::Phase1, sources), std::make_pair(-kPi, kPi));
  EXPECT_TRUE(isAvailable(SliceQuantity::Pcmra, sources));
}

TEST(SliceQuantity, TheReadoutIsTheVoxelUnderTheCursor) {
  FlowSeries s = study();
  s.geometry.originLps = {-10, 20, 5};
  s.geometry.spacingMm = {2, 2, 3};
  const std::size_t v = (2 * 10 + 3) * 10 + 4;  // voxel (4, 3, 2)
  s.velocityCmS[2][0][v] = 12.5f;
  s.velocityCmS[2][2][v] = -25.0f;  // half the VENC along S, away from it
  const SliceSources sources{&s, nullptr, nullptr};
  // Within half a voxel of its centre.
  const Eigen::Vector3d lps = s.geometry.lpsFromIjk({4.4, 2.6, 2.2});
  const CursorValues at = valuesAtCursor(sources, lps, 2);
  ASSERT_TRUE(at.voxel);
  EXPECT_EQ(*at.voxel, (std::array<int, 3>{4, 3, 2}));
  std::map<SliceQuantity, double> value(at.values.begin(), at.values.end());
  EXPECT_EQ(value.size(), 8u) << "the study's eight quantities, nothing of later stages";
  EXPECT_DOUBLE_EQ(value[SliceQuantity::VelocityL], 12.5);
  EXPECT_DOUBLE_EQ(value[SliceQuantity::VelocityS], -25.0);
  EXPECT_NEAR(value[SliceQuantity::Phase3], -0.5 * kPi, 1e-6);
  EXPECT_DOUBLE_EQ(value[SliceQuantity::Magnitude], 100.0);
  const std::string text = readoutText(at);
  EXPECT_NE(text.find("voxel 4, 3, 2"), std::string::npos) << text;
  EXPECT_NE(text.find("v_L 12.5 cm/s"), std::string::npos) << text;
  EXPECT_NE(text.find("phase 3 -1.57 rad"), std::string::npos) << text;
  EXPECT_FALSE(valuesAtCursor(sources, s.geometry.lpsFromIjk({-0.6, 0, 0}), 2).voxel);
  EXPECT_EQ(readoutText(valuesAtCursor(sources, {1e4, 0, 0}, 0)), "outside the volume");
}

TEST(SliceQuantity, EachQuantityOffersItsWindowPresetsTheAutomaticOneFirst) {
  const FlowSeries s = study();
  const SliceSources sources{&s, nullptr, nullptr};
  const auto speed = windowPresets(SliceQuantity::Speed, sources);
  ASSERT_EQ(speed.size(), 3u);
  EXPECT_EQ(speed[0].name, "automatic");
  EXPECT_EQ(std::pair(speed[0].low, speed[0].high), defaultWindow(SliceQuantity::Speed, sources));
  EXPECT_EQ(speed[1].name, "the VENC");  // the largest of the encodings' (100 cm/s)
  EXPECT_EQ(std::pair(speed[1].low, speed[1].high), std::pair(0.0, 100.0));
  const auto component = windowPresets(SliceQuantity::VelocityL, sources);
  EXPECT_EQ(std::pair(component[2].low, component[2].high), std::pair(-50.0, 50.0));
  // The magnitude's full range: air at 1, body at 100.
  const auto magnitude = windowPresets(SliceQuantity::Magnitude, sources);
  ASSERT_EQ(magnitude.size(), 2u);
  EXPECT_EQ(magnitude[1].name, "full range");
  EXPECT_EQ(std::pair(magnitude[1].low, magnitude[1].high), std::pair(1.0, 100.0));
  // A phase has only its own window; a quantity not there yet only the placeholder.
  EXPECT_EQ(windowPresets(SliceQuantity::Phase1, sources).size(), 1u);
  EXPECT_EQ(windowPresets(SliceQuantity::Lambda2, sources).size(), 1u);
}
