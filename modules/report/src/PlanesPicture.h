#pragma once
// Internal: the report's picture of where the measurement planes lie.

#include <nlohmann/json.hpp>
#include <string>

#include "flowlens/io/VtiFile.h"

namespace flowlens::report {

// Two projections of the vessel mask (`vessel_mask` of segmentation.vti), coronal (seen from
// the front: the patient's left on the right, S up) and sagittal (seen from the patient's left:
// anterior on the left, S up), each plane's disk (or lumen outline) drawn on them with its name and
// an arrow along its forward direction; `planes` is metrics.json's flow.planes, `parameters` the
// case's parameters (for the planes' centres, radii and lumen outlines: a plane with an outline is
// drawn as that outline). Inline SVG, LPS mm.
std::string planesPictureSvg(const io::VtiContents& segmentation, const nlohmann::json& planes,
                             const nlohmann::json& parameters);

}  // namespace flowlens::report
