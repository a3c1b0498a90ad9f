#pragma once
// Writes a simulated acquisition as a DICOM study in one vendor's conventions.

#include <filesystem>
#include <string>
#include <vector>

#include "flowlens/core/Progress.h"
#include "flowlens/dicom/VendorStyle.h"
#include "flowlens/phantom/MrForwardModel.h"

namespace flowlens::dicom {

// Header forms that real scanners write besides a style's usual one. Every one imports to the same
// velocities; docs/dicom-conventions.md names the public source of each.
enum class StudyVariant {
  Usual,
  SiemensPrivateFlowCode,  // siemens: the flow code only in (0051,xx14) ("v150_through"), Avanto
  SiemensXaEnhanced,       // siemens: Enhanced MR objects of Numaris X (XA), the flow code and
                           // FlowVENC only in the per-frame private sequence (0021,xxFE)
  GeComplexDifference,     // ge: an extra complex-difference image (vas_collapse 7) per slice and
                           // frame, in the magnitude series
  GeScaleDisagrees,        // ge: Velocity Encode Scale x pi 10 % above the (0019,xxCC) VENC
  PhilipsPcVelocityOnly,   // philips: no (0018,9090) vector; the axis from PC Velocity (2001,xx1A)
};

// The variant's name ("usual", "private-flow-code", "xa-enhanced", "complex-difference",
// "scale-disagrees", "pc-velocity-only").
std::string variantName(StudyVariant variant);
// Parses a variant name for a style; throws InputError naming the style's variants.
StudyVariant parseVariant(const std::string& name, VendorStyle style);
std::vector<std::string> variantNames();  // every style's, "usual" first

struct StudyWriteOptions {
  VendorStyle style = VendorStyle::Siemens;
  StudyVariant variant = StudyVariant::Usual;  // must be one of the style's (parseVariant)
  std::string patientName = "PHANTOM^FLOWLENS";
  std::string patientId = "FLOWLENS-PHANTOM";
  std::string patientBirthDate = "19700101";
  std::string patientSex = "O";
  std::string studyDescription = "FlowLens 4D flow phantom";
  double rrIntervalMs = 1000.0;
};

// Writes every image of `acquisition` into `directory` (created if needed): for the classic
// styles one file per image in four series (magnitude and one per encoding axis); for Enhanced
// MR (and Siemens XA) one multi-frame object per series member. The acquisition's encoding axes
// must be those of encodingAxesFor(style, ...). Returns the number of files written. Throws
// InputError.
std::size_t writePhantomStudy(const phantom::SimulatedAcquisition& acquisition,
                              const StudyWriteOptions& options,
                              const std::filesystem::path& directory,
                              const Progress& progress = {});

}  // namespace flowlens::dicom
