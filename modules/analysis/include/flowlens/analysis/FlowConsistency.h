#pragma once
// Internal consistency of the flow through the measurement planes, as the 2023 4D flow CMR
// consensus asks of a workup (docs/methods/clinical-numbers.md): what flows in through a vessel's
// inlet planes must flow out through its outlet planes, and Qp/Qs when the planes say which are
// the pulmonary and the systemic flow.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flowlens::analysis {

// Above this share of the inflow, a check's bias is flagged.
inline constexpr double kConsistencyWarningFraction = 0.10;

// One balance: the net volume through the inlet planes against that through the outlet planes
// (e.g. the ascending aorta against the descending aorta and the arch's branches).
struct ConsistencyCheck {
  std::string name;
  std::vector<std::string> inlets, outlets;  // plane names
};

struct ConsistencyResult {
  ConsistencyCheck check;
  double inletMl = 0.0, outletsMl = 0.0;  // net volumes over the cycle
  double relativeBias = 0.0;              // (outlets - inlet) / inlet; 0 without inflow
  bool flagged = false;                   // |relativeBias| above the warning fraction
};

// A plane's name and its net volume over the cycle (ml, in its forward sense).
using PlaneVolume = std::pair<std::string, double>;

// Each check on the planes' volumes; with no check given and two planes or more, the first plane
// against the others ("the first plane against the others"). Throws std::invalid_argument naming
// a check's plane that is not among the planes.
std::vector<ConsistencyResult> checkConsistency(const std::vector<PlaneVolume>& planes,
                                                const std::vector<ConsistencyCheck>& checks,
                                                double warningFraction);

// Qp/Qs: the pulmonary plane's volume over the systemic one's, when one plane is named for each
// (case and spaces aside: "Qp", "MPA" or a name holding "pulmonary"; "Qs", "AAo" or a name holding
// "ascending"), and the systemic volume is not 0.
std::optional<double> qpQs(const std::vector<PlaneVolume>& planes);

}  // namespace flowlens::analysis
