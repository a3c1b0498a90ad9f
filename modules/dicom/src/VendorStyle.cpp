#include "flowlens/dicom/VendorStyle.h"

#include "flowlens/core/Error.h"

namespace flowlens::dicom {

std::string styleName(VendorStyle style) {
  switch (style) {
    case VendorStyle::Siemens:
      return "siemens";
    case VendorStyle::GE:
      return "ge";
    case VendorStyle::Philips:
      return "philips";
    case VendorStyle::Enhanced:
      return "enhanced";
  }
  return "unknown";
}

VendorStyle parseStyle(const std::string& name) {
  for (VendorStyle s :
       {VendorStyle::Siemens, VendorStyle::GE, VendorStyle::Philips, VendorStyle::Enhanced}) {
    if (styleName(s) == name) return s;
  }
  throw InputError("unknown DICOM style '" + name + "' (known: siemens, ge, philips, enhanced)");
}

std::array<EncodingAxis, 3> encodingAxesFor(VendorStyle style, const VolumeGeometry& grid,
                                            double vencCmS) {
  std::array<EncodingAxis, 3> axes;
  for (int e = 0; e < 3; ++e) {
    axes[e].vencCmS = vencCmS;
    axes[e].directionLps = (style == VendorStyle::Siemens || style == VendorStyle::GE)
                               ? Eigen::Vector3d::Unit(e)
                               : Eigen::Vector3d(grid.direction.col(e));
  }
  return axes;
}

}  // namespace flowlens::dicom
