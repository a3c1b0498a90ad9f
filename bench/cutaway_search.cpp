// Automatic cutaways (issue 15, thesis chapter 3) on the render benchmarks' scene, the sphere
// (interest +1, not cuttable) inside the two cylinders (interest -1), seen in smart
// transparency: objective evaluations per second at 128^2 and 256^2 (and without the diffusion),
// then simulated annealing of one cuboid against the exhaustive search on a grid of n cells per
// axis, over seeded runs.
// Prints figures; asserts nothing.
// Usage: cutaway_search [n (default 6; the thesis' case is 10)] [runs (default 20)] [size (128)]
//        [values file: the exhaustive search's values, kept there and read back by a later run
//         with the same n and size, so that annealing's variants can be compared in seconds]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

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
  // Evaluations as a search makes them (the layers prepared once per view), beside a whole
  // rendering per evaluation (Renderer::cutawayObjective), after a few to warm the shaders.
  for (int s : {128, 256}) {
    auto prepared = renderer.prepareCutawayObjective(scene, camera, s, s, parameters);
    const auto box = [&](int i) {
      return cutaway::CutConfiguration{
          {CutShape::Cuboid, {i % cells, 0, 0}, {cells, cells, cells - i % 2}}};
    };
    const auto rate = [&](const auto& evaluate) {
      for (int i = 0; i < 10; ++i) evaluate(box(i));
      const int evaluations = s == 128 ? 300 : 100;
      return evaluations / bench::seconds([&] {
               for (int i = 0; i < evaluations; ++i) evaluate(box(i));
             });
    };
    const double searched = rate([&](const cutaway::CutConfiguration& c) {
      return prepared.imageTerm(render::placedCutaways(c, grid));
    });
    const double whole = rate([&](const cutaway::CutConfiguration& c) {
      return renderer.cutawayObjective(render::withCutaways(scene, c, grid), camera, s, s,
                                       parameters);
    });
    // Without the diffusion: the opaque styles (Phong and Gooch, render::isOpaque) count the
    // nearest layer only; constant alpha composites every layer at alpha = s.
    const auto lighterStyle = [&](bool opaque, render::TransparencyStyle transparency) {
      render::ObjectiveParameters lighter = parameters;
      lighter.opaque = opaque;
      lighter.transparency.style = transparency;
      auto p = renderer.prepareCutawayObjective(scene, camera, s, s, lighter);
      return rate([&](const cutaway::CutConfiguration& c) {
        return p.imageTerm(render::placedCutaways(c, grid));
      });
    };
    const double constantAlpha = lighterStyle(false, render::TransparencyStyle::ConstantAlpha);
    const double opaque = lighterStyle(true, render::TransparencyStyle::Smart);
    std::printf(
        "objective at %d x %d: %.1f evaluations/s as the search makes them, %.1f as whole "
        "renderings; as the search makes them in constant alpha %.1f, opaque %.1f (goal at "
        "128^2: 150; thesis: about 150/s on a 2010 GPU)\n",
        s, s, searched, whole, constantAlpha, opaque);
  }
  // Every cuboid once: the exhaustive optimum, and the values annealing then looks up.
  std::map<std::array<int, 6>, double> values;
  auto prepared = renderer.prepareCutawayObjective(scene, camera, size, size, parameters);
  const auto f = [&](const cutaway::CutConfiguration& c) {
    const std::array<int, 6> key{c[0].low[0],  c[0].low[1],  c[0].low[2],
                                 c[0].high[0], c[0].high[1], c[0].high[2]};
    if (const auto found = values.find(key); found != values.end()) return found->second;
    const double v = prepared.imageTerm(render::placedCutaways(c, grid)) -
                     cutaway::volumePenalty(c, grid, render::kCutawayVolumeWeight);
    values.emplace(key, v);
    return v;
  };
  const auto boxes = cutaway::everyBox(CutShape::Cuboid, grid);
  double exhaustiveSeconds = 0.0;
  const std::string kept = argc > 4 ? argv[4] : "";
  if (!kept.empty() && std::filesystem::exists(kept)) {
    std::ifstream in(kept, std::ios::binary);
    std::vector<double> stored(boxes.size() + 1);
    in.read(reinterpret_cast<char*>(stored.data()),
            static_cast<std::streamsize>(stored.size() * sizeof(double)));
    if (!in || in.peek() != EOF) {
      std::fprintf(stderr, "%s: not the values of n = %d\n", kept.c_str(), cells);
      return 1;
    }
    exhaustiveSeconds = stored[0];
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const auto& b = boxes[i];
      values.emplace(
          std::array<int, 6>{b.low[0], b.low[1], b.low[2], b.high[0], b.high[1], b.high[2]},
          stored[i + 1]);
    }
    std::printf("values read from %s (the exhaustive search's time is the run's that wrote it)\n",
                kept.c_str());
  } else {
    exhaustiveSeconds = bench::seconds([&] {
      for (const auto& box : boxes) f({box});
    });
    if (!kept.empty()) {
      std::vector<double> stored{exhaustiveSeconds};
      for (const auto& box : boxes) stored.push_back(f({box}));
      const std::string partial = kept + ".partial";
      std::ofstream(partial, std::ios::binary)
          .write(reinterpret_cast<const char*>(stored.data()),
                 static_cast<std::streamsize>(stored.size() * sizeof(double)));
      std::filesystem::rename(partial, kept);
    }
  }
  double optimum = -1e300;
  cutaway::CutConfiguration best;
  for (const auto& box : boxes)
    if (const double v = f({box}); v > optimum) optimum = v, best = {box};
  std::printf(
      "exhaustive, one cuboid, n = %d, %d x %d: %zu evaluations in %.1f s; best %s, f = "
      "%.5f\n",
      cells, size, size, values.size(), exhaustiveSeconds, cutaway::describe(best).c_str(),
      optimum);
  const double perEvaluation = exhaustiveSeconds / double(values.size());
  const cutaway::AnnealingParameters kDefaults;
  // Table 2 as the thesis runs it (one chain heated to an acceptance of 0.8, stopping when
  // frozen), one chain of our heating and cooling with the final climb, and our defaults (four
  // such chains).
  const struct {
    const char* name;
    int chains;
    bool finalClimb;
    double heatedAcceptance;
    double cooling;
  } variants[] = {
      {"Table 2, one chain stopping when frozen as the thesis", 1, false, 0.8, 0.9},
      {"one chain of the defaults", 1, true, kDefaults.heatedAcceptance, kDefaults.cooling},
      {"the defaults: 4 chains heated to an acceptance of 0.5, cooling at 0.99, the "
       "final climb",
       kDefaults.chains, true, kDefaults.heatedAcceptance, kDefaults.cooling}};
  for (const auto& variant : variants) {
    int reached = 0;
    long evaluations = 0;
    double gap = 0.0, worstGap = 0.0;
    for (int r = 0; r < runs; ++r) {
      cutaway::AnnealingParameters p;
      p.seed = static_cast<std::uint64_t>(r + 1);
      p.chains = variant.chains;
      p.heatedAcceptance = variant.heatedAcceptance;
      p.finalClimb = variant.finalClimb;
      p.cooling = variant.cooling;
      const auto result = cutaway::anneal({{CutShape::Cuboid, {0, 0, 0}, {1, 1, 1}}}, grid, f, p);
      if (result.bestValue >= optimum - 1e-9) ++reached;
      evaluations += result.evaluations;
      gap += optimum - result.bestValue;
      worstGap = std::max(worstGap, optimum - result.bestValue);
    }
    std::printf(
        "annealing (%s): optimum reached in %d of %d seeded runs; %.0f "
        "distinct evaluations per run, about %.1f s per run at the rate above (thesis, n = "
        "10: SA 158 s on average against 3388 s exhaustive); the runs' best below the optimum "
        "by %.5f on average, %.5f at worst\n",
        variant.name, reached, runs, double(evaluations) / runs,
        perEvaluation * double(evaluations) / runs, gap / runs, worstGap);
  }
  return 0;
}
