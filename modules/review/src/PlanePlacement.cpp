#include "flowlens/review/PlanePlacement.h"

#include <algorithm>

#include "flowlens/pipeline/PlaneFlow.h"

namespace flowlens::review {

pipeline::MeasurementPlaneParameters planeDrawnAcross(
    const PatientSlice& slice, const Eigen::Vector3d& fromLps, const Eigen::Vector3d& toLps,
    const FlowSeries& corrected, const std::vector<std::uint8_t>& vessel, double rrIntervalMs,
    const std::string& name) {
  auto plane = pipeline::planeAcrossLine(slice, fromLps, toLps);
  plane.name = name;
  return pipeline::alongNetFlow(plane, corrected, vessel, rrIntervalMs);
}

std::string unusedPlaneName(const std::vector<pipeline::MeasurementPlaneParameters>& planes) {
  for (std::size_t i = 0;; ++i) {
    const std::string name = pipeline::defaultPlaneName(i);
    if (std::none_of(planes.begin(), planes.end(),
                     [&](const auto& plane) { return plane.name == name; }))
      return name;
  }
}

}  // namespace flowlens::review
