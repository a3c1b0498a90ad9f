#pragma once
// A phantom study written as a user would receive it: DICOM in a vendor's conventions, its
// ground truth (.vti) and a description (phantom.json). The recipe's defaults are the built-in
// phantom case that the CLI's `phantom`, the workstation's "Open phantom" and the tests use.

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

#include "flowlens/core/Geometry.h"
#include "flowlens/core/Progress.h"
#include "flowlens/dicom/PhantomStudyWriter.h"

namespace flowlens::pipeline {

struct PhantomRecipe {
  dicom::VendorStyle style = dicom::VendorStyle::Siemens;
  dicom::StudyVariant variant = dicom::StudyVariant::Usual;
  std::string shape = "aorta";  // phantom::phantomNames()
  std::array<int, 3> size = {192, 144, 26};
  Eigen::Vector3d spacingMm{1.7, 1.7, 2.2};
  std::string orientation = "sagittal";               // phantom::standardOrientation
  Eigen::Vector3d tiltDeg = Eigen::Vector3d::Zero();  // the grid's rotation about L, P, S
  double vencCmS = 150.0;
  double peakVelocityCmS = 120.0;
  double snr = 15.0;   // 0: noiseless
  int eddyOrder = -1;  // -1: no eddy-current background
  double eddyAmplitudeCmS = 2.0;
  int foldOverRows = 0;
  std::uint64_t seed = 1;
  int frames = 20;
  double rrIntervalMs = 1000.0;
  bool airAroundBody = true;
};

struct WrittenPhantom {
  std::size_t dicomFiles = 0;
  VolumeGeometry geometry;
};

// Writes DIR/dicom (the study), DIR/truth (truth.pvd of velocity_true, static.vti) and
// DIR/phantom.json into `dir`, which appears complete or not at all (a staged directory; only a
// new, empty or earlier FlowLens result directory is replaced). Throws InputError for a recipe
// that cannot be simulated (unknown shape or orientation, a variant of another style).
WrittenPhantom writePhantomCase(const PhantomRecipe& recipe, const std::filesystem::path& dir,
                                const Progress& progress = {});

}  // namespace flowlens::pipeline
