#include "flowlens/analysis/ParticleTraces.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace flowlens::analysis {
namespace {

// cm/s times ms gives 1/100 mm.
constexpr double kMmPerCmSMs = 0.01;

// Catmull-Rom weights of the four samples around t in [0, 1) (at -1, 0, 1, 2).
std::array<double, 4> catmullRomWeights(double t) {
  const double t2 = t * t, t3 = t2 * t;
  return {0.5 * (-t3 + 2.0 * t2 - t), 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0),
          0.5 * (-3.0 * t3 + 4.0 * t2 + t), 0.5 * (t3 - t2)};
}

// Tricubic (Catmull-Rom) interpolation of a volume at a continuous index: exact for quadratics
// (a Poiseuille profile) where trilinear reads a curved profile low between voxel centres.
// Samples beyond the grid repeat its edge.
double sampleCatmullRom(const VolumeGeometry& g, const float* values, const Eigen::Vector3d& ijk) {
  std::array<int, 3> base{};
  std::array<std::array<double, 4>, 3> w{};
  for (int a = 0; a < 3; ++a) {
    const double f = std::floor(ijk[a]);
    base[a] = static_cast<int>(f);
    w[a] = catmullRomWeights(ijk[a] - f);
  }
  const auto clamped = [&](int a, int offset) {
    return std::clamp(base[a] + offset, 0, g.size[a] - 1);
  };
  double sum = 0.0;
  for (int dk = -1; dk <= 2; ++dk)
    for (int dj = -1; dj <= 2; ++dj) {
      const double wjk = w[1][dj + 1] * w[2][dk + 1];
      for (int di = -1; di <= 2; ++di)
        sum += w[0][di + 1] * wjk *
               values[g.linearIndex(clamped(0, di), clamped(1, dj), clamped(2, dk))];
    }
  return sum;
}

}  // namespace

VelocityField::VelocityField(const FlowSeries& series, double rrIntervalMs,
                             const std::vector<std::uint8_t>* lumen,
                             SpatialInterpolation interpolation)
    : series_(series), periodMs_(rrIntervalMs), interpolation_(interpolation) {
  if (series.frameCount() == 0) throw std::invalid_argument("particle traces need a frame");
  if (!(rrIntervalMs > series.triggerTimesMs.back() - series.triggerTimesMs.front()))
    throw std::invalid_argument("particle traces: the RR interval must exceed the frames' span");
  if (lumen) {
    if (lumen->size() != series.geometry.voxelCount())
      throw std::invalid_argument("particle traces: the lumen mask does not match the grid");
    lumen_.assign(lumen->begin(), lumen->end());
    for (float& v : lumen_) v = v != 0.0f ? 1.0f : 0.0f;
  }
}

Eigen::Vector3d VelocityField::inFrameCmS(const Eigen::Vector3d& lps, std::size_t frame) const {
  const auto& g = series_.geometry;
  const Eigen::Vector3d ijk = g.ijkFromLps(lps);
  const auto& v = series_.velocityCmS[frame];
  const auto sample =
      interpolation_ == SpatialInterpolation::Cubic ? sampleCatmullRom : sampleTrilinear;
  return {sample(g, v[0].data(), ijk), sample(g, v[1].data(), ijk), sample(g, v[2].data(), ijk)};
}

Eigen::Vector3d VelocityField::atTimeCmS(const Eigen::Vector3d& lps, double timeMs) const {
  const auto& times = series_.triggerTimesMs;
  const std::size_t n = times.size();
  if (n == 1) return inFrameCmS(lps, 0);
  // The time within the cycle that starts at the first frame.
  double t = std::fmod(timeMs - times.front(), periodMs_);
  if (t < 0.0) t += periodMs_;
  t += times.front();
  // The frames before and after it; past the last frame, the first of the next beat.
  const auto after = std::upper_bound(times.begin(), times.end(), t);
  const std::size_t next =
      after == times.end() ? 0 : static_cast<std::size_t>(after - times.begin());
  const std::size_t previous = next == 0 ? n - 1 : next - 1;
  const double t0 = times[previous];
  const double t1 = next == 0 ? times.front() + periodMs_ : times[next];
  const double w = (t - t0) / (t1 - t0);
  return (1.0 - w) * inFrameCmS(lps, previous) + w * inFrameCmS(lps, next);
}

bool VelocityField::inLumen(const Eigen::Vector3d& lps) const {
  const auto& g = series_.geometry;
  const Eigen::Vector3d ijk = g.ijkFromLps(lps);
  for (int a = 0; a < 3; ++a)
    if (!(ijk[a] >= 0.0 && ijk[a] <= g.size[a] - 1)) return false;
  return lumen_.empty() || sampleTrilinear(g, lumen_.data(), ijk) >= 0.5;
}

std::vector<ParticleTrace> pathlines(const VelocityField& field,
                                     const std::vector<PathlineSeed>& seeds,
                                     const PathlineParameters& parameters,
                                     const Progress& progress) {
  if (!(parameters.stepMs > 0.0) || !(parameters.durationMs >= 0.0))
    throw std::invalid_argument("pathlines: the step must be positive, the duration not negative");
  const double duration = parameters.durationMs > 0.0 ? parameters.durationMs : field.periodMs();
  std::vector<ParticleTrace> traces(seeds.size());
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    progress.throwIfCancelled();
    ParticleTrace& trace = traces[s];
    trace.seed = s;
    Eigen::Vector3d p = seeds[s].lps;
    double t = seeds[s].timeMs;
    const double end = t + duration;
    if (!field.inLumen(p)) {
      trace.end = TraceEnd::Wall;
      continue;
    }
    const auto add = [&](const Eigen::Vector3d& point, double time) {
      trace.pointsLps.push_back(point);
      trace.timesMs.push_back(time);
      trace.speedsCmS.push_back(field.atTimeCmS(point, time).norm());
    };
    add(p, t);
    while (true) {
      if (trace.pointsLps.size() >= parameters.maxPoints) {
        trace.end = TraceEnd::Points;
        break;
      }
      const double h = std::min(parameters.stepMs, end - t);
      if (h <= 1e-9 * parameters.stepMs) {
        trace.end = TraceEnd::Duration;
        break;
      }
      const double d = h * kMmPerCmSMs;
      const Eigen::Vector3d k1 = field.atTimeCmS(p, t);
      const Eigen::Vector3d k2 = field.atTimeCmS(p + 0.5 * d * k1, t + 0.5 * h);
      const Eigen::Vector3d k3 = field.atTimeCmS(p + 0.5 * d * k2, t + 0.5 * h);
      const Eigen::Vector3d k4 = field.atTimeCmS(p + d * k3, t + h);
      const Eigen::Vector3d next = p + d / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      if (!field.inLumen(next)) {
        trace.end = TraceEnd::Wall;
        break;
      }
      p = next;
      t += h;
      add(p, t);
    }
    progress.report("pathlines", static_cast<double>(s + 1) / static_cast<double>(seeds.size()));
  }
  return traces;
}

namespace {

// One way along the frozen field from `seed` (direction +1 downstream, -1 upstream): the points
// after the seed, with the time since it (negative upstream) and the speed.
struct HalfLine {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> times, speeds;
  TraceEnd end = TraceEnd::Duration;
};

HalfLine followStreamline(const VelocityField& field, std::size_t frame,
                          const Eigen::Vector3d& seed, double direction,
                          const StreamlineParameters& parameters, std::size_t maxPoints) {
  HalfLine out;
  const double s = direction * parameters.stepMm;
  // The field's unit direction, or nothing where it is too slow to have one.
  const auto along = [&](const Eigen::Vector3d& p, Eigen::Vector3d& unit) {
    const Eigen::Vector3d v = field.inFrameCmS(p, frame);
    const double speed = v.norm();
    if (!(speed >= parameters.stillCmS)) return false;
    unit = v / speed;
    return true;
  };
  Eigen::Vector3d p = seed;
  double time = 0.0, length = 0.0;
  double speed = field.inFrameCmS(p, frame).norm();
  while (true) {
    if (out.points.size() >= maxPoints) {
      out.end = TraceEnd::Points;
      return out;
    }
    if (length + parameters.stepMm > parameters.maxLengthMm + 1e-9) {
      out.end = TraceEnd::Duration;
      return out;
    }
    Eigen::Vector3d k1, k2, k3, k4;
    if (!along(p, k1) || !along(p + 0.5 * s * k1, k2) || !along(p + 0.5 * s * k2, k3) ||
        !along(p + s * k3, k4)) {
      out.end = TraceEnd::Still;
      return out;
    }
    const Eigen::Vector3d next = p + s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (!field.inLumen(next)) {
      out.end = TraceEnd::Wall;
      return out;
    }
    const double nextSpeed = field.inFrameCmS(next, frame).norm();
    // The time over the step at the mean of the two speeds.
    time += direction * parameters.stepMm / (0.5 * (speed + nextSpeed) * kMmPerCmSMs);
    length += parameters.stepMm;
    p = next;
    speed = nextSpeed;
    out.points.push_back(p);
    out.times.push_back(time);
    out.speeds.push_back(speed);
  }
}

}  // namespace

std::vector<ParticleTrace> streamlines(const VelocityField& field, std::size_t frame,
                                       const std::vector<Eigen::Vector3d>& seeds,
                                       const StreamlineParameters& parameters,
                                       const Progress& progress) {
  if (frame >= field.frameCount()) throw std::invalid_argument("streamlines: no such frame");
  if (!(parameters.stepMm > 0.0) || !(parameters.maxLengthMm > 0.0) || parameters.maxPoints < 1)
    throw std::invalid_argument("streamlines: the step, length and points must be positive");
  std::vector<ParticleTrace> traces(seeds.size());
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    progress.throwIfCancelled();
    ParticleTrace& trace = traces[s];
    trace.seed = s;
    if (!field.inLumen(seeds[s])) {
      trace.end = TraceEnd::Wall;
      continue;
    }
    const std::size_t each = (parameters.maxPoints - 1) / 2;
    const HalfLine up = followStreamline(field, frame, seeds[s], -1.0, parameters, each);
    const HalfLine down = followStreamline(field, frame, seeds[s], 1.0, parameters, each);
    for (std::size_t i = up.points.size(); i-- > 0;) {
      trace.pointsLps.push_back(up.points[i]);
      trace.timesMs.push_back(up.times[i]);
      trace.speedsCmS.push_back(up.speeds[i]);
    }
    trace.pointsLps.push_back(seeds[s]);
    trace.timesMs.push_back(0.0);
    trace.speedsCmS.push_back(field.inFrameCmS(seeds[s], frame).norm());
    trace.pointsLps.insert(trace.pointsLps.end(), down.points.begin(), down.points.end());
    trace.timesMs.insert(trace.timesMs.end(), down.times.begin(), down.times.end());
    trace.speedsCmS.insert(trace.speedsCmS.end(), down.speeds.begin(), down.speeds.end());
    trace.end = down.end;
    progress.report("streamlines", static_cast<double>(s + 1) / static_cast<double>(seeds.size()));
  }
  return traces;
}

std::vector<PathlineSeed> planeSeeds(const MeasurementPlane& plane,
                                     const PlanePathlineParameters& parameters, double firstFrameMs,
                                     const VelocityField& field) {
  std::vector<PathlineSeed> seeds;
  if (!(parameters.seedSpacingMm > 0.0) || parameters.releases < 1) return seeds;
  const PlaneAxes axes = planeAxes(plane.normalLps.normalized());
  const double h = parameters.seedSpacingMm;
  const int n = static_cast<int>(std::floor(plane.radiusMm / h));
  std::vector<Eigen::Vector3d> points;
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b) {
      const Eigen::Vector2d uv(a * h, b * h);
      if (uv.norm() > plane.radiusMm) continue;
      if (plane.lumenContourMm && plane.lumenContourMm->size() >= 3 &&
          !insideContour(*plane.lumenContourMm, uv))
        continue;
      const Eigen::Vector3d p = plane.centreLps + uv.x() * axes.u + uv.y() * axes.v;
      if (field.inLumen(p)) points.push_back(p);
    }
  for (int r = 0; r < parameters.releases; ++r)
    for (const auto& p : points)
      seeds.push_back({p, firstFrameMs + r * field.periodMs() / parameters.releases});
  return seeds;
}

std::vector<PathlineSeed> regionSeeds(const std::vector<std::uint32_t>& voxels, double spacingMm,
                                      double timeMs, const VelocityField& field) {
  const VolumeGeometry& g = field.grid();
  std::array<int, 3> every{};
  for (int a = 0; a < 3; ++a)
    every[a] = std::max(1, static_cast<int>(std::lround(spacingMm / g.spacingMm[a])));
  std::vector<PathlineSeed> seeds;
  for (const std::uint32_t v : voxels) {
    const auto ijk = g.ijkOf(v);
    if (ijk[0] % every[0] || ijk[1] % every[1] || ijk[2] % every[2]) continue;
    const Eigen::Vector3d p = g.lpsOfVoxel(v);
    if (field.inLumen(p)) seeds.push_back({p, timeMs});
  }
  return seeds;
}

TracePolylines tracePolylines(const std::vector<ParticleTrace>& traces) {
  TracePolylines out;
  for (const auto& trace : traces) {
    if (trace.pointsLps.size() < 2) continue;  // a line needs two points
    std::vector<std::uint32_t> line;
    for (std::size_t i = 0; i < trace.pointsLps.size(); ++i) {
      line.push_back(static_cast<std::uint32_t>(out.lines.pointsLps.size()));
      out.lines.pointsLps.push_back(trace.pointsLps[i].cast<float>());
      out.timesMs.push_back(static_cast<float>(trace.timesMs[i]));
      out.speedsCmS.push_back(static_cast<float>(trace.speedsCmS[i]));
      out.seeds.push_back(static_cast<float>(trace.seed));
    }
    out.lines.lines.push_back(std::move(line));
  }
  return out;
}

}  // namespace flowlens::analysis
