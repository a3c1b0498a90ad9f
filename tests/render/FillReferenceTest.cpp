// The illustration buffer's fill pass (shaders/fill.frag.glsl) against a reference computed on
// the CPU from the mesh alone: every fragment's depth, normal, facing and depth gradient, its
// mesh and its triangle, at every pixel, against a double-precision ray cast through the pixel
// centre (test::castRay). The other illustration-buffer tests read the GPU's own fragments, so
// without this a wrong fill (a flipped gradient sign, an unnormalised or flipped normal, an
// orthographic facing) would go unnoticed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>

#include "RenderTestSupport.h"
#include "flowlens/render/Shapes.h"

using namespace flowlens;
using namespace flowlens::render;

namespace {

constexpr int kWidth = 96, kHeight = 72;

// Tolerances per fragment. The GPU interpolates float view-space positions and normals over a
// view about 300 mm deep, so depths carry errors of a few 1e-3 mm (the layer test allows
// 0.05 mm) and normals of a few 1e-3 degrees; each limit is at least 15 times the worst seen on
// llvmpipe (depth 0.003 mm, normal 0.007 degrees, | |n| - 1 | 3e-7, facing 1.1e-4), yet far
// below what a wrong fill gives (an unnormalised normal is 4 to 6 % short on the coarse sphere, an
// orthographic facing is off by 0.05 to 0.18).
constexpr double kDepthMm = 0.05;
constexpr double kNormalDeg = 1.0;    // the direction of the stored normal
constexpr double kUnitLength = 1e-3;  // | |n| - 1 |: the stored normal is normalised
constexpr double kFacing = 0.01;      // |n . v|
// The gradient: depth is not linear in the image under perspective, so the reference is the
// exact difference of the triangle's plane depth between the two pixel centres of the pixel's
// 2 x 2 quad (what fine derivatives compute; llvmpipe matches it to about 1e-4 relative). It
// differs from the central difference by 1.2 % (worst 1.6 %) on the tilted plane; coarse
// derivatives, which take the difference on the quad's other row (column), one pixel away, would
// differ by about twice that: 5 % allows for them, 0.002 mm/pixel for float differences of depths
// near 300 mm.
constexpr double kGradientRelative = 0.05;
constexpr double kGradientMmPerPixel = 0.002;

struct Errors {
  std::vector<double> depth, normal, length, facing, gradient;  // gradient: relative
};

struct FillComparison {
  int eligible = 0;  // unambiguous pixels with a fragment or a hit
  int agreeing = 0;  // ... where every layer agrees within the tolerances
  int countDiffers = 0;
  int ambiguous = 0;  // rays through an edge, left out
  Errors errors;      // over every layer of the pixels with the right count
  double worstGradientMmPerPixel = 0.0;
  double medianVerticalGradient = 0.0;  // |d depth / d row| of the reference, mm/pixel
  std::string firstDisagreement;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double worst(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

FillComparison compareFill(const Scene& scene, const Camera& camera) {
  const FragmentLayers layers =
      test::sharedRenderer().captureFragments(scene, camera, kWidth, kHeight);
  FillComparison c;
  std::vector<double> verticalGradients;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t p = std::size_t(y) * kWidth + x;
      const auto cpu = test::castRay(scene, camera, kWidth, kHeight, x, y);
      // A ray through an edge may see either triangle, or both, or neither.
      c.ambiguous += cpu.ambiguous;
      if (cpu.ambiguous || (cpu.hits.empty() && layers.count[p] == 0)) continue;
      ++c.eligible;
      std::ostringstream why;
      if (cpu.hits.size() != layers.count[p]) {
        ++c.countDiffers;
        why << layers.count[p] << " fragments, " << cpu.hits.size() << " hits";
      } else {
        for (std::size_t k = 0; k < cpu.hits.size(); ++k) {
          const auto& hit = cpu.hits[k];
          const Fragment& f = layers.fragments[layers.first[p] + k];
          const glm::dvec3 n(f.normalView), reference(hit.normalView);
          const double depth = std::abs(double(f.depthMm) - hit.depthMm);
          const double angle = glm::degrees(
              std::atan2(glm::length(glm::cross(n, reference)), glm::dot(n, reference)));
          const double length = std::abs(glm::length(n) - 1.0);
          const double facing = std::abs(double(f.facing) - hit.facing);
          const glm::dvec2 g(f.depthGradient), gReference(hit.quadDepthGradient);
          const double gradient = glm::length(g - gReference);
          c.errors.depth.push_back(depth);
          c.errors.normal.push_back(angle);
          c.errors.length.push_back(length);
          c.errors.facing.push_back(facing);
          c.errors.gradient.push_back(gradient / std::max(glm::length(gReference), 0.01));
          c.worstGradientMmPerPixel = std::max(c.worstGradientMmPerPixel, gradient);
          verticalGradients.push_back(std::abs(gReference.y));
          if (f.mesh != hit.mesh || f.primitive != hit.triangle)
            why << "layer " << k << ": mesh " << f.mesh << " triangle " << f.primitive
                << ", expected mesh " << hit.mesh << " triangle " << hit.triangle << "; ";
          if (depth > kDepthMm)
            why << "layer " << k << ": depth " << f.depthMm << ", expected " << hit.depthMm << "; ";
          if (angle > kNormalDeg || length > kUnitLength)
            why << "layer " << k << ": normal (" << n.x << ", " << n.y << ", " << n.z
                << "), expected (" << reference.x << ", " << reference.y << ", " << reference.z
                << "); ";
          if (facing > kFacing)
            why << "layer " << k << ": facing " << f.facing << ", expected " << hit.facing << "; ";
          if (gradient > kGradientRelative * glm::length(gReference) + kGradientMmPerPixel)
            why << "layer " << k << ": depth gradient (" << g.x << ", " << g.y << "), expected ("
                << gReference.x << ", " << gReference.y << "); ";
        }
      }
      if (why.str().empty()) {
        ++c.agreeing;
      } else if (c.firstDisagreement.empty()) {
        c.firstDisagreement =
            "pixel " + std::to_string(x) + ", " + std::to_string(y) + ": " + why.str();
      }
    }
  }
  c.medianVerticalGradient = median(verticalGradients);
  const auto& e = c.errors;
  std::cout << "[ score    ] " << c.agreeing << " of " << c.eligible << " pixels agree ("
            << c.countDiffers << " with another layer count, " << c.ambiguous
            << " through an edge left out); median / worst: depth " << median(e.depth) << " / "
            << worst(e.depth) << " mm, normal " << median(e.normal) << " / " << worst(e.normal)
            << " deg, | |n| - 1 | " << median(e.length) << " / " << worst(e.length) << ", facing "
            << median(e.facing) << " / " << worst(e.facing) << ", gradient " << median(e.gradient)
            << " / " << worst(e.gradient) << " relative (worst " << c.worstGradientMmPerPixel
            << " mm/pixel)\n";
  return c;
}

// Nearly every eligible pixel agrees in every layer, but not all: castRay's margin is 1e-4 in
// barycentric coordinates, which on the cylinders' narrow facets is as little as 1e-4 pixel,
// while the rasteriser snaps vertices to 1/256 pixel, so a ray just outside the margin can still
// land on the neighbouring triangle (another triangle index and, across a facet edge, another
// plane and gradient). On llvmpipe the 14 of 1793 cylinder pixels that disagree all lie within
// 0.0012 pixel of an edge. The typical (median) errors are float rounding.
void expectAgreement(const FillComparison& c, double fraction) {
  EXPECT_GT(c.eligible, 1000);
  EXPECT_GE(c.agreeing, fraction * c.eligible) << "first disagreement: " << c.firstDisagreement;
  EXPECT_LT(median(c.errors.depth), 0.005);  // mm
  EXPECT_LT(median(c.errors.normal), 0.01);  // degrees
  EXPECT_LT(median(c.errors.length), 1e-4);
  EXPECT_LT(median(c.errors.facing), 1e-3);
  EXPECT_LT(median(c.errors.gradient), 0.005);  // relative
}

// A square of `size` mm about `centre` spanned by the unit vectors a and b, `cells` x `cells`
// quads of two triangles, with the constant normal a x b.
TriangleMesh plane(const glm::vec3& centre, const glm::vec3& a, const glm::vec3& b, float size,
                   int cells) {
  TriangleMesh m;
  const glm::vec3 n = glm::normalize(glm::cross(a, b));
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      const glm::vec3 p = centre + size * ((float(i) / float(cells) - 0.5f) * a +
                                           (float(j) / float(cells) - 0.5f) * b);
      m.pointsLps.emplace_back(p.x, p.y, p.z);
      m.normals.emplace_back(n.x, n.y, n.z);
    }
  }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return m;
}

Scene oneMesh(const std::string& name, TriangleMesh mesh) {
  Scene scene;
  scene.meshes.emplace_back();
  scene.meshes.back().name = name;
  scene.meshes.back().mesh = std::move(mesh);
  return scene;
}

}  // namespace

TEST(FillReference, TiltedPlaneHasTheDepthGradientOfItsPlane) {
  // Seen from anterior, the plane leans back by 60 degrees (its top further from the eye) and
  // turns by 25 degrees about S: depth grows up the image (d depth / d row < 0) and across it.
  const float tilt = glm::radians(60.0f), turn = glm::radians(25.0f);
  const glm::vec3 across(std::cos(turn), std::sin(turn), 0.0f);
  const glm::vec3 upwards(0.0f, std::sin(tilt), std::cos(tilt));
  const Scene scene = oneMesh("plane", plane({0, 0, 0}, across, upwards, 120.0f, 6));
  const auto [low, high] = scene.bounds();
  Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  camera.zoom(1.6f);
  const auto c = compareFill(scene, camera);
  expectAgreement(c, 0.99);
  EXPECT_GT(c.medianVerticalGradient, 1.0);  // mm/pixel: a flipped d depth / d row shows
}

TEST(FillReference, CoarseSphereHasInterpolatedUnitNormalsAndPerspectiveFacing) {
  // 30-degree facets: the interpolated vertex normals fall to |n| = 0.94 before normalisation.
  // Seen from close by (the sphere spans 21 degrees of the 30-degree view, so the perspective
  // facing differs from |n_z| by up to 0.18), front and back hemisphere (the back one's normals
  // point away from the eye and are stored so, not turned round).
  const Scene scene = oneMesh("sphere", sphere({10, -5, 20}, 40.0f, 12, 6));
  const auto [low, high] = scene.bounds();
  Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  camera.orbit(30.0f, 35.0f);
  camera.zoom(1.3f);
  expectAgreement(compareFill(scene, camera), 0.98);
}

TEST(FillReference, ConcentricCylindersMatchInEveryLayer) {
  // Up to four layers per pixel, two meshes, walls seen from inside and outside and at grazing
  // angles near the silhouettes.
  const Scene scene = concentricCylinders();
  const auto [low, high] = scene.bounds();
  Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  camera.orbit(25.0f, 30.0f);
  expectAgreement(compareFill(scene, camera), 0.98);
}
