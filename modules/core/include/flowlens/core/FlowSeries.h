#pragma once
// The in-memory 4D flow study: geometry, time frames, magnitude and velocity (cm/s, LPS).

#include <array>
#include <string>
#include <vector>

#include "flowlens/core/Geometry.h"
#include "flowlens/core/VoxelArray.h"

namespace flowlens {

// Who the images are of. Kept apart from everything else so a study can be anonymised by
// clearing this one struct.
struct PatientInfo {
  std::string name;
  std::string id;
  std::string birthDate;  // DICOM DA, YYYYMMDD
  std::string sex;
};

// Acquisition and study facts that are not patient-identifying on their own.
struct StudyInfo {
  std::string studyInstanceUid;
  std::string studyDate;  // DICOM DA
  std::string studyDescription;
  std::string frameOfReferenceUid;
  std::string manufacturer;
  std::string modelName;
  double fieldStrengthT = 0.0;
};

// One velocity-encoding direction: unit vector in LPS and VENC in cm/s.
struct EncodingAxis {
  Eigen::Vector3d directionLps{1.0, 0.0, 0.0};
  double vencCmS = 0.0;
};

// Where the data came from and how it was read, so every result can say how it was made.
struct Provenance {
  std::string source;       // directory or file the study was read from
  std::string vendorStyle;  // "siemens", "ge", "philips", "enhanced", "phantom"
  std::vector<std::string> seriesInstanceUids;
  std::vector<std::string> seriesDescriptions;
  std::size_t fileCount = 0;
  std::string software;            // "FlowLens <version>"
  std::vector<std::string> notes;  // overrides applied, conventions assumed, warnings
};

// A time-resolved 3D phase-contrast study. Frames are ordered by trigger time over one RR
// interval; each frame holds one scalar magnitude volume (scanner units) and the velocity as
// three volumes of components along patient L, P and S in cm/s (structure of arrays, voxel order
// of VolumeGeometry::linearIndex).
struct FlowSeries {
  VolumeGeometry geometry;
  std::vector<double> triggerTimesMs;
  std::array<EncodingAxis, 3> encoding;
  std::vector<FloatVolume> magnitude;                   // [frame][voxel]
  std::vector<std::array<FloatVolume, 3>> velocityCmS;  // [frame][L,P,S][voxel]
  PatientInfo patient;
  StudyInfo study;
  Provenance provenance;

  std::size_t frameCount() const { return triggerTimesMs.size(); }
  // Allocates magnitude and velocity volumes for `frames` frames of `grid`, zero-filled unless
  // `zeroed` is false (for a caller that writes every voxel itself).
  void allocate(const VolumeGeometry& grid, std::size_t frames, bool zeroed = true);
  // Throws std::logic_error when array sizes disagree with the geometry and frame count.
  void checkConsistent() const;
  // The velocity step of 12-bit phase images at the smallest VENC (2 VENC over 4096 stored
  // values), cm/s: the least velocity uncertainty any study has, the noise floor of a noiseless
  // one.
  double phaseQuantisationStepCmS() const;
  // That step's rounding noise, step / sqrt(12) (cm/s, RMS): the velocity noise floor.
  double phaseQuantisationNoiseCmS() const;
};

}  // namespace flowlens
