#pragma once
// Parts of the DICOM writer shared by the classic and the Enhanced MR layouts (internal).

#include <dcmtk/dcmdata/dctk.h>

#include <filesystem>
#include <string>

#include "flowlens/dicom/PhantomStudyWriter.h"

namespace flowlens::dicom::detail {

// UIDs and fixed facts shared by every file of one written study.
struct StudyContext {
  const phantom::SimulatedAcquisition* acquisition = nullptr;
  StudyWriteOptions options;
  std::string studyUid;
  std::string frameOfReferenceUid;
  std::string seriesUid[4];  // magnitude, velocity axis 0, 1, 2
  std::string dimensionOrganizationUid;
  std::string manufacturer;
  std::string model;
  std::string date = "20261214";
  std::string time = "120000";
};

std::string newUid();
// Patient, General Study, General Series, Frame of Reference, General Equipment, SOP Common.
void writeCommonModules(DcmDataset& ds, const StudyContext& ctx, int role, int seriesNumber,
                        const std::string& seriesDescription, const std::string& sopClassUid);
// Saves a dataset as a DICOM Part 10 file in explicit VR little endian; throws InputError.
void saveDataset(DcmFileFormat& file, const std::filesystem::path& path);

// Stored pixel values for one image plane.
Uint16 clampStored(double value, int bitsStored);
Uint16 magnitudeStored(float magnitude);  // 12-bit, blood about 1000

std::size_t writeEnhancedStudy(const StudyContext& ctx, const std::filesystem::path& directory,
                               const Progress& progress);

}  // namespace flowlens::dicom::detail
