// Vortex core lines (parallel vectors, Sujudi-Haimes) on a Burgers vortex whose axis is known.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "TestSupport.h"
#include "flowlens/analysis/VortexCoreLines.h"

using namespace flowlens;
using namespace flowlens::analysis;

namespace {

VolumeGeometry obliqueGrid() { return test::obliqueTestGrid(); }

// Burgers vortex about `axis` through `c`: radial inflow -a r, axial stretching 2 a (z + 40)
// (the stagnation point lies outside the grid, so v and J v never vanish inside), and a
// Lamb-Oseen swirl of 4 mm core radius and 40 cm/s peak; a = 0.5 cm/s per mm.
std::array<FloatVolume, 3> burgers(const VolumeGeometry& g, const Eigen::Vector3d& c,
                                   const Eigen::Vector3d& axis) {
  std::array<FloatVolume, 3> v;
  for (auto& comp : v) comp.resize(g.voxelCount());
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const Eigen::Vector3d x = g.lpsFromIjk(Eigen::Vector3d(i, j, k)) - c;
        const double z = axis.dot(x);
        const Eigen::Vector3d radial = x - z * axis;
        const double r = radial.norm();
        Eigen::Vector3d u = 2.0 * 0.5 * (z + 40.0) * axis - 0.5 * radial;
        if (r > 1e-9)
          u += 40.0 * 1.398 * (4.0 / r) * (1 - std::exp(-r * r / 16.0)) * axis.cross(radial / r);
        for (int comp = 0; comp < 3; ++comp)
          v[comp][g.linearIndex(i, j, k)] = static_cast<float>(u[comp]);
      }
  return v;
}

}  // namespace

TEST(VortexCoreLines, BurgersVortexCoreLiesOnItsAxisAlongItsWholeLength) {
  const auto g = obliqueGrid();
  const Eigen::Vector3d c = g.lpsFromIjk(Eigen::Vector3d(19.5, 17.5, 14.5));
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 1.0).normalized();
  const auto v = burgers(g, c, axis);
  const auto lines = vortexCoreLines(g, v, velocityGradient(g, v));
  ASSERT_FALSE(lines.lines.empty());
  double length = 0.0, worst = 0.0;
  std::size_t longest = 0;
  for (const auto& line : lines.lines) {
    longest = std::max(longest, line.size());
    for (std::size_t p = 0; p < line.size(); ++p) {
      const Eigen::Vector3d x = lines.pointsLps[line[p]].cast<double>() - c;
      worst = std::max(worst, (x - axis.dot(x) * axis).norm());
      if (p > 0) length += (lines.pointsLps[line[p]] - lines.pointsLps[line[p - 1]]).norm();
    }
  }
  // The axis crosses the grid over about 57 mm; border cells have one-sided gradients. The core
  // is where linear interpolation of v and J v makes them parallel: within half the smallest
  // voxel of the analytic axis, as one line.
  std::cout << lines.lines.size() << " lines, " << length << " mm, " << longest
            << " points in the longest, at most " << worst << " mm from the axis\n";
  EXPECT_LT(worst, 0.6);
  EXPECT_GT(length, 50.0);
  EXPECT_EQ(lines.lines.size(), 1u);
  // A linear strain field without rotation has no swirl anywhere, so no core at all.
  std::array<FloatVolume, 3> strain;
  for (auto& comp : strain) comp.resize(g.voxelCount());
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const Eigen::Vector3d x = g.lpsFromIjk(Eigen::Vector3d(i, j, k)) - c;
        const Eigen::Vector3d u(0.3 * x[0] + 5.0, -0.1 * x[1] + 2.0, -0.2 * x[2] + 1.0);
        for (int comp = 0; comp < 3; ++comp)
          strain[comp][g.linearIndex(i, j, k)] = static_cast<float>(u[comp]);
      }
  EXPECT_TRUE(vortexCoreLines(g, strain, velocityGradient(g, strain)).lines.empty());
}
