// The cutaway objective's image term (thesis Eq. 1) against the test's own computation from a
// CPU ray cast of the same scene: opaque, and with constant-alpha transparency whose opacity
// the test knows, through a cutaway, with an interest that varies over a surface.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "RenderTestSupport.h"
#include "flowlens/cutaway/Annealing.h"
#include "flowlens/render/Shapes.h"
#include "flowlens/render/TransparencyReference.h"

using namespace flowlens;
using namespace flowlens::render;

namespace {

constexpr int kWidth = 96, kHeight = 80;
constexpr float kWeight = 1.5f;  // Eq. 1's alpha, not 1, so that a swapped sign shows

// A wall (sphere of 30 mm, interest -(1 + z / 60): more in the way above) around a core (a
// sphere, interest +1, not cuttable).
Scene wallAroundCore(float coreRadius = 10.0f) {
  Scene s;
  s.meshes.push_back({"wall", sphere({0, 0, 0}, 30.0f, 96, 48), {0.8f, 0.2f, 0.2f}});
  s.meshes.push_back({"core", sphere({2, 0, 1}, coreRadius, 48, 24), {0.2f, 0.2f, 0.8f}});
  for (const auto& p : s.meshes[0].mesh.pointsLps)
    s.meshes[0].interest.push_back(-(1.0f + p[2] / 60.0f));
  s.meshes[1].interest.assign(s.meshes[1].mesh.pointsLps.size(), 1.0f);
  s.meshes[1].cuttable = false;
  return s;
}

float interestAt(std::uint32_t mesh, const glm::vec3& p) {
  return mesh == 0 ? -(1.0f + p.z / 60.0f) : 1.0f;
}

// The test's Eq. 1 image term: per pixel, the ray cast's layers less those the (spherical)
// cutaways remove, composited with opacity `alpha` (1: opaque, the nearest layer alone).
double expectedTerm(const Scene& scene, const Camera& camera, float alpha) {
  double sum = 0.0;
  const glm::vec3 eye = camera.eyeLps();
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const auto hits = test::castRay(scene, camera, kWidth, kHeight, x, y);
      const glm::vec3 ray = camera.rayThrough(float(x) + 0.5f, float(y) + 0.5f, kWidth, kHeight);
      const float cosine = glm::dot(ray, glm::normalize(camera.targetLps - eye));
      double transmittance = 1.0, pixel = 0.0;
      for (const auto& hit : hits.hits) {
        const glm::vec3 p = eye + ray * (hit.depthMm / cosine);
        const auto removes = [&](const Cutaway& c) {
          return glm::length(p - c.centreLps) < c.halfSizeMm.x;
        };
        if (scene.meshes[hit.mesh].cuttable &&
            std::any_of(scene.cutaways.begin(), scene.cutaways.end(), removes))
          continue;
        const double i = interestAt(hit.mesh, p);
        pixel += transmittance * alpha * (kWeight * std::max(i, 0.0) - std::max(-i, 0.0));
        transmittance *= 1.0 - alpha;
      }
      sum += pixel;
    }
  return sum / (double(kWidth) * kHeight);
}

// The searches' case: the wall around a core of 16 mm, seen a little from the side and near,
// with a 4-cell grid over the scene's box.
struct SearchCase {
  Scene scene = wallAroundCore(16.0f);
  Camera camera;
  cutaway::CutGrid grid;
  SearchCase() {
    const auto [low, high] = scene.bounds();
    camera = Camera::fit(ViewPreset::Anterior, low, high);
    camera.orbit(20.0f, 10.0f);
    camera.zoom(1.5f);
    grid.lowLps = Eigen::Vector3d(low.x, low.y, low.z);
    grid.highLps = Eigen::Vector3d(high.x, high.y, high.z);
    grid.cells = 4;
  }
  // Eq. 1 for one grid box at 48 x 40, beta = 0.001.
  double objective(const cutaway::GridPrimitive& box, const ObjectiveParameters& parameters) const {
    Scene cut = scene;
    const auto placed = cutaway::place(box, grid);
    const Eigen::Vector3f c = placed.centreLps.cast<float>(), h = placed.halfSizeMm.cast<float>();
    cut.cutaways.push_back(
        {placed.shape, {c.x(), c.y(), c.z()}, glm::mat3(1.0f), {h.x(), h.y(), h.z()}});
    return test::sharedRenderer().cutawayObjective(cut, camera, 48, 40, parameters) -
           cutaway::volumePenalty({box}, grid, 0.001);
  }
};

}  // namespace

TEST(CutawayObjective, EqualsTheRayCastsTermOpaqueAndTransparentWithAndWithoutACut) {
  auto& renderer = test::sharedRenderer();
  Scene scene = wallAroundCore();
  const auto [low, high] = scene.bounds();
  const Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  ObjectiveParameters opaque;
  opaque.opaque = true;
  opaque.positiveWeight = kWeight;
  ObjectiveParameters constant;
  constant.transparency.style = TransparencyStyle::ConstantAlpha;
  constant.transparency.s = 0.4f;
  constant.positiveWeight = kWeight;
  for (bool cut : {false, true}) {
    SCOPED_TRACE(cut ? "with a cut" : "whole");
    scene.cutaways.clear();
    if (cut) scene.cutaways.push_back({CutShape::Sphere, {0, -25, 4}, glm::mat3(1.0f), {18, 0, 0}});
    for (const auto& [parameters, alpha] : {std::pair{opaque, 1.0f}, std::pair{constant, 0.4f}}) {
      SCOPED_TRACE(alpha == 1.0f ? "opaque" : "constant alpha 0.4");
      // Measured: equal to 5 digits (the rasteriser samples at the pixel centres the ray cast
      // uses; the interest is linear on each triangle).
      EXPECT_NEAR(renderer.cutawayObjective(scene, camera, kWidth, kHeight, parameters),
                  expectedTerm(scene, camera, alpha), 1e-3);
    }
  }
}

// A search's evaluations (PreparedObjective): the layers through the scene's own cut are made
// once, each evaluation's cuts are removed from them, in any order, while other frames of the
// same renderer reuse its storage in between.
TEST(CutawayObjective, APreparedViewGivesEverySetOfCutsTheRayCastsTermInAnyOrder) {
  auto& renderer = test::sharedRenderer();
  Scene scene = wallAroundCore();
  scene.cutaways.push_back({CutShape::Sphere, {0, -28, -14}, glm::mat3(1.0f), {9, 0, 0}});
  const auto [low, high] = scene.bounds();
  const Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  ObjectiveParameters constant;
  constant.transparency.style = TransparencyStyle::ConstantAlpha;
  constant.transparency.s = 0.4f;
  constant.positiveWeight = kWeight;
  const ObjectiveParameters smart;  // the defaults: smart transparency
  auto prepared = renderer.prepareCutawayObjective(scene, camera, kWidth, kHeight, constant);
  auto preparedSmart = renderer.prepareCutawayObjective(scene, camera, kWidth, kHeight, smart);
  const Cutaway big{CutShape::Sphere, {0, -25, 4}, glm::mat3(1.0f), {18, 0, 0}};
  const Cutaway small{CutShape::Sphere, {6, -28, 12}, glm::mat3(1.0f), {7, 0, 0}};
  // Another frame between evaluations: more layers, a larger image, the flow texture's passes.
  Scene other = wallAroundCore(20.0f);
  other.meshes.push_back({"outer", sphere({0, 0, 0}, 40.0f, 64, 32), {0.5f, 0.5f, 0.5f}});
  LicParameters lic;
  lic.iterations = 2;
  std::map<int, double> terms, smartTerms;
  const std::vector<std::vector<Cutaway>> sets = {{big}, {small}, {}, {big, small}, {small}};
  for (std::size_t k = 0; k < sets.size(); ++k) {
    SCOPED_TRACE("set " + std::to_string(k));
    const double term = prepared.imageTerm(sets[k]);
    const double smartTerm = preparedSmart.imageTerm(sets[k]);
    renderer.renderLic(other, camera, 2 * kWidth, 2 * kHeight, lic);
    Scene expected = scene;
    expected.cutaways.insert(expected.cutaways.end(), sets[k].begin(), sets[k].end());
    EXPECT_NEAR(term, expectedTerm(expected, camera, 0.4f), 1e-3);
    // Smart transparency has no ray-cast reference here: the same cuts give the same term
    // whatever came before (set 4 repeats set 1 after larger and smaller cuts).
    if (k == 4) {
      EXPECT_NEAR(smartTerm, smartTerms.at(1), 1e-9);
    }
    terms[static_cast<int>(k)] = term;
    smartTerms[static_cast<int>(k)] = smartTerm;
  }
  // Each cut changes the terms well past the tolerances, so the comparisons tell them apart.
  for (int k : {0, 1}) {
    EXPECT_GT(std::abs(terms.at(k) - terms.at(2)), 2e-3);
    EXPECT_GT(std::abs(smartTerms.at(k) - smartTerms.at(2)), 1e-4);
  }
}

// Smart transparency, where the links and the diffusion give each layer its opacity: a prepared
// view's term for a set of cuts against the CPU reference (render/TransparencyReference.h)
// over the layers the fill leaves with the same cuts, the interest (wall -1, core +1)
// composited front to back with the reference's opacities.
TEST(CutawayObjective, APreparedViewInSmartTransparencyEqualsTheCpuReference) {
  auto& renderer = test::sharedRenderer();
  Scene scene = wallAroundCore();
  scene.meshes[0].interest.assign(scene.meshes[0].mesh.pointsLps.size(), -1.0f);
  const auto [low, high] = scene.bounds();
  Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  camera.orbit(15.0f, 10.0f);
  ObjectiveParameters smart;
  smart.positiveWeight = kWeight;
  auto prepared = renderer.prepareCutawayObjective(scene, camera, kWidth, kHeight, smart);
  const float c = std::cos(0.5f), s = std::sin(0.5f);  // a cuboid turned about S
  const Cutaway sphereCut{CutShape::Sphere, {0, -25, 4}, glm::mat3(1.0f), {18, 0, 0}};
  const Cutaway turnedBox{
      CutShape::Cuboid, {8, -24, -6}, glm::mat3(c, s, 0, -s, c, 0, 0, 0, 1), {9, 12, 7}};
  const std::vector<glm::vec3> colours(2, glm::vec3(1.0f));
  std::vector<double> terms;
  for (const std::vector<Cutaway>& cuts :
       {std::vector<Cutaway>{}, {sphereCut}, {turnedBox}, {sphereCut, turnedBox}}) {
    SCOPED_TRACE(std::to_string(cuts.size()) + " cuts");
    Scene cut = scene;
    cut.cutaways = cuts;
    const auto layers = renderer.captureFragments(cut, camera, kWidth, kHeight);
    const auto links = referenceNeighbours(layers, boundingRadius(scene), smart.transparency);
    const auto cpu =
        referenceTransparency(layers, links, smart.transparency, colours, glm::vec3(0.0f));
    double expected = 0.0;
    for (std::size_t pixel = 0; pixel < layers.first.size(); ++pixel) {
      double transmittance = 1.0;
      for (auto a = layers.first[pixel]; a < layers.first[pixel] + layers.count[pixel]; ++a) {
        const double weight = transmittance * cpu.opacity[a];
        expected += layers.fragments[a].mesh == 1 ? kWeight * weight : -weight;
        transmittance *= 1.0 - cpu.opacity[a];
      }
    }
    expected /= double(kWidth) * kHeight;
    terms.push_back(prepared.imageTerm(cuts));
    EXPECT_NEAR(terms.back(), expected, 1e-3);
  }
  // Each set of cuts changes the term well past the tolerance.
  for (std::size_t k = 1; k < terms.size(); ++k) EXPECT_GT(std::abs(terms[k] - terms[0]), 5e-3);
}

TEST(CutawayObjective, AnnealingOnTheRenderedObjectiveFindsTheExhaustiveOptimum) {
  // Issue 15's search on a grid small enough for CI: one cuboid, n = 4 (1000 boxes), at 48 x 40,
  // Table 2's defaults; the exhaustive optimum from the test's own loop. Opaque, so that the core
  // is hidden until a cut opens the wall (smart transparency shows it well enough already that
  // no cut of a 15 mm cell pays its volume here).
  const SearchCase search;
  ObjectiveParameters opaque;
  opaque.opaque = true;
  std::map<std::array<int, 6>, double> rendered;  // each box rendered once, for every run
  const cutaway::CutObjective f = [&](const cutaway::CutConfiguration& c) {
    const std::array<int, 6> key{c[0].low[0],  c[0].low[1],  c[0].low[2],
                                 c[0].high[0], c[0].high[1], c[0].high[2]};
    if (const auto found = rendered.find(key); found != rendered.end()) return found->second;
    const double v = search.objective(c[0], opaque);
    rendered.emplace(key, v);
    return v;
  };
  double optimum = -1e300;
  for (int x0 = 0; x0 < 4; ++x0)
    for (int x1 = x0 + 1; x1 <= 4; ++x1)
      for (int y0 = 0; y0 < 4; ++y0)
        for (int y1 = y0 + 1; y1 <= 4; ++y1)
          for (int z0 = 0; z0 < 4; ++z0)
            for (int z1 = z0 + 1; z1 <= 4; ++z1)
              optimum = std::max(optimum, f({{CutShape::Cuboid, {x0, y0, z0}, {x1, y1, z1}}}));
  const double uncut =
      test::sharedRenderer().cutawayObjective(search.scene, search.camera, 48, 40, opaque);
  EXPECT_GT(optimum, uncut + 0.01);  // a cut pays: the search has something to find
  int reached = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    cutaway::AnnealingParameters p;
    p.seed = seed;
    const auto r = cutaway::anneal({{CutShape::Cuboid, {0, 0, 0}, {1, 1, 1}}}, search.grid, f, p);
    if (r.bestValue >= optimum - 1e-12) ++reached;
  }
  EXPECT_GE(reached, 48) << "of 50";
}

TEST(CutawayObjective, TransparencyNeedsASmallerCut) {
  // Thesis Fig. 10: seen through smart transparency the core is partly visible already, so the
  // best cut removes less than when the wall is opaque. Only the core has an interest here (+1;
  // the wall 0), as in the thesis' figure. Exhaustive over one cuboid, n = 4.
  SearchCase search;
  auto& wall = search.scene.meshes[0];
  wall.interest.assign(wall.mesh.pointsLps.size(), 0.0f);
  const auto bestVolume = [&](const ObjectiveParameters& parameters) {
    double best = -1e300, volume = 0.0;
    for (const auto& box : cutaway::everyBox(CutShape::Cuboid, search.grid))
      if (const double v = search.objective(box, parameters); v > best)
        best = v, volume = cutaway::volumeMm3(box, search.grid);
    return volume;
  };
  ObjectiveParameters opaque;
  opaque.opaque = true;
  const double opaqueVolume = bestVolume(opaque), smartVolume = bestVolume(ObjectiveParameters{});
  EXPECT_LT(smartVolume, opaqueVolume);  // measured: 3,375 against 13,500 mm^3
}
