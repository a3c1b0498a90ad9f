#include "flowlens/analysis/SurfaceFlow.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "flowlens/core/Error.h"
#include "flowlens/core/Geometry.h"

namespace flowlens::analysis {

std::vector<Eigen::Vector3f> surfaceVelocity(const FlowSeries& series, const TriangleMesh& mesh,
                                             double frame, double insetMm) {
  const auto frames = static_cast<double>(series.frameCount());
  if (!(frame >= 0.0 && frame < frames))
    throw InputError("surface velocity: frame " + std::to_string(frame) + " is outside 0 to " +
                     std::to_string(series.frameCount()));
  if (!(insetMm >= 0.0)) throw InputError("surface velocity: the inset must not be negative");
  if (mesh.normals.size() != mesh.pointsLps.size())
    throw InputError("surface velocity: the mesh needs one normal per point");
  const std::size_t before = static_cast<std::size_t>(std::floor(frame));
  const std::size_t after = (before + 1) % series.frameCount();
  const double towardsAfter = frame - static_cast<double>(before);
  const auto& g = series.geometry;
  std::vector<Eigen::Vector3f> out(mesh.pointsLps.size());
  for (std::size_t v = 0; v < out.size(); ++v) {
    const Eigen::Vector3d n = mesh.normals[v].cast<double>().normalized();
    const Eigen::Vector3d ijk = g.ijkFromLps(mesh.pointsLps[v].cast<double>() - insetMm * n);
    Eigen::Vector3d velocity;
    for (int c = 0; c < 3; ++c)
      velocity[c] =
          (1.0 - towardsAfter) * sampleTrilinear(g, series.velocityCmS[before][c].data(), ijk) +
          towardsAfter * sampleTrilinear(g, series.velocityCmS[after][c].data(), ijk);
    out[v] = (velocity - n * n.dot(velocity)).cast<float>();
  }
  return out;
}

double defaultWallInsetMm(const FlowSeries& series) { return series.geometry.spacingMm.minCoeff(); }

double cycleLengthMs(const FlowSeries& series) {
  const auto& t = series.triggerTimesMs;
  if (t.size() < 2) return 0.0;
  return (t.back() - t.front()) * double(t.size()) / double(t.size() - 1);
}

std::vector<float> peakSpeedTimeMs(const FlowSeries& series, const TriangleMesh& mesh,
                                   double insetMm) {
  const std::size_t frames = series.frameCount();
  if (frames == 0) throw InputError("peak speed time: the series has no frames");
  std::vector<std::vector<float>> speed;  // [frame][vertex]
  for (std::size_t f = 0; f < frames; ++f) {
    speed.emplace_back();
    for (const auto& v : surfaceVelocity(series, mesh, double(f), insetMm))
      speed.back().push_back(v.norm());
  }
  const double first = series.triggerTimesMs.front();
  const double cycle = cycleLengthMs(series);
  const double spacing = cycle / double(frames);
  std::vector<float> out(mesh.pointsLps.size());
  for (std::size_t v = 0; v < out.size(); ++v) {
    std::size_t peak = 0;
    for (std::size_t f = 1; f < frames; ++f)
      if (speed[f][v] > speed[peak][v]) peak = f;
    double offset = 0.0;  // frames from `peak`, from the parabola's vertex
    if (frames >= 3) {
      const double before = speed[(peak + frames - 1) % frames][v], at = speed[peak][v],
                   after = speed[(peak + 1) % frames][v];
      const double curvature = before - 2.0 * at + after;
      if (curvature < 0.0) offset = std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5);
    }
    const double sinceFirst = std::fmod((double(peak) + offset) * spacing + cycle, cycle);
    out[v] = static_cast<float>(first + (cycle > 0.0 ? sinceFirst : 0.0));
  }
  return out;
}

std::uint32_t nearestVertex(const TriangleMesh& mesh, const Eigen::Vector3f& lps) {
  if (mesh.pointsLps.empty()) throw InputError("nearest vertex: the mesh has no points");
  std::uint32_t best = 0;
  for (std::uint32_t v = 1; v < mesh.pointsLps.size(); ++v)
    if ((mesh.pointsLps[v] - lps).squaredNorm() < (mesh.pointsLps[best] - lps).squaredNorm())
      best = v;
  return best;
}

std::vector<float> edgeDistanceMm(const TriangleMesh& mesh,
                                  const std::vector<std::uint32_t>& seeds) {
  const std::size_t n = mesh.pointsLps.size();
  std::vector<std::vector<std::uint32_t>> neighbours(n);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      neighbours[t[k]].push_back(t[(k + 1) % 3]);
      neighbours[t[(k + 1) % 3]].push_back(t[k]);
    }
  std::vector<float> distance(n, std::numeric_limits<float>::infinity());
  using Entry = std::pair<float, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (auto s : seeds) {
    if (s >= n)
      throw InputError("edge distance: seed vertex " + std::to_string(s) + " past the mesh");
    distance[s] = 0.0f;
    open.emplace(0.0f, s);
  }
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > distance[v]) continue;
    for (auto w : neighbours[v]) {
      const float through = d + (mesh.pointsLps[w] - mesh.pointsLps[v]).norm();
      if (through < distance[w]) {
        distance[w] = through;
        open.emplace(through, w);
      }
    }
  }
  return distance;
}

}  // namespace flowlens::analysis
