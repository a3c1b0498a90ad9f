#pragma once
// Scanning a directory tree for phase-contrast MRI images and recognising what each one is.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Progress.h"

namespace flowlens::dicom {

enum class ImageRole { Magnitude, Velocity };

// How stored pixel values become physical values: value = stored * slope + intercept, then
// velocity in cm/s by `unit`.
struct PixelMapping {
  // MmPerS: v [cm/s] = value / 10 (GE: the pixel is phase x VENC / pi, i.e. mm/s).
  enum class Unit { AsIs, CmPerS, MmPerS, FractionOfVenc };
  double slope = 1.0;
  double intercept = 0.0;
  Unit unit = Unit::AsIs;
  double centre = 0.0;  // FractionOfVenc: v = (value - centre) / halfRange * VENC
  double halfRange = 1.0;
};

// One 2D image: a single-frame file, or one frame of a multi-frame file.
struct ImageRecord {
  std::filesystem::path file;
  int frameInFile = -1;         // -1: single-frame file
  std::size_t seriesIndex = 0;  // into ScanResult::series
  ImageRole role = ImageRole::Magnitude;
  int rows = 0, columns = 0;
  int bitsAllocated = 16, bitsStored = 16, pixelRepresentation = 0;
  Eigen::Vector3d rowDirection = Eigen::Vector3d::UnitX();     // LPS
  Eigen::Vector3d columnDirection = Eigen::Vector3d::UnitY();  // LPS
  Eigen::Vector3d positionLps = Eigen::Vector3d::Zero();       // centre of the first pixel, mm
  double rowSpacingMm = 1.0;                                   // PixelSpacing[0]: between rows
  double columnSpacingMm = 1.0;                                // PixelSpacing[1]: between columns
  std::optional<double> spacingBetweenSlicesMm;  // as the header says; positions decide
  std::optional<double> triggerTimeMs;
  Eigen::Vector3d encodingDirectionLps = Eigen::Vector3d::Zero();  // velocity only
  std::optional<double> vencCmS;
  std::string vencProblem;    // a header VENC that could not be used, and why (vencCmS then empty)
  std::string encodingLabel;  // as the headers name it: "rl", "vas_collapse 3", "M", ...
  PixelMapping mapping;
  // Where native little-endian pixel data starts in the file (0: unknown, decode with DCMTK).
  std::uint64_t pixelDataOffset = 0;
  bool explicitVr = true;  // how the element header before pixelDataOffset is encoded
};

// A series as found on disk, used or not.
struct SeriesSummary {
  std::string studyInstanceUid;
  std::string seriesInstanceUid;
  std::string frameOfReferenceUid;
  int seriesNumber = 0;
  std::string description;
  std::string modality;
  std::string manufacturer;
  // What ties the series of one acquisition together: AcquisitionNumber (Siemens, Philips) and
  // SeriesTime (GE writes each component as its own series at one SeriesTime).
  std::string acquisitionNumber;
  std::string seriesTime;
  std::string vendorStyle;  // "siemens", "ge", "philips", "enhanced", "siemens-xa-enhanced", or ""
                            // when not PC-MRI
  std::size_t fileCount = 0;
  std::size_t imageCount = 0;
  std::size_t magnitudeImages = 0;
  std::size_t velocityImages = 0;
  std::string ignoredReason;       // non-empty when no image of the series is used
  std::string vencSource;          // which header gave VENC
  std::vector<std::string> notes;  // what recognition had to assume or found doubtful, once each
  std::string label() const;       // "series 12 '4D flow velocity L' (1.2.3...)"
};

struct ScanResult {
  std::filesystem::path root;
  std::size_t filesSeen = 0;
  std::vector<ImageRecord> images;
  std::vector<SeriesSummary> series;
  std::vector<std::string> warnings;  // files skipped and why
  PatientInfo patient;                // from the first phase-contrast image
  std::vector<StudyInfo> studies;
};

// Reads the headers of every file below `root` (recursively; files a DICOMDIR references are
// included) and recognises the PC-MRI role of each image. Files that are not DICOM, unreadable
// or truncated are skipped with a warning that names them. Never modifies the files.
// Throws InputError when `root` does not exist.
ScanResult scanDirectory(const std::filesystem::path& root, const Progress& progress = {});

}  // namespace flowlens::dicom
