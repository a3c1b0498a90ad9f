#include "flowlens/review/PlanePlacement.h"

#include "flowlens/pipeline/PlaneFlow.h"

namespace flowlens::review {

pipeline::MeasurementPlaneParameters planeDrawnAcross(
    const PatientSlice& slice, const Eigen::Vector3d& fromLps, const Eigen::Vector3d& toLps,
    const FlowSeries& corrected, const std::vector<std::uint8_t>& vessel, double rrIntervalMs) {
  auto plane = pipeline::planeAcrossLine(slice, fromLps, toLps);
  plane.name = pipeline::defaultPlaneName(0);
  return pipeline::alongNetFlow(plane, corrected, vessel, rrIntervalMs);
}

}  // namespace flowlens::review
