#pragma once
// Blood as a Newtonian fluid: what the wall shear stress and the relative pressure assume of it.

namespace flowlens::analysis {

// Whole blood at high shear, haematocrit about 0.45.
inline constexpr double kBloodViscosityMPaS = 3.5;
inline constexpr double kBloodDensityKgM3 = 1060.0;

struct BloodProperties {
  double viscosityMPaS = kBloodViscosityMPaS;  // dynamic viscosity
  double densityKgM3 = kBloodDensityKgM3;
  bool operator==(const BloodProperties&) const = default;
};

}  // namespace flowlens::analysis
