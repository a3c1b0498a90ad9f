// Slices in patient orientation through an oblique grid: the right patient directions on the
// screen, and trilinear samples that reproduce a linear field exactly.

#include <gtest/gtest.h>

#include <cmath>

#include "TestSupport.h"
#include "flowlens/core/PatientSlice.h"

using namespace flowlens;

namespace {

double linearField(const Eigen::Vector3d& lps) {
  return 2.0 * lps.x() - 3.0 * lps.y() + 0.5 * lps.z() + 7.0;
}

}  // namespace

TEST(PatientSlice, ScreenDirectionsAreThoseRadiologistsRead) {
  const VolumeGeometry g = test::obliqueTestGrid();
  const Eigen::Vector3d cursor = g.lpsFromIjk(Eigen::Vector3d(3, 4, 2));
  const auto axial = slicePlane(g, SliceOrientation::Axial, cursor);
  EXPECT_EQ(axial.edgeLabels(), (std::array<std::string, 4>{"R", "L", "A", "P"}));
  EXPECT_GT(axial.columnStepLps.x(), 0.0);  // to the screen's right: towards the patient's left
  EXPECT_GT(axial.rowStepLps.y(), 0.0);     // down the screen: posterior
  const auto coronal = slicePlane(g, SliceOrientation::Coronal, cursor);
  EXPECT_EQ(coronal.edgeLabels(), (std::array<std::string, 4>{"R", "L", "S", "I"}));
  EXPECT_LT(coronal.rowStepLps.z(), 0.0);  // down the screen: inferior
  const auto sagittal = slicePlane(g, SliceOrientation::Sagittal, cursor);
  EXPECT_EQ(sagittal.edgeLabels(), (std::array<std::string, 4>{"A", "P", "S", "I"}));
  EXPECT_GT(sagittal.columnStepLps.y(), 0.0);  // anterior on the left
  EXPECT_GT(coronal.columnStepLps.x(), 0.0);   // the patient's left on the screen's right
  EXPECT_LT(sagittal.rowStepLps.z(), 0.0);     // superior up
  // Each edge's label is the patient direction the screen goes to there.
  auto direction = [](const Eigen::Vector3d& v) {
    Eigen::Index axis = 0;
    v.cwiseAbs().maxCoeff(&axis);
    const char* names[3][2] = {{"R", "L"}, {"A", "P"}, {"I", "S"}};
    return std::string(names[axis][v[axis] > 0 ? 1 : 0]);
  };
  for (const auto& s : {axial, coronal, sagittal}) {
    const auto labels = s.edgeLabels();
    EXPECT_EQ(labels[0], direction(-s.columnStepLps));
    EXPECT_EQ(labels[1], direction(s.columnStepLps));
    EXPECT_EQ(labels[2], direction(-s.rowStepLps));
    EXPECT_EQ(labels[3], direction(s.rowStepLps));
  }
  for (const auto& s : {axial, coronal, sagittal}) {
    // The plane holds the cursor, and pixels are as large as the smallest spacing.
    const Eigen::Vector2d at = s.pixelOf(cursor);
    EXPECT_LT((s.lpsAt(at.x(), at.y()) - cursor).norm(), 1e-9);
    EXPECT_DOUBLE_EQ(s.columnStepLps.norm(), g.spacingMm.minCoeff());
  }
}

TEST(PatientSlice, SamplesReproduceALinearFieldInsideTheGrid) {
  const VolumeGeometry g = test::obliqueTestGrid();
  std::vector<float> values(g.voxelCount());
  for (std::size_t v = 0; v < values.size(); ++v) {
    const auto ijk = g.ijkOf(v);
    values[v] =
        static_cast<float>(linearField(g.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2]))));
  }
  const Eigen::Vector3d cursor =
      g.lpsFromIjk(0.5 * Eigen::Vector3d(g.size[0], g.size[1], g.size[2]));
  for (const auto o :
       {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal}) {
    const auto s = slicePlane(g, o, cursor);
    const auto sampled = sampleSlice(g, values.data(), s);
    std::size_t inside = 0, outside = 0;
    for (int row = 0; row < s.height; ++row) {
      for (int column = 0; column < s.width; ++column) {
        const float v = sampled[static_cast<std::size_t>(row) * s.width + column];
        const Eigen::Vector3d lps = s.lpsAt(column, row);
        const Eigen::Vector3d ijk = g.ijkFromLps(lps);
        const bool within =
            (ijk.array() >= 0.0).all() &&
            (ijk.array() <= Eigen::Array3d(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1)).all();
        const bool beyond =
            (ijk.array() < -0.5).any() ||
            (ijk.array() > Eigen::Array3d(g.size[0] - 0.5, g.size[1] - 0.5, g.size[2] - 0.5)).any();
        if (within) {
          ASSERT_FALSE(std::isnan(v)) << sliceOrientationName(o) << " " << column << "," << row;
          EXPECT_NEAR(v, linearField(lps), 1e-3 * (1.0 + std::abs(linearField(lps))));
          ++inside;
        } else if (beyond) {
          EXPECT_TRUE(std::isnan(v));
          ++outside;
        }
      }
    }
    EXPECT_GT(inside, 20u) << sliceOrientationName(o);
    EXPECT_GT(outside, 0u) << sliceOrientationName(o);  // the oblique grid leaves corners empty
  }
}

TEST(PatientSlice, VelocityOnASliceSplitsIntoScreenRightDownAndAway) {
  // A uniform velocity of (1, 2, 3) cm/s along L, P, S. Each view's screen axes, from its
  // patient directions: axial right L, down P, away S; coronal right L, down I, away P;
  // sagittal right P, down I, away R.
  const VolumeGeometry g = test::obliqueTestGrid();
  const std::vector<float> l(g.voxelCount(), 1.0f), p(g.voxelCount(), 2.0f),
      s(g.voxelCount(), 3.0f);
  const Eigen::Vector3d cursor =
      g.lpsFromIjk(0.5 * Eigen::Vector3d(g.size[0], g.size[1], g.size[2]));
  const struct {
    SliceOrientation orientation;
    float right, down, away;
    const char* awayLabel;
  } views[] = {{SliceOrientation::Axial, 1, 2, 3, "S"},
               {SliceOrientation::Coronal, 1, -3, 2, "P"},
               {SliceOrientation::Sagittal, 2, -3, -1, "R"}};
  for (const auto& view : views) {
    const auto slice = slicePlane(g, view.orientation, cursor);
    EXPECT_EQ(slice.awayLabel(), view.awayLabel);
    const auto v = sampleSliceVelocity(g, {l.data(), p.data(), s.data()}, slice);
    std::size_t inside = 0;
    for (std::size_t i = 0; i < v.right.size(); ++i) {
      if (std::isnan(v.right[i])) continue;
      ++inside;
      EXPECT_NEAR(v.right[i], view.right, 1e-4);
      EXPECT_NEAR(v.down[i], view.down, 1e-4);
      EXPECT_NEAR(v.away[i], view.away, 1e-4);
    }
    EXPECT_GT(inside, v.right.size() / 10) << sliceOrientationName(view.orientation);
  }
}
