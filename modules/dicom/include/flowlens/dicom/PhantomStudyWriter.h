#pragma once
// Writes a simulated acquisition as a DICOM study in one vendor's conventions.

#include <filesystem>
#include <string>

#include "flowlens/core/Progress.h"
#include "flowlens/dicom/VendorStyle.h"
#include "flowlens/phantom/MrForwardModel.h"

namespace flowlens::dicom {

struct StudyWriteOptions {
  VendorStyle style = VendorStyle::Siemens;
  std::string patientName = "PHANTOM^FLOWLENS";
  std::string patientId = "FLOWLENS-PHANTOM";
  std::string patientBirthDate = "19700101";
  std::string patientSex = "O";
  std::string studyDescription = "FlowLens 4D flow phantom";
  double rrIntervalMs = 1000.0;
};

// Writes every image of `acquisition` into `directory` (created if needed): for the classic
// styles one file per image in four series (magnitude and one per encoding axis); for Enhanced
// MR one multi-frame object per series member. The acquisition's encoding axes must be those of
// encodingAxesFor(style, ...). Returns the number of files written. Throws InputError.
std::size_t writePhantomStudy(const phantom::SimulatedAcquisition& acquisition,
                              const StudyWriteOptions& options,
                              const std::filesystem::path& directory,
                              const Progress& progress = {});

}  // namespace flowlens::dicom
