#include "flowlens/pipeline/PhantomOptions.h"

#include <cmath>

#include "flowlens/core/Error.h"
#include "flowlens/dicom/FlowImporter.h"
#include "flowlens/phantom/Phantoms.h"

namespace flowlens::pipeline {
namespace {

// Three numbers along i, j, k or about L, P, S.
OptionSpec triple(const char* name, const char* valueName, std::string defaultValue, double low,
                  double high, const char* unit, const char* meaning) {
  OptionSpec spec = numberOption(name, valueName, 0, low, high, unit, meaning);
  spec.type = OptionType::NumberList;
  spec.count = 3;
  spec.defaultValue = std::move(defaultValue);
  return spec;
}

std::string joined(double a, double b, double c, const char* separator) {
  return shortestNumberText(a) + separator + shortestNumberText(b) + separator +
         shortestNumberText(c);
}

}  // namespace

std::vector<OptionSpec> phantomOptions() {
  const PhantomRecipe d;
  OptionSpec size = triple("size", "IxJxK", joined(d.size[0], d.size[1], d.size[2], "x"), 1, 1024,
                           "voxels", "the grid along i (image columns), j (rows), k (slices)");
  size.check = [size](const std::string& text) {
    for (double v : parseNumberList(size, text))
      if (v != std::floor(v)) throw InputError("--size needs whole positive numbers");
  };
  OptionSpec variant = choiceOption("variant", dicom::variantNames(), dicom::variantName(d.variant),
                                    "a header form real scanners of that style also write (below)");
  variant.valueName = "VARIANT";
  OptionSpec shape =
      choiceOption("shape", phantom::phantomNames(), d.shape, "the vessel and its flow (below)");
  shape.valueName = "SHAPE";
  return {
      choiceOption("style", dicom::styleNames(), dicom::styleName(d.style),
                   "DICOM conventions: classic single-frame `siemens`, `ge`, `philips`, or "
                   "`enhanced` (Enhanced MR multi-frame)"),
      variant,
      shape,
      size,
      triple("spacing", "IxJxK", joined(d.spacingMm[0], d.spacingMm[1], d.spacingMm[2], "x"), 0.01,
             100, "mm", "the voxel size along i, j, k"),
      integerOption("frames", "N", d.frames, 1, 500, "", "cardiac phases over one RR interval"),
      numberOption("rr-interval", "MS", d.rrIntervalMs, 1, 100000, "ms",
                   "the RR interval; frame f has trigger time f RR / frames"),
      choiceOption("orientation", phantom::standardOrientationNames(), d.orientation,
                   "`sagittal` (rows along P, columns towards I, slices towards R), `coronal` or "
                   "`axial`"),
      triple("tilt-deg", "L,P,S", joined(d.tiltDeg[0], d.tiltDeg[1], d.tiltDeg[2], ","), -360, 360,
             "degrees", "a further rotation of the grid about L, P and S (oblique slabs)"),
      numberOption("venc", "V", d.vencCmS, dicom::kMinVencCmS, dicom::kMaxVencCmS, "cm/s",
                   "VENC on every encoding axis"),
      numberOption("peak-velocity", "V", d.peakVelocityCmS, 0, 10000, "cm/s",
                   "the peak blood speed; above VENC the phase wraps"),
      numberOption("snr", "SNR", d.snr, 0, 1e6, "",
                   "blood signal over the noise sigma of each complex image; `0` writes a "
                   "noiseless study"),
      integerOption("eddy-order", "N", d.eddyOrder, -1, 3, "",
                    "an eddy-current background as a polynomial of this order; `-1` none"),
      numberOption("eddy-amplitude", "V", d.eddyAmplitudeCmS, 0, 1000, "cm/s",
                   "the background's largest offset per component"),
      integerOption("fold-over-rows", "N", d.foldOverRows, 0, 512, "rows",
                    "wrap-around along the phase-encoding direction j: the first N rows also hold "
                    "static tissue from one field of view further along j, with that place's "
                    "background (at most half the rows)"),
      flagOption("no-air",
                 "the static body fills the whole field of view (no air: the noise is then "
                 "measured from the tissue's magnitude over time)"),
      integerOption("seed", "N", static_cast<long long>(d.seed), 0, 2000000000, "",
                    "the noise's and background's seed (results do not depend on the thread "
                    "count)"),
  };
}

PhantomRecipe phantomRecipeFromOptions(const OptionValues& values) {
  PhantomRecipe r;
  r.style = dicom::parseStyle(values.text("style"));
  r.variant = dicom::parseVariant(values.text("variant"), r.style);
  r.shape = values.text("shape");
  const auto size = values.numbers("size");
  for (int a = 0; a < 3; ++a) r.size[a] = static_cast<int>(size[a]);
  const auto spacing = values.numbers("spacing");
  r.spacingMm = Eigen::Vector3d(spacing[0], spacing[1], spacing[2]);
  const auto tilt = values.numbers("tilt-deg");
  r.tiltDeg = Eigen::Vector3d(tilt[0], tilt[1], tilt[2]);
  r.frames = values.integer("frames");
  r.rrIntervalMs = values.number("rr-interval");
  r.orientation = values.text("orientation");
  r.vencCmS = values.number("venc");
  r.peakVelocityCmS = values.number("peak-velocity");
  r.snr = values.number("snr");
  r.eddyOrder = values.integer("eddy-order");
  r.eddyAmplitudeCmS = values.number("eddy-amplitude");
  r.foldOverRows = values.integer("fold-over-rows");
  if (r.foldOverRows > r.size[1] / 2)
    throw InputError("--fold-over-rows must be from 0 to " + std::to_string(r.size[1] / 2) +
                     " (half the rows), got " + std::to_string(r.foldOverRows));
  r.airAroundBody = !values.has("no-air");
  r.seed = static_cast<std::uint64_t>(values.integer("seed"));
  return r;
}

}  // namespace flowlens::pipeline
