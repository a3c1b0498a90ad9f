#include "flowlens/review/SliceQuantity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "flowlens/review/DegreeOfInterest.h"

namespace flowlens::review {
namespace {

using Q = SliceQuantity;

constexpr double kPi = std::numbers::pi;
// About this many values over the cycle set a window: enough for its percentiles, read in place.
constexpr std::size_t kWindowSamples = 200000;
// Before a segmentation, the voxels at or above this percentile of the magnitude stand for the
// body (tissue and blood), whose velocities set a velocity window; the air's are noise.
constexpr double kBrightPercentile = 0.8;

enum class Source { Study, Segmentation, Analysis };

Source sourceOf(Q q) {
  if (q == Q::Pcmra) return Source::Segmentation;
  if (q == Q::Lambda2 || q == Q::ResidualVorticity) return Source::Analysis;
  return Source::Study;
}

const analysis::CriterionResult* criterionOf(Q q, const SliceSources& s) {
  if (!s.vortices) return nullptr;
  if (q == Q::Lambda2) return s.vortices->find(analysis::Criterion::Lambda2);
  if (q == Q::ResidualVorticity) return s.vortices->find(analysis::Criterion::ResidualVorticity);
  return nullptr;
}

int componentOf(Q q) { return q == Q::VelocityL ? 0 : q == Q::VelocityP ? 1 : 2; }
int encodingOf(Q q) { return q == Q::Phase1 ? 0 : q == Q::Phase2 ? 1 : 2; }

float wrappedPhase(double phase) {
  return static_cast<float>(phase - 2.0 * kPi * std::floor((phase + kPi) / (2.0 * kPi)));
}

// The value of a study quantity at voxel v of frame f.
float studyValue(Q q, const FlowSeries& s, std::size_t f, std::size_t v) {
  const auto& u = s.velocityCmS[f];
  switch (q) {
    case Q::Magnitude:
      return s.magnitude[f][v];
    case Q::VelocityL:
    case Q::VelocityP:
    case Q::VelocityS:
      return u[componentOf(q)][v];
    case Q::Speed:
      return std::sqrt(u[0][v] * u[0][v] + u[1][v] * u[1][v] + u[2][v] * u[2][v]);
    case Q::Phase1:
    case Q::Phase2:
    case Q::Phase3: {
      const EncodingAxis& e = s.encoding[encodingOf(q)];
      const double along = e.directionLps.x() * u[0][v] + e.directionLps.y() * u[1][v] +
                           e.directionLps.z() * u[2][v];
      return wrappedPhase(kPi * along / e.vencCmS);
    }
    default:
      return 0.0f;
  }
}

double percentile(std::vector<float>& values, double q) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](float v) { return !std::isfinite(v); }),
      values.end());
  if (values.empty()) return 0.0;
  auto it =
      values.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), it, values.end());
  return *it;
}

// Every stride-th voxel of every frame (each frame starting elsewhere in the stride), about
// kWindowSamples in all, where `use` holds.
template <typename Value, typename Use>
std::vector<float> sampleCycle(std::size_t frames, std::size_t voxels, const Value& value,
                               const Use& use) {
  std::vector<float> sample;
  const std::size_t stride = std::max<std::size_t>(1, voxels * frames / kWindowSamples);
  for (std::size_t f = 0; f < frames; ++f)
    for (std::size_t v = f % stride; v < voxels; v += stride)
      if (use(f, v)) sample.push_back(value(f, v));
  return sample;
}

// The voxels whose velocities set a velocity window: the vessel's, else the bright ones.
std::vector<std::uint8_t> velocityWindowVoxels(const SliceSources& s) {
  if (s.segmentation && !s.segmentation->mask.empty() && s.segmentation->voxels > 0)
    return s.segmentation->mask;
  const FlowSeries& study = *s.study;
  const std::size_t n = study.geometry.voxelCount();
  std::vector<float> meanMagnitude(n, 0.0f);
  for (std::size_t f = 0; f < study.frameCount(); ++f)
    for (std::size_t v = 0; v < n; ++v) meanMagnitude[v] += study.magnitude[f][v];
  std::vector<float> sorted = meanMagnitude;
  const double bright = percentile(sorted, kBrightPercentile);
  std::vector<std::uint8_t> use(n);
  for (std::size_t v = 0; v < n; ++v) use[v] = meanMagnitude[v] >= bright ? 1 : 0;
  return use;
}

}  // namespace

std::vector<SliceQuantity> sliceQuantities() {
  return {Q::Magnitude, Q::VelocityL, Q::VelocityP,        Q::VelocityS,
          Q::Speed,     Q::Phase1,    Q::Phase2,           Q::Phase3,
          Q::Pcmra,     Q::Lambda2,   Q::ResidualVorticity};
}

std::string sliceQuantityName(SliceQuantity q) {
  switch (q) {
    case Q::Magnitude:
      return "magnitude";
    case Q::VelocityL:
      return "v_L (cm/s)";
    case Q::VelocityP:
      return "v_P (cm/s)";
    case Q::VelocityS:
      return "v_S (cm/s)";
    case Q::Speed:
      return attributeName(VoxelAttribute::Speed);
    case Q::Phase1:
      return "phase 1 (rad)";
    case Q::Phase2:
      return "phase 2 (rad)";
    case Q::Phase3:
      return "phase 3 (rad)";
    case Q::Pcmra:
      return attributeName(VoxelAttribute::Pcmra);
    case Q::Lambda2:
      return attributeName(VoxelAttribute::Lambda2);
    case Q::ResidualVorticity:
      return attributeName(VoxelAttribute::ResidualVorticity);
  }
  return "";
}

std::optional<SliceQuantity> sliceQuantityNamed(const std::string& name) {
  for (auto q : sliceQuantities())
    if (sliceQuantityName(q) == name) return q;
  return std::nullopt;
}

bool isSigned(SliceQuantity q) {
  return q == Q::VelocityL || q == Q::VelocityP || q == Q::VelocityS || q == Q::Phase1 ||
         q == Q::Phase2 || q == Q::Phase3 || q == Q::Lambda2;
}

bool inVesselOnly(SliceQuantity q) { return sourceOf(q) == Source::Analysis; }

SliceSources sliceSources(const FlowSeries* study, const pipeline::SegmentationResult* segmentation,
                          const pipeline::AnalysisResult* analysis) {
  return {study, segmentation ? &segmentation->segmentation : nullptr,
          analysis ? &analysis->vortices : nullptr};
}

bool isAvailable(SliceQuantity q, const SliceSources& s) {
  if (!s.study) return false;
  switch (sourceOf(q)) {
    case Source::Study:
      return true;
    case Source::Segmentation:
      return s.segmentation != nullptr;
    case Source::Analysis:
      return criterionOf(q, s) != nullptr;
  }
  return false;
}

std::vector<float> quantityFrame(SliceQuantity q, const SliceSources& s, std::size_t frame) {
  if (!isAvailable(q, s)) return {};
  const FlowSeries& study = *s.study;
  const std::size_t f = std::min(frame, study.frameCount() - 1);
  switch (sourceOf(q)) {
    case Source::Segmentation:
      return {s.segmentation->pcmra.begin(), s.segmentation->pcmra.end()};
    case Source::Analysis: {
      const auto dense = criterionOf(q, s)->field.dense(f);
      return {dense.begin(), dense.end()};
    }
    case Source::Study:
      break;
  }
  const std::size_t n = study.geometry.voxelCount();
  std::vector<float> values(n);
  for (std::size_t v = 0; v < n; ++v) values[v] = studyValue(q, study, f, v);
  return values;
}

double quantityAt(SliceQuantity q, const SliceSources& s, std::size_t frame, std::size_t voxel) {
  if (!isAvailable(q, s) || voxel >= s.study->geometry.voxelCount()) return 0.0;
  const std::size_t f = std::min(frame, s.study->frameCount() - 1);
  switch (sourceOf(q)) {
    case Source::Segmentation:
      return s.segmentation->pcmra[voxel];
    case Source::Analysis:
      return criterionOf(q, s)->field.at(f, voxel);
    case Source::Study:
      break;
  }
  return studyValue(q, *s.study, f, voxel);
}

CursorValues valuesAtCursor(const SliceSources& s, const Eigen::Vector3d& cursorLps,
                            std::size_t frame) {
  CursorValues out;
  if (!s.study) return out;
  const VolumeGeometry& g = s.study->geometry;
  const Eigen::Vector3d ijk = g.ijkFromLps(cursorLps);
  std::array<int, 3> voxel{};
  for (int a = 0; a < 3; ++a) {
    voxel[a] = static_cast<int>(std::lround(ijk[a]));
    if (voxel[a] < 0 || voxel[a] >= g.size[a]) return out;  // outside the grid
  }
  out.voxel = voxel;
  const std::size_t index =
      (static_cast<std::size_t>(voxel[2]) * g.size[1] + voxel[1]) * g.size[0] + voxel[0];
  for (auto q : sliceQuantities())
    if (isAvailable(q, s)) out.values.emplace_back(q, quantityAt(q, s, frame, index));
  return out;
}

std::string readoutText(const CursorValues& values) {
  if (!values.voxel) return "outside the volume";
  const auto& v = *values.voxel;
  std::string text =
      "voxel " + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]);
  for (const auto& [q, value] : values.values) {
    char number[32];
    std::snprintf(number, sizeof number, "%.3g", value);
    // "v_L (cm/s)" reads "v_L 12.3 cm/s"; a name without a unit is followed by the number.
    const std::string name = sliceQuantityName(q);
    const auto open = name.find(" (");
    text += " · ";
    text += name.substr(0, open);
    text += ' ';
    text += number;
    if (open != std::string::npos) {
      text += ' ';
      text.append(name, open + 2, name.size() - open - 3);
    }
  }
  return text;
}

std::pair<double, double> defaultWindow(SliceQuantity q, const SliceSources& s) {
  if (!isAvailable(q, s)) return {0.0, 1.0};
  if (q == Q::Phase1 || q == Q::Phase2 || q == Q::Phase3) return {-kPi, kPi};
  const FlowSeries& study = *s.study;
  const std::size_t frames = study.frameCount(), voxels = study.geometry.voxelCount();
  const auto all = [](std::size_t, std::size_t) { return true; };
  std::vector<float> sample;
  if (q == Q::Speed || q == Q::VelocityL || q == Q::VelocityP || q == Q::VelocityS) {
    const auto use = velocityWindowVoxels(s);
    sample = sampleCycle(
        frames, voxels,
        [&](std::size_t f, std::size_t v) { return std::abs(studyValue(q, study, f, v)); },
        [&](std::size_t, std::size_t v) { return use[v] != 0; });
    const double high = std::max(percentile(sample, 0.99), 1e-3);
    return q == Q::Speed ? std::pair{0.0, high} : std::pair{-high, high};
  }
  if (q == Q::Magnitude) {
    sample = sampleCycle(
        frames, voxels, [&](std::size_t f, std::size_t v) { return study.magnitude[f][v]; }, all);
  } else if (q == Q::Pcmra) {
    sample = sampleCycle(
        1, voxels, [&](std::size_t, std::size_t v) { return s.segmentation->pcmra[v]; }, all);
  } else {
    const auto& field = criterionOf(q, s)->field;
    const std::size_t inVessel = field.frameCount() ? field.values(0).size() : 0;
    sample = sampleCycle(
        field.frameCount(), inVessel,
        [&](std::size_t f, std::size_t i) { return field.values(f)[i]; }, all);
  }
  const auto [low, high] = percentileWindow(std::move(sample));
  if (isSigned(q)) {
    const double extreme = std::max({std::abs(low), std::abs(high), 1e-12});
    return {-extreme, extreme};
  }
  return {low, high};
}

std::pair<double, double> percentileWindow(std::vector<float> values) {
  std::vector<float> copy = values;
  const double low = percentile(values, 0.01), high = percentile(copy, 0.99);
  return {low, high > low ? high : low + 1.0};
}

std::vector<WindowPreset> windowPresets(SliceQuantity q, const SliceSources& s) {
  const auto [low, high] = defaultWindow(q, s);
  std::vector<WindowPreset> presets{{"automatic", low, high}};
  if (!isAvailable(q, s) || q == Q::Phase1 || q == Q::Phase2 || q == Q::Phase3) return presets;
  const bool velocity =
      q == Q::Speed || q == Q::VelocityL || q == Q::VelocityP || q == Q::VelocityS;
  if (velocity) {
    double venc = 0.0;
    for (const auto& axis : s.study->encoding) venc = std::max(venc, axis.vencCmS);
    if (venc > 0.0)
      for (const auto& [name, fraction] :
           {std::pair<const char*, double>{"the VENC", 1.0}, {"half the VENC", 0.5}})
        presets.push_back({name, q == Q::Speed ? 0.0 : -fraction * venc, fraction * venc});
    return presets;
  }
  const std::size_t frames = s.study->frameCount();
  double smallest = std::numeric_limits<double>::infinity(), largest = -smallest;
  for (std::size_t f = 0; f < frames; ++f)
    for (float v : quantityFrame(q, s, f))
      if (std::isfinite(v)) {
        smallest = std::min(smallest, static_cast<double>(v));
        largest = std::max(largest, static_cast<double>(v));
      }
  if (!(largest > smallest)) return presets;
  if (isSigned(q)) {
    const double extreme = std::max(std::abs(smallest), std::abs(largest));
    presets.push_back({"full range", -extreme, extreme});
  } else {
    presets.push_back({"full range", smallest, largest});
  }
  return presets;
}

}  // namespace flowlens::review
