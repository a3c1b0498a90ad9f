// The fast residual vorticity against the thesis' 32401-direction brute force on 100,000 random
// gradients. The brute force samples normals on a 1 degree grid, so no normal is farther than
// 0.707 degrees (0.01234 rad) from one it tries; the 2D value changes on the sphere by at most
// |w| + 4 |S|_2 per radian. That product bounds the brute force's sampling error, and the two
// methods must agree within it, either way.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <iostream>
#include <random>

#include "flowlens/analysis/VortexCriteria.h"
#include "flowlens/core/ParallelFor.h"

using namespace flowlens;
using namespace flowlens::analysis;

TEST(ResidualVorticity, FastAgreesWithBruteForceOn100000RandomGradients) {
  constexpr std::size_t kGradients = 100000;
  std::vector<Eigen::Matrix3d> gradients(kGradients);
  std::mt19937_64 rng(2023);
  std::normal_distribution<double> n;
  for (auto& j : gradients) {
    for (int k = 0; k < 9; ++k) j.data()[k] = n(rng);
  }
  std::atomic<std::size_t> outside{0}, vortical{0}, fastEvaluations{0};
  std::vector<double> relative(kGradients);
  parallelFor(0, kGradients, [&](std::size_t g) {
    const Eigen::Matrix3d& j = gradients[g];
    const auto brute = residualVorticityBruteForce(j);
    const auto fast = residualVorticityFast(j);
    fastEvaluations += static_cast<std::size_t>(fast.evaluations);
    const Eigen::Matrix3d s = 0.5 * (j + j.transpose());
    const double lipschitz = vorticity(j).norm() + 4.0 * s.cwiseAbs().rowwise().sum().maxCoeff();
    const double bound = 0.01234 * lipschitz;
    if (std::abs(fast.value - brute.value) > bound) ++outside;
    if (brute.value > 0.0) ++vortical;
    relative[g] = (fast.value - brute.value) / j.norm();
  });
  const auto [lo, hi] = std::minmax_element(relative.begin(), relative.end());
  // The brute force is a lower bound of the true maximum: fast below it is a missed peak.
  const auto missed =
      std::count_if(relative.begin(), relative.end(), [](double r) { return r < -1e-3; });
  std::cout << "[ score    ] fast - brute force, relative to |J|: " << *lo << " to " << *hi << "; "
            << vortical.load() << " of " << kGradients << " vortical; fast method "
            << static_cast<double>(fastEvaluations.load()) / kGradients
            << " 2D evaluations per gradient (brute force 32401); below the brute force by more "
               "than 0.1 % of |J| in "
            << missed << " gradients\n";
  EXPECT_EQ(outside.load(), 0u);
  // 3 today, the worst 3.1 % of |J| (20 and 6.2 % before the refined starts had to lie on
  // distinct peaks).
  EXPECT_LE(missed, 10);
  EXPECT_GT(vortical.load(), kGradients / 4);
}
