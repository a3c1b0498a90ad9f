#pragma once
// From the study's units (cm/s, mm, ms, mPa s) to SI, for the quantities computed in SI (the
// relative pressure, the work-energy balance).

namespace flowlens::analysis::detail {

inline constexpr double kMPerSPerCmS = 1e-2;
inline constexpr double kMPerMm = 1e-3;
inline constexpr double kM2PerMm2 = 1e-6;
inline constexpr double kM3PerMm3 = 1e-9;
inline constexpr double kMlPerMm3 = 1e-3;
inline constexpr double kSPerMs = 1e-3;
inline constexpr double kPaSPerMPaS = 1e-3;

}  // namespace flowlens::analysis::detail
