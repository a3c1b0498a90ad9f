#pragma once
// What a slice view can show, from whatever the case has so far: the study as imported (at once,
// before any stage ran) or corrected, its segmentation and its analysis. Each quantity has one
// name with its unit (the session keeps it), a colour map (grey, or a map symmetric about 0 for
// signed quantities) and a default window in its unit.

#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flowlens/analysis/VortexDetection.h"
#include "flowlens/core/FlowSeries.h"
#include "flowlens/pipeline/StageResults.h"
#include "flowlens/segment/VesselSegmentation.h"

namespace flowlens::review {

enum class SliceQuantity {
  Magnitude,
  VelocityL,  // the velocity's components along L, P and S, cm/s
  VelocityP,
  VelocityS,
  Speed,
  // The phase each encoding measured, pi (v . d_e) / VENC_e wrapped into [-pi, pi) (rad): on
  // the imported study the scanner's phase image; aliasing shows as a jump from +pi to -pi.
  Phase1,
  Phase2,
  Phase3,
  Pcmra,
  Lambda2,
  ResidualVorticity,
};

std::vector<SliceQuantity> sliceQuantities();  // in the order above
// "magnitude", "v_L (cm/s)", "|v| (cm/s)", "phase 1 (rad)", "PCMRA", "lambda2 (1/s^2)", ...:
// the voxel attributes' names (DegreeOfInterest.h) where they are the same quantity.
std::string sliceQuantityName(SliceQuantity quantity);
std::optional<SliceQuantity> sliceQuantityNamed(const std::string& name);

// Blue below 0, red above, white at 0: the velocity components, the phases and lambda2.
bool isSigned(SliceQuantity quantity);
// Defined in the vessel only (0 elsewhere): the vortex criteria.
bool inVesselOnly(SliceQuantity quantity);

// What the views have of a case, as far as it has got (null: not yet).
struct SliceSources {
  const FlowSeries* study =
      nullptr;  // the corrected study once the correction ran, else as imported
  const segment::Segmentation* segmentation = nullptr;
  const analysis::VortexDetection* vortices = nullptr;
};
// The sources of a case's latest results (any may be null).
SliceSources sliceSources(const FlowSeries* study, const pipeline::SegmentationResult* segmentation,
                          const pipeline::AnalysisResult* analysis);
bool isAvailable(SliceQuantity quantity, const SliceSources& sources);

// The quantity over the whole grid at `frame` (clamped to the study's frames); empty when it is
// not available.
std::vector<float> quantityFrame(SliceQuantity quantity, const SliceSources& sources,
                                 std::size_t frame);

// The quantity at one voxel (index into the grid) of `frame`; 0 when it is not available.
double quantityAt(SliceQuantity quantity, const SliceSources& sources, std::size_t frame,
                  std::size_t voxel);

// What the voxel under the cursor holds: its (i, j, k), or nothing outside the grid, and the
// value of every quantity available there.
struct CursorValues {
  std::optional<std::array<int, 3>> voxel;
  std::vector<std::pair<SliceQuantity, double>> values;
};
CursorValues valuesAtCursor(const SliceSources& sources, const Eigen::Vector3d& cursorLps,
                            std::size_t frame);
// One line for the reader: "voxel 12, 30, 7 · magnitude 812 · v_L 12.3 cm/s · ...".
std::string readoutText(const CursorValues& values);

// The window a view opens with, in the quantity's unit, over the whole cycle: the phases
// [-pi, pi]; the speed 0 to its 99th percentile, and the velocity components +-the 99th
// percentile of |v_a|, over the vessel's voxels, or before a segmentation over the bright
// voxels (magnitude at or above its 80th percentile), not over the air, whose noise
// velocities would set it; the others their 1st to 99th percentiles (lambda2 symmetric about 0).
std::pair<double, double> defaultWindow(SliceQuantity quantity, const SliceSources& sources);
// The 1st to 99th percentile of the finite values (low to low + 1 when they are all alike; 0 to
// 1 when there are none): the grey window of an image without a window of its own.
std::pair<double, double> percentileWindow(std::vector<float> values);

// The windows a reader picks from for a quantity (low, high in its unit): "automatic"
// (defaultWindow) first; for the speed and the velocity components "the VENC" and "half the
// VENC" (0 to it, or +- it) when the study has one; for the others but the phases "full range"
// (the cycle's smallest to largest value; symmetric about 0 for a signed one).
struct WindowPreset {
  std::string name;
  double low = 0.0, high = 1.0;
};
std::vector<WindowPreset> windowPresets(SliceQuantity quantity, const SliceSources& sources);

}  // namespace flowlens::review
