#pragma once
// Recognition of vendor PC-MRI conventions in one file's header (internal).

#include <dcmtk/dcmdata/dctk.h>

#include <string>
#include <vector>

#include "flowlens/dicom/StudyScanner.h"

namespace flowlens::dicom::detail {

// The outcome for one file: its images, or why it is not used.
struct FileRecognition {
  std::string vendorStyle;
  std::vector<ImageRecord> images;
  std::string ignoredReason;  // non-empty: nothing in the file is used
  std::string vencSource;
  std::string note;  // an assumption or a doubt about the file's conventions, for the provenance
};

// Classic single-frame MR images (Siemens, GE, Philips conventions).
FileRecognition recogniseClassic(DcmDataset& ds, const ImageRecord& base);
// Enhanced MR multi-frame objects: one record per frame.
FileRecognition recogniseEnhanced(DcmDataset& ds, const ImageRecord& base);

}  // namespace flowlens::dicom::detail
