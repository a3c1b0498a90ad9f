#include <gtest/gtest.h>

#include "flowlens/core/Geometry.h"

using flowlens::VolumeGeometry;

TEST(Geometry, LpsFromIjkFollowsDicomDefinition) {
  // An oblique grid: the position of voxel (i,j,k) is origin + i*di*col0 + j*dj*col1 + k*dk*col2.
  VolumeGeometry g;
  g.size = {10, 8, 6};
  g.spacingMm = {1.5, 2.0, 3.0};
  g.originLps = {-20.0, 5.0, 40.0};
  g.direction = flowlens::rotationFromLpsAnglesDeg(20.0, -35.0, 50.0);
  const Eigen::Vector3d p = g.lpsFromIjk({2.0, 3.0, 4.0});
  const Eigen::Vector3d expected = g.originLps + 2.0 * 1.5 * g.direction.col(0) +
                                   3.0 * 2.0 * g.direction.col(1) + 4.0 * 3.0 * g.direction.col(2);
  EXPECT_LT((p - expected).norm(), 1e-12);
  EXPECT_LT((g.ijkFromLps(p) - Eigen::Vector3d(2, 3, 4)).norm(), 1e-12);
}

TEST(Geometry, RotationIsProperAndOrdered) {
  const Eigen::Matrix3d r = flowlens::rotationFromLpsAnglesDeg(0.0, 0.0, 90.0);
  // 90 degrees about S turns L into P.
  EXPECT_LT((r * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  const Eigen::Matrix3d q = flowlens::rotationFromLpsAnglesDeg(13.0, 27.0, -61.0);
  EXPECT_NEAR(q.determinant(), 1.0, 1e-12);
  EXPECT_LT((q.transpose() * q - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(Geometry, LinearIndexIsIFastest) {
  VolumeGeometry g;
  g.size = {4, 3, 2};
  EXPECT_EQ(g.linearIndex(1, 0, 0), 1u);
  EXPECT_EQ(g.linearIndex(0, 1, 0), 4u);
  EXPECT_EQ(g.linearIndex(0, 0, 1), 12u);
  EXPECT_EQ(g.voxelCount(), 24u);
}
