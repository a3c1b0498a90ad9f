// Automatic cutaways (issue 15, thesis chapter 3) on the render benchmarks' scene, the sphere
// (interest +1, not cuttable) inside the two cylinders (interest -1), seen in smart
// transparency: objective evaluations per second at 128^2 and 256^2, then simulated annealing
// of one cuboid against the exhaustive search on a grid of n cells per axis, over seeded runs.
// Prints figures; asserts nothing.
// Usage: cutaway_search [n (default 6; the thesis' case is 10)] [runs (default 20)] [size (128)]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "BenchScene.h"
#include "WallClock.h"
#include "flowlens/cutaway/Annealing.h"
#include "flowlens/render/CutawaySearch.h"
#include "flowlens/render/Renderer.h"

using namespace flowlens;

namespace {

render::Scene sceneWithInterest() {
  render::Scene s = bench::cylindersAroundSphere();
  for (auto& m : s.meshes) {
    const bool vortex = m.name == "sphere";
    m.interest.assign(m.mesh.pointsLps.size(), vortex ? 1.0f : -1.0f);
    m.cuttable = !vortex;
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const int cells = argc > 1 ? std::atoi(argv[1]) : 6;
  const int runs = argc > 2 ? std::atoi(argv[2]) : 20;
  const int size = argc > 3 ? std::atoi(argv[3]) : 128;
  auto context = render::createHeadlessContext();
  render::Renderer renderer(*context);
  const render::Scene scene = sceneWithInterest();
  const auto [low, high] = scene.bounds();
  render::Camera camera = render::Camera::fit(render::ViewPreset::Anterior, low, high);
  camera.orbit(30.0f, 20.0f);
  cutaway::CutGrid grid;
  grid.lowLps = low.x * Eigen::Vector3d::UnitX() + low.y * Eigen::Vector3d::UnitY() +
                low.z * Eigen::Vector3d::UnitZ();
  grid.highLps = high.x * Eigen::Vector3d::UnitX() + high.y * Eigen::Vector3d::UnitY() +
                 high.z * Eigen::Vector3d::UnitZ();
  grid.cells = cells;
  const render::ObjectiveParameters parameters;  // smart transparency, alpha = 1
  std::printf("%s; scene: two open cylinders (interest -1) around a sphere (+1)\n",
              renderer.glDescription().c_str());
  for (int s : {128, 256}) {
    const int evaluations = 30;
    const double seconds = bench::seconds([&] {
      for (int i = 0; i < evaluations; ++i) {
        const cutaway::CutConfiguration c{
            {CutShape::Cuboid, {i % cells, 0, 0}, {cells, cells, cells - i % 2}}};
        renderer.cutawayObjective(render::withCutaways(scene, c, grid), camera, s, s, parameters);
      }
    });
    std::printf(
        "objective at %d x %d: %.1f evaluations/s (goal at 128^2: 150; thesis: about "
        "150/s on a 2010 GPU)\n",
        s, s, evaluations / seconds);
  }
  // Every cuboid once: the exhaustive optimum, and the values annealing then looks up.
  std::map<std::array<int, 6>, double> values;
  const auto f = [&](const cutaway::CutConfiguration& c) {
    const std::array<int, 6> key{c[0].low[0],  c[0].low[1],  c[0].low[2],
                                 c[0].high[0], c[0].high[1], c[0].high[2]};
    if (const auto found = values.find(key); found != values.end()) return found->second;
    const double v = renderer.cutawayObjective(render::withCutaways(scene, c, grid), camera, size,
                                               size, parameters) -
                     cutaway::volumePenalty(c, grid, render::kCutawayVolumeWeight);
    values.emplace(key, v);
    return v;
  };
  double optimum = -1e300;
  cutaway::CutConfiguration best;
  const double exhaustiveSeconds = bench::seconds([&] {
    for (const auto& box : cutaway::everyBox(CutShape::Cuboid, grid))
      if (const double v = f({box}); v > optimum) optimum = v, best = {box};
  });
  std::printf(
      "exhaustive, one cuboid, n = %d, %d x %d: %zu evaluations in %.1f s; best %s, f = "
      "%.5f\n",
      cells, size, size, values.size(), exhaustiveSeconds, cutaway::describe(best).c_str(),
      optimum);
  int reached = 0;
  long evaluations = 0;
  for (int r = 0; r < runs; ++r) {
    cutaway::AnnealingParameters p;
    p.seed = static_cast<std::uint64_t>(r + 1);
    const auto result = cutaway::anneal({{CutShape::Cuboid, {0, 0, 0}, {1, 1, 1}}}, grid, f, p);
    if (result.bestValue >= optimum - 1e-9) ++reached;
    evaluations += result.evaluations;
  }
  const double perEvaluation = exhaustiveSeconds / double(values.size());
  std::printf(
      "annealing (Table 2 defaults): optimum reached in %d of %d seeded runs; %.0f "
      "distinct evaluations per run, about %.1f s per run at the rate above (thesis, n = "
      "10: SA 158 s on average against 3388 s exhaustive)\n",
      reached, runs, double(evaluations) / runs, perEvaluation * double(evaluations) / runs);
  return 0;
}
