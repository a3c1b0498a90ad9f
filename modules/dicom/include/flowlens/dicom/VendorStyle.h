#pragma once
// The DICOM conventions FlowLens reads and writes for phase-contrast MRI
// (docs/dicom-conventions.md describes each).

#include <array>
#include <string>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::dicom {

enum class VendorStyle { Siemens, GE, Philips, Enhanced };

std::string styleName(VendorStyle style);  // "siemens", "ge", "philips", "enhanced"
// Parses a style name; throws InputError listing the known names.
VendorStyle parseStyle(const std::string& name);

// The velocity-encoding axes (unit vectors, LPS) that a scanner of this style uses for images on
// `grid`: Siemens and GE encode along the patient axes L, P, S; Philips along its measurement
// axes M (image rows), P (image columns, the phase-encoding direction we write) and S (slice
// normal); the Enhanced MR writer encodes along the image axes too, so that oblique encoding
// vectors are exercised.
std::array<EncodingAxis, 3> encodingAxesFor(VendorStyle style, const VolumeGeometry& grid,
                                            double vencCmS);

}  // namespace flowlens::dicom
