#pragma once
// The measurement planes' table as a reader exports it: one CSV row per plane (where it is and
// what flows through it) and one CSV of the curves (each plane's flow rate and peak velocity per
// frame). Units are in the column names; both files are written atomically.

#include <filesystem>
#include <string>
#include <vector>

#include "flowlens/analysis/FlowQuantification.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/CasePressure.h"
#include "flowlens/pipeline/CasePulseWave.h"

namespace flowlens::review {

// `flows[i]` is the flow through `planes[i]`; `triggerTimesMs` the study's frames.
void writePlaneTable(const std::vector<pipeline::MeasurementPlaneParameters>& planes,
                     const std::vector<analysis::FlowThroughPlane>& flows,
                     const std::filesystem::path& file);
void writePlaneCurves(const std::vector<pipeline::MeasurementPlaneParameters>& planes,
                      const std::vector<analysis::FlowThroughPlane>& flows,
                      const std::vector<double>& triggerTimesMs, const std::filesystem::path& file);
// Where the curves go beside a table file: "planes.csv" -> "planes_curves.csv".
std::filesystem::path curvesFileBeside(const std::filesystem::path& tableFile);

// The planes' flow consistency for the reader, one line per balance and one for Qp/Qs:
// "the first plane against the others: 52.9 ml out against 54.3 ml in, -2.6 % (within 10 %)".
// `parameters` holds the checks (pipeline::planeConsistency); its planes are replaced by
// `planes`. A check naming a plane there is not gives a line saying so. "" with no balance.
std::string planeConsistencyText(const pipeline::CaseParameters& parameters,
                                 const std::vector<pipeline::MeasurementPlaneParameters>& planes,
                                 const std::vector<analysis::FlowThroughPlane>& flows);

// The pulse wave velocity along the planes for the reader: "pulse wave velocity 5.1 m/s
// (cross-correlation; time to foot 4.8, to upstroke 5.0) over 190 mm of centreline from
// ascending to descending"; "" with fewer than two planes, else why it was not measured.
std::string pulseWaveText(const pipeline::PulseWave& wave);

// The pressure drop from each plane to the next for the reader, one line each: "pressure drop
// upstream to throat 2.7 mmHg at 200 ms (work-energy)", or why it was not measured; "" without
// drops. `triggerTimesMs` the frames the drops are per.
std::string pressureDropText(const std::vector<pipeline::PressureDrop>& drops,
                             const std::vector<double>& triggerTimesMs);

}  // namespace flowlens::review
