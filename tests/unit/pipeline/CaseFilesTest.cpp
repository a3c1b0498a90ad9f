// Reading a case back: the frame of the largest vortex, and a vortex surface split by track.

#include <gtest/gtest.h>

#include "flowlens/pipeline/CaseFiles.h"

using namespace flowlens;
using namespace flowlens::pipeline;

TEST(CaseFiles, TheLargestVortexFrameIsTheFirstOfTheLargest) {
  EXPECT_EQ(frameOfLargestVortex({0.0, 0.4, 1.2, 1.2, 0.1}), 2u);
  EXPECT_EQ(frameOfLargestVortex({}), 0u);
  EXPECT_EQ(frameOfLargestVortex({0.0, 0.0}), 0u);
  EXPECT_EQ(case_files::vortexFrameFile("lambda2", 7), "vortices/lambda2_frame_007.vtp");
  EXPECT_EQ(case_files::vortexSeries("residual_vorticity"), "vortices_residual_vorticity.pvd");
}

TEST(CaseFiles, SurfacesSplitByTheTrackOfEachTrianglesFirstPoint) {
  TriangleMesh mesh;
  for (int p = 0; p < 6; ++p) mesh.pointsLps.push_back(Eigen::Vector3f(float(p), 0.0f, 0.0f));
  mesh.normals.assign(6, Eigen::Vector3f::UnitZ());
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}, {2, 3, 4}};
  const std::vector<float> track = {1, 1, 1, 3, 3, 3};
  const auto pieces = surfacesByTrack(mesh, &track);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].track, 1);
  EXPECT_EQ(pieces[0].mesh.triangles.size(), 2u);  // {0,1,2} and {2,3,4}
  EXPECT_EQ(pieces[1].track, 3);
  ASSERT_EQ(pieces[1].mesh.triangles.size(), 1u);
  EXPECT_EQ(pieces[1].mesh.triangles[0][0], 3u);
  const auto whole = surfacesByTrack(mesh, nullptr);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0].track, 1);
  EXPECT_EQ(whole[0].mesh.triangles.size(), 3u);
}
