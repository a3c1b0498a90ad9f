// Neighbour links, boundary classification and smart transparency on scenes with analytic
// answers, and the GPU passes against the CPU reference on the same fragments.

#include <gtest/gtest.h>

#include <cmath>

#include "RenderTestSupport.h"
#include "flowlens/render/Shapes.h"
#include "flowlens/render/TransparencyReference.h"

using namespace flowlens;
using namespace flowlens::render;

namespace {

constexpr float kInner = 20.0f, kOuter = 35.0f, kLength = 100.0f;

// Both open cylinders in one mesh (inner triangles first): components come from connectivity.
Scene cylindersInOneMesh(std::size_t& innerTriangles) {
  TriangleMesh inner = openCylinder({0, 0, 0}, {0, 0, 1}, kInner, kLength, 96, 4);
  const TriangleMesh outer = openCylinder({0, 0, 0}, {0, 0, 1}, kOuter, kLength, 96, 4);
  innerTriangles = inner.triangles.size();
  const auto offset = static_cast<std::uint32_t>(inner.pointsLps.size());
  inner.pointsLps.insert(inner.pointsLps.end(), outer.pointsLps.begin(), outer.pointsLps.end());
  inner.normals.insert(inner.normals.end(), outer.normals.begin(), outer.normals.end());
  for (auto t : outer.triangles)
    inner.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  Scene s;
  s.meshes.push_back({"cylinders", inner, {0.7f, 0.7f, 0.9f}});
  return s;
}

// Pixel positions of the analytic silhouette generators and rims of an open cylinder about S
// seen from the eye (0, -d, 0): silhouettes at L = +-R sqrt(1 - R^2/d^2), P = -R^2/d.
std::vector<glm::vec2> projectedOutline(const Camera& camera, float radius, float sceneRadius,
                                        int w, int h, bool rims) {
  const glm::mat4 m = camera.projection(float(w) / float(h), sceneRadius) * camera.view();
  const float d = camera.distanceMm;
  std::vector<glm::vec3> points;
  for (int k = 0; k <= 2000; ++k) {
    const float z = kLength * (float(k) / 2000.0f - 0.5f);
    const float x = radius * std::sqrt(1.0f - radius * radius / (d * d));
    points.push_back({x, -radius * radius / d, z});
    points.push_back({-x, -radius * radius / d, z});
    if (rims) {
      const float angle = 2.0f * float(M_PI) * float(k) / 2000.0f;
      points.push_back({radius * std::cos(angle), radius * std::sin(angle), kLength / 2});
      points.push_back({radius * std::cos(angle), radius * std::sin(angle), -kLength / 2});
    }
  }
  std::vector<glm::vec2> out;
  for (const auto& p : points) {
    const glm::vec4 c = m * glm::vec4(p, 1.0f);
    out.push_back({(c.x / c.w * 0.5f + 0.5f) * float(w), (0.5f - c.y / c.w * 0.5f) * float(h)});
  }
  return out;
}

float distanceTo(const std::vector<glm::vec2>& outline, float x, float y) {
  float best = 1e9f;
  for (const auto& p : outline) best = std::min(best, glm::length(p - glm::vec2(x, y)));
  return best;
}

}  // namespace

TEST(SmartTransparency, CylinderLinksAreSymmetricStayOnTheirSurfaceAndFindTheSilhouettes) {
  std::size_t innerTriangles = 0;
  const Scene scene = cylindersInOneMesh(innerTriangles);
  const auto [low, high] = scene.bounds();
  const Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  const int w = 160, h = 120;
  const auto r =
      test::sharedRenderer().renderTransparent(scene, camera, w, h, {}, glm::vec3(1.0f), true);
  const auto& f = r.layers.fragments;
  ASSERT_GT(f.size(), 10000u);
  const int opposite[4] = {1, 0, 3, 2};
  std::size_t links = 0;
  for (std::size_t a = 0; a < f.size(); ++a) {
    for (int d = 0; d < 4; ++d) {
      const auto b = r.neighbours[a][static_cast<std::size_t>(d)];
      if (b == kNoNeighbour) continue;
      ++links;
      ASSERT_EQ(r.neighbours[b][static_cast<std::size_t>(opposite[d])], a) << "asymmetric link";
      EXPECT_EQ(f[a].component, f[b].component);
      EXPECT_EQ(f[a].primitive < innerTriangles, f[b].primitive < innerTriangles)
          << "a link joins the inner and the outer cylinder";
    }
  }
  EXPECT_GT(links, 3 * f.size());  // most fragments have all four links
  // Fragments with fewer than four links (beta fixed at 1) lie on the analytic silhouettes or
  // rims of their own cylinder: within 1.5 pixels (rasterisation puts a fragment up to 0.71
  // pixel from the curve, the tessellation into 96 sides moves the silhouette by 0.1 pixel).
  const float radius = scene.radiusAround(camera.targetLps);
  const auto innerOutline = projectedOutline(camera, kInner, radius, w, h, true);
  const auto outerOutline = projectedOutline(camera, kOuter, radius, w, h, true);
  const auto innerSilhouette = projectedOutline(camera, kInner, radius, w, h, false);
  std::size_t boundary = 0, halos = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t p = std::size_t(y) * w + x;
      for (std::uint32_t a = r.layers.first[p]; a < r.layers.first[p] + r.layers.count[p]; ++a) {
        const bool inner = f[a].primitive < innerTriangles;
        const float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
        const int linked = int(std::count_if(r.neighbours[a].begin(), r.neighbours[a].end(),
                                             [](auto b) { return b != kNoNeighbour; }));
        if (linked < 4) {
          ++boundary;
          EXPECT_LT(distanceTo(inner ? innerOutline : outerOutline, cx, cy), 1.5f)
              << "boundary fragment off its silhouette at " << x << ", " << y;
        }
        // Halo seeds (gamma fixed at 1: a neighbour lies on a deeper layer) are on the outer
        // back wall right next to the inner cylinder's silhouette, which occludes it.
        if (r.fields[a].z == 1.0f && linked == 4) {
          ++halos;
          EXPECT_FALSE(inner);
          // ... on the near side of that silhouette: the pixel sees only the outer cylinder, and
          // the seed is its back wall (layer 1), whose neighbour inside the silhouette is layer 3.
          EXPECT_EQ(r.layers.count[p], 2u) << "halo seed at " << x << ", " << y;
          EXPECT_EQ(a - r.layers.first[p], 1u);
          EXPECT_LT(distanceTo(innerSilhouette, cx, cy), 1.5f) << "halo seed at " << x << ", " << y;
        }
      }
    }
  }
  EXPECT_GT(boundary, 200u);
  EXPECT_GT(halos, 100u);
}

TEST(SmartTransparency, GpuPassesAgreeWithTheCpuReference) {
  Scene scene;
  scene.meshes.push_back({"vessel",
                          openCylinder({0, 0, 0}, {0.2f, 0.1f, 1.0f}, 30.0f, 110.0f, 80, 6),
                          {0.8f, 0.8f, 0.85f}});
  scene.meshes.push_back({"vortex", sphere({5, -3, 10}, 14.0f, 48, 24), {0.9f, 0.3f, 0.2f}});
  scene.meshes.push_back(
      {"core", openCylinder({0, 0, -5}, {1, 0, 0.3f}, 6.0f, 50.0f, 32, 4), {0.2f, 0.5f, 0.9f}});
  const auto [low, high] = scene.bounds();
  Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  camera.orbit(25.0f, 15.0f);
  std::vector<glm::vec3> colours;
  for (const auto& m : scene.meshes) colours.push_back(m.colour);
  const glm::vec3 background(0.95f, 0.95f, 1.0f);
  for (auto style : {TransparencyStyle::ConstantAlpha, TransparencyStyle::AngleBased,
                     TransparencyStyle::NormalVariation, TransparencyStyle::Smart}) {
    TransparencyParameters p;
    p.style = style;
    p.profile = ProfileFunction::Exponential;
    p.p = 2.0f;
    const auto gpu =
        test::sharedRenderer().renderTransparent(scene, camera, 128, 96, p, background, true);
    const auto links = referenceNeighbours(gpu.layers, boundingRadius(scene), p);
    std::size_t differing = 0;
    for (std::size_t a = 0; a < links.size(); ++a) differing += links[a] != gpu.neighbours[a];
    EXPECT_EQ(differing, 0u) << "fragments whose links differ, style " << int(style);
    const auto cpu = referenceTransparency(gpu.layers, gpu.neighbours, p, colours, background);
    float worstField = 0.0f, worstColour = 0.0f;
    for (std::size_t a = 0; a < cpu.fields.size(); ++a)
      for (int c = 0; c < 3; ++c)
        worstField = std::max(worstField, std::abs(cpu.fields[a][c] - gpu.fields[a][c]));
    for (std::size_t q = 0; q < cpu.colour.size(); ++q)
      for (int c = 0; c < 3; ++c)
        worstColour = std::max(worstColour, std::abs(cpu.colour[q][c] - gpu.colour[q][c]));
    EXPECT_LE(worstField, 1e-3f) << "style " << int(style);
    EXPECT_LE(worstColour, 1e-3f) << "style " << int(style);
  }
}
