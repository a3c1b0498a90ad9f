#include "flowlens/dicom/VendorStyle.h"

#include "flowlens/core/Error.h"
#include "flowlens/dicom/SiemensEncoding.h"

namespace flowlens::dicom {

std::vector<std::string> styleNames() {
  std::vector<std::string> names;
  for (auto s :
       {VendorStyle::Siemens, VendorStyle::GE, VendorStyle::Philips, VendorStyle::Enhanced})
    names.push_back(styleName(s));
  return names;
}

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
  const Eigen::Vector3d row = grid.direction.col(0), column = grid.direction.col(1);
  const auto siemensCodes = siemensCodesFor(row, column);
  for (int e = 0; e < 3; ++e) {
    axes[e].vencCmS = vencCmS;
    switch (style) {
      case VendorStyle::Siemens:
        axes[e].directionLps = *siemensEncodingDirection(siemensCodes[e], row, column);
        break;
      case VendorStyle::GE:
      case VendorStyle::Philips:
        axes[e].directionLps = Eigen::Vector3d::Unit(e);
        break;
      case VendorStyle::Enhanced:
        axes[e].directionLps = grid.direction.col(e);
        break;
    }
  }
  return axes;
}

}  // namespace flowlens::dicom
