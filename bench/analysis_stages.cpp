// Segmentation, POD, the divergence-free filter, the vortex stage, pathlines, wall shear stress and
// relative pressure on the demo-size aorta (192 x 144 x 26, 20 frames, SNR 15). Writes the vessel's
// snapshot matrix (3L x N, float64, column-major) for the numpy SVD comparison in pod_vs_numpy.sh.
// Usage: analysis_stages [snapshots.f64]

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "DemoStudy.h"
#include "WallClock.h"
#include "flowlens/analysis/DivergenceFreeProjection.h"
#include "flowlens/analysis/GaussianSmoothing.h"
#include "flowlens/analysis/ParticleTraces.h"
#include "flowlens/analysis/ProperOrthogonalDecomposition.h"
#include "flowlens/analysis/RelativePressure.h"
#include "flowlens/analysis/VortexCriteria.h"
#include "flowlens/analysis/WallShearStress.h"
#include "flowlens/analysis/WorkEnergyPressure.h"
#include "flowlens/core/ParallelFor.h"
#include "flowlens/phantom/GroundTruth.h"
#include "flowlens/segment/VesselSegmentation.h"
#include "flowlens/segment/VesselSurface.h"

using namespace flowlens;

using flowlens::bench::seconds;

namespace {

void row(const char* stage, double s, const std::string& note = "") {
  std::printf("%-46s %8.3f  %s\n", stage, s, note.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && argv[1][0] == '-') {
    std::fprintf(stderr,
                 "usage: %s [output-file]  (writes the benchmark's data there for the peer)\n",
                 argv[0]);
    return 2;
  }
  const int frames = 20;
  const FlowSeries s = phantom::measuredSeries(bench::demoAorta(frames, 150.0, 120.0, 15.0));
  std::printf("demo study 192x144x26 voxels, %d frames, SNR 15, %u threads\n", frames,
              defaultThreadCount());
  std::printf("%-46s %8s\n", "stage", "time (s)");
  // (Each time is taken before its note is built: argument order is unspecified.)
  segment::Segmentation seg;
  double t = seconds([&] { seg = segment::segmentVessels(s); });
  row("segmentation (PCMRA, threshold, ITK morphology)", t,
      std::to_string(seg.voxels) + " vessel voxels");
  TriangleMesh surface;
  t = seconds([&] { surface = segment::vesselSurface(s.geometry, seg.mask); });
  row("vessel surface (flying edges, smoothing, decim.)", t,
      std::to_string(surface.triangles.size()) + " triangles");
  analysis::Pod pod;
  analysis::PodOptions inVessel;
  inVessel.mask = &seg.mask;
  t = seconds([&] { pod = analysis::computePod(s, inVessel); });
  row("POD, vessel voxels (Gram in double + eigen)", t,
      "3L = " + std::to_string(3 * pod.voxels.size()) + ", N = " + std::to_string(frames));
  analysis::Pod whole;
  t = seconds([&] { whole = analysis::computePod(s); });
  row("POD, whole grid", t, "3L = " + std::to_string(3 * whole.voxels.size()));
  FlowSeries filtered;
  row("POD reconstruction, 3 modes", seconds([&] { filtered = analysis::reconstruct(s, pod, 3); }));
  analysis::MatchedSmoothing matched;
  const double change = analysis::totalChange(analysis::changePerFrame(s, filtered, &seg.mask));
  t = seconds([&] { matched = analysis::gaussianSmoothMatchedTo(s, change, &seg.mask); });
  row("Gaussian smoothing matched to that change(t)", t,
      "sigma " + std::to_string(matched.sigmaVoxels) + " voxels");
  {
    FlowSeries projected = s;
    std::vector<std::uint8_t> signal;
    t = seconds([&] { signal = analysis::signalVoxels(s, seg.mask); });
    const double signalTime = t;
    t = seconds([&] { analysis::projectDivergenceFree(projected, signal, seg.mask); });
    row("divergence-free projection, all frames", t,
        std::to_string(analysis::kProjectionPasses) + " passes of a DCT solve per frame; " +
            "its signal mask " + std::to_string(signalTime) + " s");
  }
  double gradientTime = 0.0, lambda2Time = 0.0, rvTime = 0.0;
  for (int f = 0; f < frames; ++f) {
    analysis::GradientField g;
    gradientTime += seconds([&] {
      g = analysis::velocityGradient(s.geometry, filtered.velocityCmS[f], {}, &seg.mask);
    });
    lambda2Time += seconds([&] { analysis::lambda2Field(g, &seg.mask); });
    rvTime += seconds([&] { analysis::residualVorticityField(g, &seg.mask); });
  }
  const double vesselVoxels = static_cast<double>(seg.voxels) * frames;
  const double allVoxels = static_cast<double>(s.geometry.voxelCount()) * frames;
  row("gradients, all frames", gradientTime,
      std::to_string(allVoxels / gradientTime) + " voxels/s");
  row("lambda2 in the vessel, all frames", lambda2Time,
      std::to_string(vesselVoxels / lambda2Time) + " voxels/s");
  row("residual vorticity (fast) in the vessel", rvTime,
      std::to_string(vesselVoxels / rvTime) + " voxels/s");
  // Pathlines over one cycle from every 20th vessel voxel (about 700 seeds), released at the
  // first frame: the work is seeds x steps x 4 velocity reads, whatever the grid.
  std::vector<analysis::PathlineSeed> seeds;
  for (std::size_t i = 0, n = 0; i < seg.mask.size(); ++i)
    if (seg.mask[i] && n++ % 20 == 0) {
      const auto ijk = s.geometry.ijkOf(i);
      seeds.push_back({s.geometry.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2])), 0.0});
    }
  const double rrMs = s.triggerTimesMs.back() + s.triggerTimesMs[1] - s.triggerTimesMs[0];
  for (auto interpolation :
       {analysis::SpatialInterpolation::Cubic, analysis::SpatialInterpolation::Trilinear}) {
    const analysis::VelocityField field(filtered, rrMs, &seg.mask, interpolation);
    std::size_t points = 0;
    t = seconds([&] {
      for (const auto& trace : analysis::pathlines(field, seeds, {}))
        points += trace.pointsLps.size();
    });
    row(interpolation == analysis::SpatialInterpolation::Cubic ? "pathlines, one cycle (tricubic)"
                                                               : "pathlines, one cycle (trilinear)",
        t,
        std::to_string(seeds.size()) + " seeds, " + std::to_string(points) + " points, " +
            std::to_string(static_cast<double>(points) / t) + " points/s");
  }
  // Streamlines of the systolic frame through the same seeds, both ways.
  {
    std::vector<Eigen::Vector3d> points;
    for (const auto& seed : seeds) points.push_back(seed.lps);
    const analysis::VelocityField field(filtered, rrMs, &seg.mask);
    std::size_t streamPoints = 0;
    t = seconds([&] {
      for (const auto& trace : analysis::streamlines(field, 4, points, {}))
        streamPoints += trace.pointsLps.size();
    });
    row("streamlines, one frame (tricubic)", t,
        std::to_string(points.size()) + " seeds, " + std::to_string(streamPoints) + " points, " +
            std::to_string(static_cast<double>(streamPoints) / t) + " points/s");
  }
  // Wall shear stress on the vessel wall, every frame: the work is vertices x frames (each
  // vertex's profile voxels gathered once, the wall found on their mean, a fit per frame).
  analysis::WallShear shear;
  t = seconds([&] { shear = analysis::wallShear(filtered, surface, seg.mask); });
  const double vertexFrames = static_cast<double>(surface.pointsLps.size()) * frames;
  row("wall shear stress, TAWSS and OSI, all frames", t,
      std::to_string(surface.pointsLps.size()) + " vertices, " + std::to_string(vertexFrames / t) +
          " vertex-frames/s");
  // The relative pressure field, every frame: a conjugate-gradient solve over the vessel's
  // voxels per frame, each from the last frame's solution.
  t = seconds([&] { analysis::relativePressure(filtered, seg.mask, rrMs); });
  row("relative pressure field (PPE), all frames", t,
      std::to_string(vesselVoxels / t) + " vessel voxel-frames/s");
  // The work-energy drop along the ascending leg (30 mm of it, between two planes).
  {
    const Eigen::Vector3d leg(4.0, -12.0 - 35.0, 20.0);
    const analysis::MeasurementPlane low{
        leg + Eigen::Vector3d(0, 0, -17.5), {0, 0, 1}, 16.0, &seg.mask, nullptr};
    const analysis::MeasurementPlane high{
        leg + Eigen::Vector3d(0, 0, 12.5), {0, 0, 1}, 16.0, &seg.mask, nullptr};
    analysis::WorkEnergyDrop drop;
    t = seconds([&] { drop = analysis::workEnergyDrop(filtered, seg.mask, low, high, rrMs); });
    row("pressure drop between two planes (work-energy)", t,
        std::to_string(drop.regionVolumeMl) + " ml between them, all frames");
  }
  std::printf("POD singular values (cm/s): %.6g %.6g %.6g %.6g (first 4, vessel)\n",
              pod.singularValues[0], pod.singularValues[1], pod.singularValues[2],
              pod.singularValues[3]);
  if (argc > 1) {
    // The same matrix POD decomposed: mean-subtracted snapshots of the vessel voxels.
    std::ofstream out(argv[1], std::ios::binary);
    const std::size_t l = pod.voxels.size();
    std::vector<double> column(3 * l);
    for (int f = 0; f < frames; ++f) {
      for (int c = 0; c < 3; ++c)
        for (std::size_t k = 0; k < l; ++k)
          column[c * l + k] = double(s.velocityCmS[f][c][pod.voxels[k]]) - pod.mean[c][k];
      out.write(reinterpret_cast<const char*>(column.data()),
                static_cast<std::streamsize>(column.size() * sizeof(double)));
    }
    std::printf("snapshot matrix %zu x %d written to %s\n", 3 * l, frames, argv[1]);
  }
  return 0;
}
