#include "flowlens/analysis/SurfaceColour.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "flowlens/analysis/SurfaceFlow.h"
#include "flowlens/core/Error.h"

namespace flowlens::analysis {

namespace {

struct ColouringNames {
  SurfaceColouring colouring;
  const char* name;
  const char* unit;
};
constexpr ColouringNames kColourings[] = {
    {SurfaceColouring::Speed, "speed", "cm/s"},
    {SurfaceColouring::PeakSpeedTime, "peak-time", "ms"},
    {SurfaceColouring::Distance, "distance", "mm"},
};

const ColouringNames& namesOf(SurfaceColouring colouring) {
  for (const auto& c : kColourings)
    if (c.colouring == colouring) return c;
  throw std::logic_error("surface colouring without a name");
}

}  // namespace

std::vector<SurfaceColouring> surfaceColourings() {
  std::vector<SurfaceColouring> all;
  for (const auto& c : kColourings) all.push_back(c.colouring);
  return all;
}

SurfaceColouring parseSurfaceColouring(const std::string& name) {
  for (const auto& c : kColourings)
    if (c.name == name) return c.colouring;
  throw InputError("surface colouring '" + name + "': must be speed, peak-time or distance");
}

std::string surfaceColouringName(SurfaceColouring colouring) { return namesOf(colouring).name; }

std::string surfaceColouringUnit(SurfaceColouring colouring) { return namesOf(colouring).unit; }

SurfaceTexturing surfaceTexturing(const FlowSeries& series, const TriangleMesh& mesh, double frame,
                                  double insetMm, SurfaceColouring colouring,
                                  const Eigen::Vector3f& fromLps) {
  SurfaceTexturing out;
  out.velocityCmS = surfaceVelocity(series, mesh, frame, insetMm);
  switch (colouring) {
    case SurfaceColouring::Speed:
      for (const auto& v : out.velocityCmS) out.colourValues.push_back(v.norm());
      break;
    case SurfaceColouring::PeakSpeedTime:
      out.colourValues = peakSpeedTimeMs(series, mesh, insetMm);
      break;
    case SurfaceColouring::Distance:
      if (!mesh.pointsLps.empty())
        out.colourValues = edgeDistanceMm(mesh, {nearestVertex(mesh, fromLps)});
      break;
  }
  return out;
}

std::pair<float, float> defaultColourRange(SurfaceColouring colouring, std::vector<float> values,
                                           const FlowSeries& series) {
  switch (colouring) {
    case SurfaceColouring::Speed: {
      if (values.empty()) return {0.0f, 1e-3f};
      auto at = values.begin() + static_cast<std::ptrdiff_t>(0.99 * double(values.size() - 1));
      std::nth_element(values.begin(), at, values.end());
      return {0.0f, std::max(*at, 1e-3f)};
    }
    case SurfaceColouring::PeakSpeedTime: {
      const double first = series.triggerTimesMs.empty() ? 0.0 : series.triggerTimesMs.front();
      return {static_cast<float>(first),
              static_cast<float>(first + std::max(cycleLengthMs(series), 1.0))};
    }
    case SurfaceColouring::Distance: {
      float farthest = 1.0f;
      for (float d : values)
        if (std::isfinite(d)) farthest = std::max(farthest, d);
      return {0.0f, farthest};
    }
  }
  return {0.0f, 1.0f};
}

std::string colourLegend(SurfaceColouring colouring, std::pair<float, float> range) {
  std::ostringstream legend;
  legend << surfaceColouringName(colouring) << " from " << range.first << " (blue) to "
         << range.second << " (red) " << surfaceColouringUnit(colouring);
  return legend.str();
}

}  // namespace flowlens::analysis
