#pragma once
// What velocity noise alone does to the vortex criteria: white noise of standard deviation
// sigma_v (cm/s, independent per voxel and component) passed through the same spatial smoothing
// and derivative as the data gives a random gradient at each voxel; its lambda2 and residual
// vorticity have a null distribution, and a level at a chosen false-alarm rate follows from it.

#include <cstddef>

#include "flowlens/analysis/VelocityGradient.h"

namespace flowlens::analysis {

// The standard deviation of d v_i / d x_j (1/s) for each grid axis j, per 1 cm/s of velocity
// noise, for the grid's spacing (the direction does not matter: the criteria are invariant under
// rotation). Measured on the impulse response of `velocityGradient` itself (after a Gaussian
// smoothing of `smoothingSigmaVoxels` when positive), so it holds for any derivative method.
std::array<double, 3> gradientNoisePerCmS(const Eigen::Vector3d& spacingMm,
                                          const GradientOptions& derivative,
                                          double smoothingSigmaVoxels = 0.0);

struct CriterionNullLevels {
  double lambda2Per1CmS2 = 0.0;           // lambda2 level for sigma_v = 1 cm/s (negative, 1/s^2)
  double residualVorticityPer1CmS = 0.0;  // RV level for sigma_v = 1 cm/s (1/s)
};

// The levels that random gradients with independent entries N(0, s^2), s the largest of
// `gradientNoise` (an upper bound on an anisotropic grid), pass with probability `falseAlarmRate`
// (lambda2 below, RV above), from `samples` draws with a fixed seed. For RV the noise is added
// to a strong pure shear: in vessels the noise rides on shear, and there RV's null is wider.
// lambda2 scales with sigma_v^2, RV with sigma_v. Throws InputError unless 0 < rate < 0.5 and the
// samples hold at least 10 draws beyond the level.
CriterionNullLevels criterionNullLevels(const std::array<double, 3>& gradientNoise,
                                        double falseAlarmRate, std::size_t samples = 40000);

}  // namespace flowlens::analysis
