#include "flowlens/analysis/SurfaceColour.h"

#include <algorithm>
#include <cmath>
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

SurfaceColouring parseSurfaceColouring(const std::string& name) {
  for (const auto& c : kColourings)
    if (c.name == name) return c.colouring;
  throw InputError("surface colouring '" + name + "': must be speed, peak-time or distance");
}

std::string surfaceColouringName(SurfaceColouring colouring) { return namesOf(colouring).name; }

std::string surfaceColouringUnit(SurfaceColouring colouring) { return namesOf(colouring).unit; }

std::vector<float> surfaceColourValues(SurfaceColouring colouring, const FlowSeries& series,
                                       const TriangleMesh& mesh, double insetMm,
                                       const std::vector<Eigen::Vector3f>& velocity,
                                       const Eigen::Vector3f& fromLps) {
  switch (colouring) {
    case SurfaceColouring::Speed:
      return magnitudes(velocity);
    case SurfaceColouring::PeakSpeedTime:
      return peakSpeedTimeMs(series, mesh, insetMm);
    case SurfaceColouring::Distance:
      if (mesh.pointsLps.empty()) return {};
      return edgeDistanceMm(mesh, {nearestVertex(mesh, fromLps)});
  }
  return {};
}

std::pair<float, float> defaultColourRange(SurfaceColouring colouring, std::vector<float> values,
                                           const FlowSeries& series) {
  switch (colouring) {
    case SurfaceColouring::Speed:
      return {0.0f, speedColourTop(std::move(values))};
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

}  // namespace flowlens::analysis
