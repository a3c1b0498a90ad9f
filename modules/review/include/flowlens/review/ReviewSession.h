#pragma once
// The state of a review in the workstation, saved and restored as a versioned JSON file: the
// case, its parameters, the time, the cursor, what the slices show, the measurement planes, the
// selection, the 3D camera and the window's layout. Written atomically; reading refuses what it
// does not know, naming the key. Version 1 files (one plane, "measurement_plane") and version 2
// ones (one window for the three slice views, "slice_window") still read.

#include <Eigen/Dense>
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "flowlens/core/Geometry.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/render/Camera.h"
#include "flowlens/review/DegreeOfInterest.h"
#include "flowlens/review/SessionCutaways.h"

namespace flowlens::review {

struct ReviewSession {
  static constexpr int kVersion = 3;
  std::string input;  // the DICOM folder or exported study
  pipeline::CaseParameters parameters;
  int frame = 0;
  Eigen::Vector3d cursorLps = Eigen::Vector3d::Zero();  // mm
  std::string sliceQuantity = "magnitude";              // the slice views' quantity
  std::string
      sliceOverlay;  // the slice views' velocity overlay, as the toolbar names it ("": none)
  // Each slice view's window (low, high in the quantity's unit), by SliceOrientation (axial,
  // coronal, sagittal); none: the automatic one. Linked: a window dragged in one view is set in
  // the others.
  std::array<std::optional<std::array<double, 2>>, 3> sliceWindows;
  bool linkedSliceWindows = false;
  // The measurement planes the reader placed, each with its name and lumen contour, and the one
  // the cross-section view shows (-1: none). The workstation measures these: planes in a
  // session's parameters (quantification.planes) join them when it is read, after them.
  std::vector<pipeline::MeasurementPlaneParameters> planes;
  int selectedPlane = -1;
  // The selection (absent from older sessions): the vortex track picked in 3D (0: none), or the
  // box brushed in the scatterplot, brushed again on the results when they are in.
  int selectedTrack = 0;
  std::optional<BrushedBox> brush;
  SessionCutaways cutaways;  // absent from older sessions
  // The 3D camera: target (LPS mm), unit direction to the eye, up, distance (mm).
  std::array<double, 3> cameraTargetLps{0, 0, 0}, cameraEyeDirection{0, -1, 0}, cameraUp{0, 0, 1};
  double cameraDistanceMm = 300.0;
  std::string windowLayout;  // the window's dock layout, as its toolkit saves it (base64)
};

// The 3D camera a session keeps, and back.
render::Camera sessionCamera(const ReviewSession& session);
void keepCamera(ReviewSession& session, const render::Camera& camera);

// Where the cursor starts on a case no session placed it on: the centre of the volume.
Eigen::Vector3d startingCursorLps(const VolumeGeometry& grid);

// What a new analysis of the case makes of a review: its tracks and voxels are of other results,
// so the selection (picked track, brushed box) goes.
void forgetSelection(ReviewSession& session);

nlohmann::json toJson(const ReviewSession& session);
ReviewSession sessionFromJson(const nlohmann::json& json, const std::string& source);

// Sessions end in ".flowlens.json" (what the Open dialog lists): `file` with it added when the
// name lacks it ("review" -> "review.flowlens.json", "review.json" -> "review.flowlens.json").
inline constexpr const char* kSessionExtension = ".flowlens.json";
std::filesystem::path sessionFileName(const std::filesystem::path& file);

void writeSession(const ReviewSession& session, const std::filesystem::path& file);
ReviewSession readSession(const std::filesystem::path& file);  // throws InputError

}  // namespace flowlens::review
