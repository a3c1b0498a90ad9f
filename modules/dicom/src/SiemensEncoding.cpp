#include "flowlens/dicom/SiemensEncoding.h"

#include <algorithm>
#include <cctype>

namespace flowlens::dicom {
namespace {

// The patient axis (0 L, 1 P, 2 S) a direction lies closest to.
int nearestPatientAxis(const Eigen::Vector3d& d) {
  int best = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(d[a]) > std::abs(d[best])) best = a;
  return best;
}

// `d` or `-d`, whichever has a positive component along patient axis `axis`.
Eigen::Vector3d towardsPositive(const Eigen::Vector3d& d, int axis) {
  return d[axis] < 0 ? Eigen::Vector3d(-d) : d;
}

}  // namespace

std::optional<Eigen::Vector3d> siemensEncodingDirection(const std::string& code,
                                                        const Eigen::Vector3d& rowDirection,
                                                        const Eigen::Vector3d& columnDirection) {
  std::string c = code;
  std::transform(c.begin(), c.end(), c.begin(), [](unsigned char x) { return std::tolower(x); });
  if (c == "in" || c == "through") {
    const Eigen::Vector3d normal = rowDirection.cross(columnDirection).normalized();
    return towardsPositive(normal, nearestPatientAxis(normal));
  }
  int axis = -1;
  if (c == "rl") axis = 0;
  if (c == "ap") axis = 1;
  if (c == "fh") axis = 2;
  if (axis < 0) return std::nullopt;
  const Eigen::Vector3d& inPlane = std::abs(rowDirection[axis]) >= std::abs(columnDirection[axis])
                                       ? rowDirection
                                       : columnDirection;
  const Eigen::Vector3d d = towardsPositive(inPlane.normalized(), axis);
  return axis == 0 ? Eigen::Vector3d(-d) : d;  // rl: a positive value points to R
}

std::array<std::string, 3> siemensCodesFor(const Eigen::Vector3d& rowDirection,
                                           const Eigen::Vector3d& columnDirection) {
  static const char* kInPlane[3] = {"rl", "ap", "fh"};
  const int through = nearestPatientAxis(rowDirection.cross(columnDirection));
  std::array<std::string, 3> codes;
  for (int a = 0; a < 3; ++a) codes[a] = a == through ? "in" : kInPlane[a];
  return codes;
}

std::string siemensPrivateFlowCode(const std::string& code, int vencCmS) {
  std::string out = "v";  // appended, not "v" + ...: GCC 12 warns falsely on that (PR 105651)
  out += std::to_string(vencCmS);
  if (code == "in" || code == "through") {
    out += "_through";
  } else {
    out += "_inplane_";
    out += code;
  }
  return out;
}

}  // namespace flowlens::dicom
