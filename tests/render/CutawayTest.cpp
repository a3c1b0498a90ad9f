// Cutaways (render/Scene.h): each shape removes exactly the layers of cuttable meshes whose
// surface points lie inside it, as the test's own ray cast and inside tests find them, in the
// illustration buffer (so in every transparent style and the flow texture) and in opaque
// shading; a mesh marked not cuttable stays whole; bad cutaways are named.

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "RenderTestSupport.h"
#include "flowlens/render/Shapes.h"

using namespace flowlens;
using namespace flowlens::render;

namespace {

constexpr int kWidth = 120, kHeight = 100;
const glm::vec3 kWallColour(0.9f, 0.1f, 0.1f), kInnerColour(0.1f, 0.1f, 0.9f);

// A wall (sphere of 30 mm, cuttable) around a vortex stand-in (sphere of 10 mm, not cuttable).
Scene wallAroundCore() {
  Scene s;
  s.meshes.push_back({"wall", sphere({0, 0, 0}, 30.0f, 96, 48), kWallColour});
  s.meshes.push_back({"core", sphere({2, 0, 1}, 10.0f, 48, 24), kInnerColour});
  s.meshes[1].cuttable = false;
  return s;
}

Camera frontCamera(const Scene& scene) {
  const auto [low, high] = scene.bounds();
  return Camera::fit(ViewPreset::Anterior, low, high);
}

// The test's own inside tests, on the shapes' definitions.
bool inside(const Cutaway& c, const glm::vec3& p) {
  const glm::vec3 d = p - c.centreLps;
  const glm::vec3 q(glm::dot(d, c.axesLps[0]), glm::dot(d, c.axesLps[1]),
                    glm::dot(d, c.axesLps[2]));
  switch (c.shape) {
    case CutShape::Sphere:
      return glm::length(q) < c.halfSizeMm.x;
    case CutShape::Cuboid:
      return std::abs(q.x) < c.halfSizeMm.x && std::abs(q.y) < c.halfSizeMm.y &&
             std::abs(q.z) < c.halfSizeMm.z;
    case CutShape::Cylinder:
      return std::hypot(q.x, q.y) < c.halfSizeMm.x && std::abs(q.z) < c.halfSizeMm.z;
    case CutShape::HalfSpace:
      return q.z > 0.0f;
  }
  return false;
}

struct Expected {
  std::vector<float> depthsMm;  // the kept layers, front to back
  std::vector<std::uint32_t> meshes;
  bool ambiguous = false;  // a ray through an edge, or a hit within 0.05 mm of a cut
  int removed = 0;
};

Expected expectedLayers(const Scene& scene, const Camera& camera, int x, int y) {
  const auto hits = test::castRay(scene, camera, kWidth, kHeight, x, y);
  Expected e;
  e.ambiguous = hits.ambiguous;
  const glm::vec3 eye = camera.eyeLps();
  const glm::vec3 ray = camera.rayThrough(float(x) + 0.5f, float(y) + 0.5f, kWidth, kHeight);
  const float alongView = glm::dot(ray, glm::normalize(camera.targetLps - eye));
  for (const auto& hit : hits.hits) {
    const float t = hit.depthMm / alongView;
    bool cut = false;
    if (scene.meshes[hit.mesh].cuttable)
      for (const auto& c : scene.cutaways) {
        const bool here = inside(c, eye + ray * t);
        if (here != inside(c, eye + ray * (t - 0.05f)) ||
            here != inside(c, eye + ray * (t + 0.05f)))
          e.ambiguous = true;
        cut = cut || here;
      }
    if (cut) {
      ++e.removed;
      continue;
    }
    e.depthsMm.push_back(hit.depthMm);
    e.meshes.push_back(hit.mesh);
  }
  return e;
}

std::vector<Cutaway> oneOfEachShape() {
  Cutaway ball{CutShape::Sphere, {0, -30, 0}, glm::mat3(1.0f), {15, 0, 0}};
  Cutaway box{CutShape::Cuboid,
              {5, -25, 3},
              glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(0, 0, 1))),
              {12, 10, 8}};
  // Its axis (the third) along L, across the front of the wall, with both ends in the wall.
  Cutaway slot{CutShape::Cylinder,
               {0, -28, 2},
               glm::mat3(glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(1, 0, 0)),
               {8, 0, 15}};
  // Through the wall and into the core, which must stay whole.
  Cutaway deep{CutShape::Sphere, {0, -18, 0}, glm::mat3(1.0f), {14, 0, 0}};
  // What lies anterior of y = -20 (the third axis points anterior).
  Cutaway cap{CutShape::HalfSpace,
              {0, -20, 0},
              glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(0, -1, 0)),
              {}};
  return {ball, box, slot, deep, cap};
}

}  // namespace

TEST(Cutaway, EachShapeRemovesExactlyTheCuttableLayersInsideIt) {
  auto& renderer = test::sharedRenderer();
  for (const Cutaway& c : oneOfEachShape()) {
    SCOPED_TRACE(cutShapeName(c.shape));
    Scene scene = wallAroundCore();
    scene.cutaways = {c};
    const Camera camera = frontCamera(scene);
    const FragmentLayers layers = renderer.captureFragments(scene, camera, kWidth, kHeight);
    int compared = 0, mismatched = 0, removed = 0, coreLayers = 0;
    double worstDepth = 0.0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const Expected e = expectedLayers(scene, camera, x, y);
        if (e.ambiguous) continue;
        ++compared;
        removed += e.removed;
        const std::size_t p = std::size_t(y) * kWidth + x;
        if (e.depthsMm.size() != layers.count[p]) {
          ++mismatched;
          continue;
        }
        for (std::size_t k = 0; k < e.depthsMm.size(); ++k) {
          const Fragment& f = layers.fragments[layers.first[p] + k];
          EXPECT_EQ(f.mesh, e.meshes[k]);
          worstDepth = std::max(worstDepth, double(std::abs(f.depthMm - e.depthsMm[k])));
          if (f.mesh == 1) ++coreLayers;
        }
      }
    EXPECT_EQ(mismatched, 0);
    EXPECT_GT(compared, kWidth * kHeight * 9 / 10);
    EXPECT_GT(removed, 200);     // the cut takes a real part of the wall
    EXPECT_GT(coreLayers, 200);  // and the core is all there
    EXPECT_LT(worstDepth, 0.05);
  }
}

TEST(Cutaway, OpaqueShadingShowsWhatTheCutUncovers) {
  auto& renderer = test::sharedRenderer();
  const Scene whole = wallAroundCore();
  const Camera camera = frontCamera(whole);
  auto coreSeen = [](const RgbaImage& image, int x, int y) {
    const auto* p = image.at(x, y);
    return p[2] > p[0] + 20;
  };
  const RgbaImage closed =
      renderer.renderOpaque(whole, camera, kWidth, kHeight, OpaqueStyle::Phong);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) ASSERT_FALSE(coreSeen(closed, x, y));  // behind the wall
  for (const Cutaway& c : oneOfEachShape()) {
    SCOPED_TRACE(cutShapeName(c.shape));
    Scene scene = whole;
    scene.cutaways = {c};
    const RgbaImage image =
        renderer.renderOpaque(scene, camera, kWidth, kHeight, OpaqueStyle::Phong);
    int compared = 0, agree = 0, uncovered = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const Expected e = expectedLayers(scene, camera, x, y);
        if (e.ambiguous) continue;
        ++compared;
        const bool coreInFront = !e.meshes.empty() && e.meshes.front() == 1;
        if (coreInFront) ++uncovered;
        if (coreInFront == coreSeen(image, x, y)) ++agree;
      }
    EXPECT_GT(uncovered, 100);
    EXPECT_GE(agree, compared * 99 / 100);
  }
}

TEST(Cutaway, ANewCutStartsTheFlowTextureAgain) {
  Scene scene = wallAroundCore();
  for (auto& m : scene.meshes) m.vectorsLps.assign(m.mesh.pointsLps.size(), glm::vec3(0, 0, 1));
  const Camera camera = frontCamera(scene);
  auto& renderer = test::sharedRenderer();
  LicParameters p;
  p.iterations = 5;
  renderer.renderLic(scene, camera, 64, 64, p);
  EXPECT_TRUE(renderer.renderLic(scene, camera, 64, 64, p, glm::vec3(0.0f), false, true).continued);
  scene.cutaways = {oneOfEachShape().front()};
  EXPECT_FALSE(
      renderer.renderLic(scene, camera, 64, 64, p, glm::vec3(0.0f), false, true).continued);
}

TEST(Cutaway, BadCutawaysAreNamed) {
  Scene scene = wallAroundCore();
  const Camera camera = frontCamera(scene);
  auto& renderer = test::sharedRenderer();
  auto message = [&](const Scene& s) {
    try {
      renderer.renderOpaque(s, camera, 32, 32, OpaqueStyle::Phong);
    } catch (const RenderError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Cutaway skewed = oneOfEachShape()[1];
  skewed.axesLps[1] = glm::vec3(1, 1, 0);
  scene.cutaways = {oneOfEachShape()[0], skewed};
  EXPECT_EQ(message(scene), "cutaway 2 (cuboid): its axes must be unit and orthogonal");
  Cutaway flat = oneOfEachShape()[2];  // the cylinder
  flat.halfSizeMm.z = 0.0f;
  scene.cutaways = {flat};
  EXPECT_EQ(message(scene), "cutaway 1 (cylinder): its sizes must be positive mm");
  scene.cutaways.assign(kMaxCutaways + 1, oneOfEachShape()[0]);
  EXPECT_EQ(message(scene), "the scene has 17 cutaways; at most 16 can be drawn");
  EXPECT_THROW(parseCutShape("cone"), InputError);
  for (auto shape : {CutShape::Sphere, CutShape::Cuboid, CutShape::Cylinder, CutShape::HalfSpace})
    EXPECT_EQ(parseCutShape(cutShapeName(shape)), shape);
}

// Cut lines: a wall fragment kept by every cut but inside one grown by the line's width is on
// the cut line, in the buffer's layers exactly, and drawn amber in opaque shading.
TEST(Cutaway, CutLinesMarkTheWallJustOutsideEachCut) {
  auto& renderer = test::sharedRenderer();
  constexpr float kLineMm = 2.0f;
  const auto amber = [](const RgbaImage& image, int x, int y) {
    const auto* p = image.at(x, y);
    return p[0] > 80 && p[1] > 0.5 * p[0] && p[1] < 0.9 * p[0] && p[2] < 0.35 * p[0];
  };
  for (const Cutaway& c : oneOfEachShape()) {
    SCOPED_TRACE(cutShapeName(c.shape));
    Scene scene = wallAroundCore();
    scene.cutaways = {c};
    scene.cutLineWidthMm = kLineMm;
    Cutaway grown = c;
    grown.halfSizeMm += glm::vec3(kLineMm);
    if (c.shape == CutShape::HalfSpace) grown.centreLps -= kLineMm * c.axesLps[2];
    const Camera camera = frontCamera(scene);
    const FragmentLayers layers = renderer.captureFragments(scene, camera, kWidth, kHeight);
    const RgbaImage image =
        renderer.renderOpaque(scene, camera, kWidth, kHeight, OpaqueStyle::Phong);
    const RgbaImage plain = [&] {
      Scene without = scene;
      without.cutLineWidthMm = 0.0f;
      return renderer.renderOpaque(without, camera, kWidth, kHeight, OpaqueStyle::Phong);
    }();
    const glm::vec3 eye = camera.eyeLps();
    int onLine = 0, wrong = 0, compared = 0, amberFront = 0, amberAgree = 0, amberPlain = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const Expected e = expectedLayers(scene, camera, x, y);
        if (e.ambiguous) continue;
        const std::size_t p = std::size_t(y) * kWidth + x;
        if (e.depthsMm.size() != layers.count[p]) continue;  // the layers test's business
        const glm::vec3 ray = camera.rayThrough(float(x) + 0.5f, float(y) + 0.5f, kWidth, kHeight);
        const float alongView = glm::dot(ray, glm::normalize(camera.targetLps - eye));
        for (std::size_t k = 0; k < e.depthsMm.size(); ++k) {
          const glm::vec3 at = eye + ray * (e.depthsMm[k] / alongView);
          // Too near the grown boundary to tell.
          if (inside(grown, at + 0.05f * ray) != inside(grown, at - 0.05f * ray)) continue;
          const bool expected = e.meshes[k] == 0 && inside(grown, at);
          const bool got = layers.fragments[layers.first[p] + k].onCutLine;
          ++compared;
          if (expected) ++onLine;
          if (expected != got) ++wrong;
          if (k == 0) {
            ++amberFront;
            if (expected == amber(image, x, y)) ++amberAgree;
            if (amber(plain, x, y)) ++amberPlain;
          }
        }
      }
    EXPECT_GT(onLine, 40);
    EXPECT_LE(wrong, compared / 500);
    EXPECT_GE(amberAgree, amberFront * 99 / 100);
    EXPECT_EQ(amberPlain, 0);  // no lines without a width
  }
}
