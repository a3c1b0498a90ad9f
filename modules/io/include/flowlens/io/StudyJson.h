#pragma once
// JSON descriptions of a study: geometry, encoding, frames, metadata and provenance, with units
// in the key names (mm, ms, cm/s) and the patient frame named (LPS).

#include <nlohmann/json.hpp>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::io {

nlohmann::json geometryToJson(const VolumeGeometry& g);
// Everything about a study except its pixel data. Patient fields go under "patient" only.
nlohmann::json studyToJson(const FlowSeries& series);

}  // namespace flowlens::io
