#include "flowlens/analysis/Criterion.h"

namespace flowlens::analysis {

std::string criterionName(Criterion criterion) {
  return criterion == Criterion::Lambda2 ? "lambda2" : "residual_vorticity";
}

std::string criterionUnit(Criterion criterion) {
  return criterion == Criterion::Lambda2 ? "1/s^2" : "1/s";
}

VortexSide criterionSide(Criterion criterion) {
  return criterion == Criterion::Lambda2 ? VortexSide::Below : VortexSide::Above;
}

std::optional<Criterion> criterionNamed(const std::string& name) {
  for (const auto c : {Criterion::Lambda2, Criterion::ResidualVorticity})
    if (criterionName(c) == name) return c;
  return std::nullopt;
}

}  // namespace flowlens::analysis
