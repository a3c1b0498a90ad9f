// Brushing a box of two attributes: the voxels inside it, bounds included, in voxel order.

#include <gtest/gtest.h>

#include "flowlens/review/DegreeOfInterest.h"

using namespace flowlens::review;

TEST(DegreeOfInterest, ABoxKeepsTheVoxelsInsideItBoundsIncluded) {
  const std::vector<std::uint32_t> voxels = {3, 8, 12, 40, 41};
  const std::vector<float> x = {-5.0f, -1.0f, 0.0f, 2.0f, -1.0f};
  const std::vector<float> y = {10.0f, 20.0f, 30.0f, 20.0f, 19.9f};
  const auto doi = brushBox(4, voxels, x, y, -1.0, 2.0, 20.0, 30.0);
  EXPECT_EQ(doi.frame, 4u);
  EXPECT_EQ(doi.voxels, (std::vector<std::uint32_t>{8, 12, 40}));
  EXPECT_EQ(doi.weights, (std::vector<float>{1.0f, 1.0f, 1.0f}));
  EXPECT_TRUE(brushBox(0, voxels, x, y, 5.0, 6.0, 0.0, 100.0).empty());
}
