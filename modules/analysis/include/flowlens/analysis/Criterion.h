#pragma once
// The vortex criteria a case computes, each with its one name (file names, metrics.json, the
// command line, the workstation's lists) and unit.

#include <optional>
#include <string>

#include "flowlens/analysis/VortexRegions.h"

namespace flowlens::analysis {

enum class Criterion { Lambda2, ResidualVorticity };

// The criterion whose regions the views, picks and the frame of the largest vortex use: lambda2
// (docs/methods/vortex-regions.md says why).
inline constexpr Criterion kPrimaryCriterion = Criterion::Lambda2;

std::string criterionName(Criterion criterion);  // "lambda2", "residual_vorticity"
std::string criterionUnit(Criterion criterion);  // "1/s^2", "1/s"
// Which side of its level a vortex lies on: lambda2 below (negative), residual vorticity above.
VortexSide criterionSide(Criterion criterion);
// The criterion of that name; nullopt for any other text.
std::optional<Criterion> criterionNamed(const std::string& name);

}  // namespace flowlens::analysis
