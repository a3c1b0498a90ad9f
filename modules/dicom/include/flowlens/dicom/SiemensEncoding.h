#pragma once
// Siemens flow-encoding codes and the directions they stand for. The codes are relative to the
// image, not to the patient: `through` (`in` in SequenceName) is the slice normal, and
// `inplane_rl`, `inplane_ap`, `inplane_fh` (`rl`, `ap`, `fh`) are the in-plane image axis (row
// or column direction) that lies closest to that patient axis; on an oblique slab these are the
// tilted image axes. The sign of a positive stored value, as verified on clinical data
// (SlicerHeart's SIEMENS_AXIS_CONFIGURATIONS): `through`, `ap` and `fh` point to the positive
// end (L, P or S) of the patient axis nearest to them, `rl` points to R, the negative L.
// Axial slabs are not verified: the same rule is applied, and the encoding-direction check on
// the data is the judge.

#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>

namespace flowlens::dicom {

// The LPS unit vector a positive stored value means, for a code ("in", "through", "rl", "ap",
// "fh", any case); nullopt for an unknown code.
std::optional<Eigen::Vector3d> siemensEncodingDirection(const std::string& code,
                                                        const Eigen::Vector3d& rowDirection,
                                                        const Eigen::Vector3d& columnDirection);

// The three codes a Siemens 4D flow scan on these image axes uses, one per patient axis L, P, S:
// `in` for the axis the slice normal is nearest to, the in-plane code for the other two.
std::array<std::string, 3> siemensCodesFor(const Eigen::Vector3d& rowDirection,
                                           const Eigen::Vector3d& columnDirection);

// The private-string form of a flow code, as (0051,xx14) and (0021,xx29) hold it:
// "v150_through" for `in`, "v150_inplane_ap" for `ap`.
std::string siemensPrivateFlowCode(const std::string& code, int vencCmS);

}  // namespace flowlens::dicom
