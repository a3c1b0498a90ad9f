#include <cmath>

#include "flowlens/phantom/FlowPhantom.h"

namespace flowlens::phantom {

double systolicWaveform(double phase) {
  constexpr double peakPhase = 0.2;
  constexpr double width = 0.08;  // standard deviation in units of the RR interval
  double d = std::fmod(phase - peakPhase, 1.0);
  if (d < -0.5) d += 1.0;
  if (d > 0.5) d -= 1.0;
  return 0.05 + 0.95 * std::exp(-0.5 * d * d / (width * width));
}

TissueClass FlowPhantom::classify(const Eigen::Vector3d& lps) const {
  if (insideLumen(lps)) {
    return TissueClass::Blood;
  }
  const Eigen::Vector3d q = local(lps).cwiseQuotient(bodySemiAxes_);
  return q.squaredNorm() <= 1.0 ? TissueClass::StaticTissue : TissueClass::Air;
}

}  // namespace flowlens::phantom
