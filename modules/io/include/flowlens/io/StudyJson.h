#pragma once
// JSON descriptions of a study: geometry, encoding, frames, metadata and provenance, with units
// in the key names (mm, ms, cm/s) and the patient frame named (LPS).

#include <nlohmann/json.hpp>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::io {

nlohmann::json geometryToJson(const VolumeGeometry& g);
// JSON text (indented by 2) in which a string that is not valid UTF-8 (header text no
// character set could decode, a path) has its bad bytes replaced by U+FFFD instead of throwing:
// what the outputs that carry header text are written with.
std::string jsonText(const nlohmann::json& json);
// Everything about a study except its pixel data. Patient fields go under "patient" only.
nlohmann::json studyToJson(const FlowSeries& series);

}  // namespace flowlens::io
