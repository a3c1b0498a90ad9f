#pragma once
// The DICOM conventions FlowLens reads and writes for phase-contrast MRI
// (docs/dicom-conventions.md describes each).

#include <array>
#include <string>
#include <vector>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::dicom {

enum class VendorStyle { Siemens, GE, Philips, Enhanced };

std::string styleName(VendorStyle style);  // "siemens", "ge", "philips", "enhanced"
// Parses a style name; throws InputError listing the known names.
VendorStyle parseStyle(const std::string& name);
std::vector<std::string> styleNames();  // in the enum's order

// The velocity-encoding axes (unit vectors, LPS) that a scanner of this style uses for images on
// `grid`: GE and Philips encode along the patient axes L, P, S; Siemens along the image axes its
// codes name (SiemensEncoding.h: the slice normal and the in-plane axes nearest to P and S on a
// sagittal slab, signed as verified on clinical data); the Enhanced MR writer encodes along the
// image axes too, so that oblique encoding vectors are exercised.
std::array<EncodingAxis, 3> encodingAxesFor(VendorStyle style, const VolumeGeometry& grid,
                                            double vencCmS);

}  // namespace flowlens::dicom
