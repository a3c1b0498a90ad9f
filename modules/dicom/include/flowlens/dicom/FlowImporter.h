#pragma once
// Assembling a FlowSeries (velocity in cm/s along LPS) from scanned PC-MRI images.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/dicom/StudyScanner.h"

namespace flowlens::dicom {

// The VENC a header or an override may give, in cm/s: a header value outside it (0, negative,
// 1e308) is refused naming the element, never used.
inline constexpr double kMinVencCmS = 0.1;
inline constexpr double kMaxVencCmS = 10000.0;

struct ImportOptions {
  // VENC in cm/s for every encoding axis (one value) or per axis in L, P, S order; replaces
  // the headers' value (which anonymisers may have removed); within kMinVencCmS..kMaxVencCmS.
  std::vector<double> vencOverrideCmS;
  // Reorder the components after conversion to LPS: new component a (L, P, S) is the converted
  // component permute[a] (the encoding-direction check names the one the data prefers).
  std::array<int, 3> permute{0, 1, 2};
  // Negate the L, P or S velocity component after conversion to LPS (and after permute).
  std::array<bool, 3> flip{false, false, false};
  // Which study to use when the input holds several PC-MRI studies (empty: the only one).
  std::string studyInstanceUid;
  // Which magnitude series to use (its SeriesNumber) when several fit; 0: chosen automatically.
  int magnitudeSeriesNumber = 0;

  bool operator==(const ImportOptions&) const = default;
};

// How the images map onto the 4D grid: found before any pixel is decoded.
struct ImportPlan {
  VolumeGeometry geometry;
  std::vector<double> triggerTimesMs;  // per frame: mean over the magnitude slices
  std::array<EncodingAxis, 3> encoding;
  std::string vendorStyle;
  std::size_t magnitudeSeries = 0;  // index into ScanResult::series
  std::array<std::size_t, 3> velocitySeries{};
  // placement[component][frame * slices + slice] = index into ScanResult::images;
  // component 0 is magnitude, 1..3 the velocity axes in `encoding` order.
  std::array<std::vector<std::size_t>, 4> placement;
  std::vector<std::string> notes;  // overrides applied, series not used and why
};

// Finds the one PC-MRI series set in `scan` and lays it out. Throws InputError listing every
// problem: missing or duplicated slices or frames (which series, slice position and frame),
// inconsistent geometry between series, unknown VENC (suggesting the override), no or several
// PC-MRI sets. Series not used are added to the scan's summaries with their reason.
ImportPlan planImport(ScanResult& scan, const ImportOptions& options);

// Every series (index into scan.series, ascending) an image of the plan comes from: a file whose
// Series Instance UID alone differs (a damaged byte) still takes its place by series number,
// direction and position, and its series is then used too.
std::vector<std::size_t> seriesUsedBy(const ScanResult& scan, const ImportPlan& plan);

// Decodes the planned images and converts them to cm/s along L, P, S.
FlowSeries decodeImport(const ScanResult& scan, const ImportPlan& plan,
                        const ImportOptions& options, const Progress& progress = {});

// scanDirectory + planImport + decodeImport.
FlowSeries importFlowStudy(const std::filesystem::path& root, const ImportOptions& options,
                           const Progress& progress = {});

}  // namespace flowlens::dicom
