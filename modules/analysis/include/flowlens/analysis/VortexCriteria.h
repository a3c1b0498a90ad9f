#pragma once
// Vortex criteria of a velocity gradient J (1/s, patient axes): lambda2, Q, vorticity and the
// 3D residual vorticity (Kolar), per gradient and over a gradient field.

#include "flowlens/analysis/VelocityGradient.h"

namespace flowlens::analysis {

// The middle eigenvalue of S^2 + Omega^2 (S, Omega: symmetric and antisymmetric parts of J),
// 1/s^2; vortex where lambda2 < 0 (Jeong and Hussain 1995). Closed-form symmetric eigenvalues,
// with an iterative fallback when the closed form is not finite.
double lambda2(const Eigen::Matrix3d& j);
// Q = (|Omega|^2 - |S|^2) / 2 (Frobenius norms), 1/s^2; vortex where Q > 0.
double qCriterion(const Eigen::Matrix3d& j);
// curl v = (J32 - J23, J13 - J31, J21 - J12), 1/s.
Eigen::Vector3d vorticity(const Eigen::Matrix3d& j);

// The 2D residual vorticity of J projected onto the plane with unit normal n, before clamping:
// |n . curl v| - (largest - smallest eigenvalue of the in-plane strain), i.e. Kolar's
// |v_x - u_y| - sqrt((u_x - v_y)^2 + (v_x + u_y)^2) in any in-plane basis. 1/s.
double residualVorticityInPlane(const Eigen::Matrix3d& j, const Eigen::Vector3d& n);

struct ResidualVorticity {
  double value = 0.0;                                 // max over planes, clamped at 0, 1/s
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // the plane that gives it
  int evaluations = 0;                                // 2D evaluations spent
};

// Reference: the maximum over 1 + 90 x 360 = 32401 plane normals (the pole and every whole
// degree of polar angle 1..90 and azimuth 0..359), as in the thesis (4.2.2).
ResidualVorticity residualVorticityBruteForce(const Eigen::Matrix3d& j);
// Fast: the thesis' idea of local maximisation on the sphere of normals. 72 starts (vorticity
// direction, real eigenvectors of J, strain eigenvectors, 64 evenly spread directions), the best
// 3 refined by pattern search (8 tangent directions, step 0.15 rad halved down to 1e-4 rad);
// about 520 2D evaluations per gradient. Exactly 0 when no plane has a positive 2D value.
ResidualVorticity residualVorticityFast(const Eigen::Matrix3d& j);

// Criteria over a gradient field (one value per voxel); with a mask, only its voxels are computed
// and the others are 0. Throws InputError when the mask's size differs.
FloatVolume lambda2Field(const GradientField& field,
                         const std::vector<std::uint8_t>* mask = nullptr);
FloatVolume qField(const GradientField& field, const std::vector<std::uint8_t>* mask = nullptr);
FloatVolume vorticityMagnitudeField(const GradientField& field,
                                    const std::vector<std::uint8_t>* mask = nullptr);
FloatVolume residualVorticityField(const GradientField& field,
                                   const std::vector<std::uint8_t>* mask = nullptr);

}  // namespace flowlens::analysis
