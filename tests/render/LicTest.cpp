// The dense flow texture (thesis chapter 9) against answers from outside the renderer: streak
// directions against analytic tangent fields projected by the test's own camera maths, the
// initial noise against the surface point it belongs to, the spot size in pixels under zoom,
// and the mass of the texture per connected surface.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <numbers>

#include "RenderTestSupport.h"
#include "flowlens/render/Shapes.h"

using namespace flowlens;
using namespace flowlens::render;

namespace {

constexpr int kSize = 256;
const glm::vec3 kBlack(0.0f);

using Field = std::function<glm::vec3(const glm::vec3&)>;

// A square in the plane S = 0 (normal +S), halfMm to each side of the origin, n x n vertices.
TriangleMesh plane(float halfMm, int n) {
  TriangleMesh m;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.pointsLps.emplace_back(-halfMm + 2 * halfMm * float(i) / float(n - 1),
                               -halfMm + 2 * halfMm * float(j) / float(n - 1), 0.0f);
      m.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const auto a = static_cast<std::uint32_t>(j * n + i), b = a + 1, c = a + n, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  return m;
}

// The anterior half of a cylinder about S (radius r, length l), from -80 to 80 degrees about
// the direction -P, normals outward: one layer seen from the front.
constexpr float kCylinderRadius = 60.0f, kCylinderLength = 160.0f, kHalfAngle = 80.0f;
TriangleMesh frontHalfCylinder(int around, int along) {
  TriangleMesh m;
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) {
      const float theta =
          glm::radians(-kHalfAngle + 2.0f * kHalfAngle * float(i) / float(around - 1));
      const float z = kCylinderLength * (float(j) / float(along - 1) - 0.5f);
      m.pointsLps.emplace_back(kCylinderRadius * std::sin(theta),
                               -kCylinderRadius * std::cos(theta), z);
      m.normals.emplace_back(std::sin(theta), -std::cos(theta), 0.0f);
    }
  for (int j = 0; j + 1 < along; ++j)
    for (int i = 0; i + 1 < around; ++i) {
      const auto a = static_cast<std::uint32_t>(j * around + i), b = a + 1, c = a + around,
                 d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  return m;
}

Scene withField(TriangleMesh mesh, const Field& field) {
  SceneMesh m{"surface", std::move(mesh), glm::vec3(1.0f)};
  for (const auto& p : m.mesh.pointsLps) m.vectorsLps.push_back(field({p[0], p[1], p[2]}));
  Scene s;
  s.meshes.push_back(std::move(m));
  return s;
}

// One layer, white on black, without the silhouette enhancement: the intensity is the texture.
LicParameters plainTexture(int iterations) {
  LicParameters p;
  p.iterations = iterations;
  p.silhouetteStrength = 0.0f;
  p.densityPerLayer = 0.0f;
  return p;
}

// The analytic surface under each pixel, found by the test: the point, and its unit normal.
struct SurfacePoint {
  bool hit = false;
  glm::vec3 lps{0.0f}, normal{0.0f};
};
using Surface = std::function<SurfacePoint(const glm::vec3& eye, const glm::vec3& ray)>;

SurfacePoint hitPlane(const glm::vec3& eye, const glm::vec3& ray, float halfMm) {
  if (std::abs(ray.z) < 1e-6f) return {};
  const float t = -eye.z / ray.z;
  const glm::vec3 p = eye + t * ray;
  if (t <= 0 || std::abs(p.x) > halfMm || std::abs(p.y) > halfMm) return {};
  return {true, p, {0, 0, 1}};
}

SurfacePoint hitFrontCylinder(const glm::vec3& eye, const glm::vec3& ray) {
  // |(e + t r)_LP| = R, the nearer root.
  const float a = ray.x * ray.x + ray.y * ray.y, b = 2 * (eye.x * ray.x + eye.y * ray.y),
              c = eye.x * eye.x + eye.y * eye.y - kCylinderRadius * kCylinderRadius;
  const float disc = b * b - 4 * a * c;
  if (disc < 0) return {};
  const float t = (-b - std::sqrt(disc)) / (2 * a);
  const glm::vec3 p = eye + t * ray;
  const float theta = std::atan2(p.x, -p.y);
  if (t <= 0 || std::abs(p.z) > kCylinderLength / 2 || std::abs(glm::degrees(theta)) > kHalfAngle)
    return {};
  return {true, p, glm::normalize(glm::vec3(p.x, p.y, 0))};
}

// Pixel coordinates (column, row down; centres at integers) of an LPS point.
glm::vec2 project(const glm::mat4& viewProjection, const glm::vec3& lps) {
  const glm::vec4 c = viewProjection * glm::vec4(lps, 1.0f);
  return {(c.x / c.w + 1.0f) * 0.5f * kSize - 0.5f, (1.0f - c.y / c.w) * 0.5f * kSize - 0.5f};
}

struct StreakCheck {
  double withinTenDegrees = 0;  // fraction of the checked pixels
  double alongOverAcross = 0;   // mean (grad I . u)^2 / mean (grad I . u_perp)^2
  std::size_t pixels = 0;
};

// The rendered intensity's structure tensor (Gaussian window, sigma 2.5 pixels) gives each
// pixel's streak orientation: across the dominant gradient. Checked where the window lies on
// the surface and the projected field is at least a tenth of its largest (not at the centre of
// a vortex or a saddle).
StreakCheck checkStreaks(const Scene& scene, const Camera& camera, const Surface& surface,
                         const Field& field, int iterations) {
  auto& renderer = test::sharedRenderer();
  const auto r = renderer.renderLic(scene, camera, kSize, kSize, plainTexture(iterations), kBlack);
  const glm::mat4 vp =
      camera.projection(1.0f, scene.radiusAround(camera.targetLps)) * camera.view();
  const auto at = [](int x, int y) { return std::size_t(y) * kSize + x; };
  std::vector<float> intensity(kSize * kSize);
  std::vector<glm::vec2> expected(kSize * kSize, glm::vec2(0.0f));
  std::vector<std::uint8_t> onSurface(kSize * kSize, 0);
  float largest = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      intensity[at(x, y)] = r.colour[at(x, y)].r;
      const glm::vec3 ray = camera.rayThrough(float(x) + 0.5f, float(y) + 0.5f, kSize, kSize);
      const SurfacePoint s = surface(camera.eyeLps(), ray);
      if (!s.hit) continue;
      onSurface[at(x, y)] = 1;
      glm::vec3 v = field(s.lps);
      v -= s.normal * glm::dot(s.normal, v);
      const glm::vec2 d = project(vp, s.lps + 1e-3f * v) - project(vp, s.lps);
      expected[at(x, y)] = d * 1000.0f;  // pixels per unit of the field
      largest = std::max(largest, glm::length(expected[at(x, y)]));
    }
  std::vector<glm::vec2> gradient(kSize * kSize, glm::vec2(0.0f));
  for (int y = 1; y + 1 < kSize; ++y)
    for (int x = 1; x + 1 < kSize; ++x)
      gradient[at(x, y)] = 0.5f * glm::vec2(intensity[at(x + 1, y)] - intensity[at(x - 1, y)],
                                            intensity[at(x, y + 1)] - intensity[at(x, y - 1)]);
  constexpr int kRadius = 8;
  constexpr float kSigma = 2.5f;
  StreakCheck out;
  double along = 0, across = 0;
  std::size_t within = 0;
  for (int y = kRadius + 1; y + kRadius + 1 < kSize; ++y)
    for (int x = kRadius + 1; x + kRadius + 1 < kSize; ++x) {
      const glm::vec2 e = expected[at(x, y)];
      if (glm::length(e) < 0.1f * largest) continue;
      bool inside = true;
      double j11 = 0, j12 = 0, j22 = 0;
      for (int dy = -kRadius; dy <= kRadius && inside; ++dy)
        for (int dx = -kRadius; dx <= kRadius; ++dx) {
          if (!onSurface[at(x + dx, y + dy)]) {
            inside = false;
            break;
          }
          const float w = std::exp(-float(dx * dx + dy * dy) / (2 * kSigma * kSigma));
          const glm::vec2 g = gradient[at(x + dx, y + dy)];
          j11 += w * g.x * g.x;
          j12 += w * g.x * g.y;
          j22 += w * g.y * g.y;
        }
      if (!inside) continue;
      const double gradientAngle = 0.5 * std::atan2(2 * j12, j11 - j22);
      const double streakAngle = gradientAngle + std::numbers::pi / 2;
      double difference = std::fmod(std::abs(streakAngle - std::atan2(e.y, e.x)), std::numbers::pi);
      difference = std::min(difference, std::numbers::pi - difference);
      within += difference < glm::radians(10.0);
      const glm::vec2 u = glm::normalize(e), g = gradient[at(x, y)];
      along += std::pow(glm::dot(g, u), 2);
      across += std::pow(glm::dot(g, glm::vec2(-u.y, u.x)), 2);
      ++out.pixels;
    }
  out.withinTenDegrees = out.pixels ? double(within) / double(out.pixels) : 0;
  out.alongOverAcross = across > 0 ? along / across : 1e9;
  return out;
}

void expectStreaksFollow(const char* name, const Scene& scene, const Camera& camera,
                         const Surface& surface, const Field& field) {
  const StreakCheck c = checkStreaks(scene, camera, surface, field, 200);
  EXPECT_GT(c.pixels, std::size_t(kSize * kSize / 8)) << name;
  EXPECT_GE(c.withinTenDegrees, 0.90) << name;
  EXPECT_LT(c.alongOverAcross, 0.1) << name;
  std::cout << "[ streaks ] " << name << ": " << c.pixels << " pixels, "
            << 100.0 * c.withinTenDegrees << " % within 10 degrees, along/across contrast "
            << c.alongOverAcross << "\n";
}

constexpr float kPlaneHalf = 100.0f;

Camera planeCamera() {
  Camera c =
      Camera::fit(ViewPreset::Superior, {-kPlaneHalf, -kPlaneHalf, 0}, {kPlaneHalf, kPlaneHalf, 0});
  c.orbit(0.0f, -25.0f);  // tilted, so the projection is not the identity
  c.zoom(1.3f);
  return c;
}

Camera cylinderCamera() {
  Camera c = Camera::fit(ViewPreset::Anterior, {-kCylinderRadius, -kCylinderRadius, -80},
                         {kCylinderRadius, 0, 80});
  c.zoom(1.2f);
  return c;
}

}  // namespace

TEST(Lic, StreaksFollowUniformRotationalAndSaddleFieldsOnAPlane) {
  const Surface surface = [](const glm::vec3& e, const glm::vec3& r) {
    return hitPlane(e, r, kPlaneHalf);
  };
  const std::map<std::string, Field> fields = {
      {"uniform", [](const glm::vec3&) { return glm::vec3(1.0f, 0.4f, 0.0f); }},
      {"rotational", [](const glm::vec3& p) { return glm::vec3(-p.y, p.x, 0.0f); }},
      {"saddle", [](const glm::vec3& p) { return glm::vec3(p.x, -p.y, 0.0f); }}};
  for (const auto& [name, field] : fields)
    expectStreaksFollow(("plane, " + name).c_str(), withField(plane(kPlaneHalf, 81), field),
                        planeCamera(), surface, field);
}

TEST(Lic, StreaksFollowAxialCircumferentialAndSaddleFieldsOnACylinder) {
  // In the surface's own coordinates (arc length s from the front line, height z): (0, 1),
  // (1, 0) and (s, -z); the fields carry a normal part too, which the projection removes.
  const auto around = [](const glm::vec3& p) { return glm::normalize(glm::vec3(-p.y, p.x, 0)); };
  const std::map<std::string, Field> fields = {
      {"axial",
       [](const glm::vec3& p) {
         return glm::vec3(0, 0, 1) + 0.5f * glm::vec3(p.x, p.y, 0) / kCylinderRadius;
       }},
      {"circumferential",
       [=](const glm::vec3& p) { return around(p) + glm::vec3(p.x, p.y, 0) / kCylinderRadius; }},
      {"saddle", [=](const glm::vec3& p) {
         const float s = kCylinderRadius * std::atan2(p.x, -p.y);
         return s * -around(p) - p.z * glm::vec3(0, 0, 1);
       }}};
  for (const auto& [name, field] : fields)
    expectStreaksFollow(("cylinder, " + name).c_str(), withField(frontHalfCylinder(97, 65), field),
                        cylinderCamera(), hitFrontCylinder, field);
}

namespace {

// The initial noise per pixel (iterations 0), NaN off the surface: the nearest layer's.
std::vector<float> noiseImage(const Scene& scene, const Camera& camera, float spotSize) {
  LicParameters p = plainTexture(0);
  p.spotSizePixels = spotSize;
  const auto r = test::sharedRenderer().renderLic(scene, camera, kSize, kSize, p, kBlack, true);
  std::vector<float> out(kSize * kSize, std::nanf(""));
  for (std::size_t i = 0; i < out.size(); ++i)
    if (r.layers.count[i] > 0) out[i] = r.fragments.initialNoise[r.layers.first[i]];
  return out;
}

double correlation(const std::vector<std::pair<float, float>>& pairs) {
  double ma = 0, mb = 0;
  for (auto [a, b] : pairs) ma += a, mb += b;
  ma /= double(pairs.size());
  mb /= double(pairs.size());
  double ab = 0, aa = 0, bb = 0;
  for (auto [a, b] : pairs) {
    ab += (a - ma) * (b - mb);
    aa += (a - ma) * (a - ma);
    bb += (b - mb) * (b - mb);
  }
  return ab / std::sqrt(aa * bb);
}

// The spots' diameter in pixels, pi times the correlation length sqrt(variance / mean squared
// gradient) of the noise (for a wave of wavelength 2 d, whose spots are d wide, that length is
// d / pi), on the inner half of the image.
double spotSizeOf(const std::vector<float>& n) {
  double sum = 0, sumSquares = 0, gradient = 0;
  std::size_t count = 0;
  for (int y = kSize / 4; y < 3 * kSize / 4; ++y)
    for (int x = kSize / 4; x < 3 * kSize / 4; ++x) {
      const float v = n[y * kSize + x], gx = 0.5f * (n[y * kSize + x + 1] - n[y * kSize + x - 1]),
                  gy = 0.5f * (n[(y + 1) * kSize + x] - n[(y - 1) * kSize + x]);
      if (std::isnan(v + gx + gy)) continue;
      sum += v;
      sumSquares += v * v;
      gradient += gx * gx + gy * gy;
      ++count;
    }
  const double variance = sumSquares / double(count) - std::pow(sum / double(count), 2);
  return std::numbers::pi * std::sqrt(variance / (gradient / double(count)));
}

}  // namespace

TEST(Lic, TheInitialNoiseSticksToTheSurfaceWhenTheCameraTurnsOneDegree) {
  const Scene scene =
      withField(plane(kPlaneHalf, 41), [](const glm::vec3&) { return glm::vec3(0); });
  const Camera a = planeCamera();
  Camera b = a;
  b.orbit(1.0f, 0.0f);
  const auto na = noiseImage(scene, a, 4.0f), nb = noiseImage(scene, b, 4.0f);
  const glm::mat4 vpB = b.projection(1.0f, scene.radiusAround(b.targetLps)) * b.view();
  // The control: a match three pixels off, which a noise that slid along the surface would give.
  std::vector<std::pair<float, float>> reprojected, threePixelsOff;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (std::isnan(na[y * kSize + x])) continue;
      const SurfacePoint s = hitPlane(
          a.eyeLps(), a.rayThrough(float(x) + 0.5f, float(y) + 0.5f, kSize, kSize), kPlaneHalf);
      if (!s.hit) continue;
      // B's noise at the same surface point, bilinear between its pixel centres.
      const glm::vec2 q = project(vpB, s.lps);
      const int qx = int(std::floor(q.x)), qy = int(std::floor(q.y));
      if (qx < 0 || qy < 0 || qx + 1 >= kSize || qy + 1 >= kSize) continue;
      const float fx = q.x - float(qx), fy = q.y - float(qy);
      const float v =
          (1 - fx) * (1 - fy) * nb[qy * kSize + qx] + fx * (1 - fy) * nb[qy * kSize + qx + 1] +
          (1 - fx) * fy * nb[(qy + 1) * kSize + qx] + fx * fy * nb[(qy + 1) * kSize + qx + 1];
      if (std::isnan(v) || qx + 4 >= kSize || std::isnan(nb[qy * kSize + qx + 3])) continue;
      reprojected.emplace_back(na[y * kSize + x], v);
      threePixelsOff.emplace_back(na[y * kSize + x], nb[qy * kSize + qx + 3]);
    }
  ASSERT_GT(reprojected.size(), std::size_t(kSize * kSize / 4));
  const double stuck = correlation(reprojected), off = correlation(threePixelsOff);
  std::cout << "[ noise ] correlation after a 1 degree turn: at the same surface point " << stuck
            << ", three pixels off " << off << "\n";
  EXPECT_GT(stuck, 0.9);
  EXPECT_LT(off, 0.5);
}

TEST(Lic, SpotsKeepTheirSizeInPixelsWhenZooming) {
  const Scene scene =
      withField(plane(kPlaneHalf, 41), [](const glm::vec3&) { return glm::vec3(0); });
  std::vector<double> sizes;
  for (float zoom : {1.3f, 1.8f, 2.5f, 3.5f}) {
    Camera c = Camera::fit(ViewPreset::Superior, {-kPlaneHalf, -kPlaneHalf, 0},
                           {kPlaneHalf, kPlaneHalf, 0});
    c.zoom(zoom);
    sizes.push_back(spotSizeOf(noiseImage(scene, c, 4.0f)));
    std::cout << "[ noise ] zoom " << zoom << ": spots " << sizes.back() << " pixels\n";
  }
  EXPECT_LE(*std::max_element(sizes.begin(), sizes.end()),
            1.5 * *std::min_element(sizes.begin(), sizes.end()));
  // And they are the size asked for, within the same factor.
  for (float spot : {4.0f, 8.0f, 16.0f}) {
    Camera c = Camera::fit(ViewPreset::Superior, {-kPlaneHalf, -kPlaneHalf, 0},
                           {kPlaneHalf, kPlaneHalf, 0});
    c.zoom(1.8f);
    const double measured = spotSizeOf(noiseImage(scene, c, spot));
    std::cout << "[ noise ] spots of " << spot << " pixels asked: " << measured << " measured\n";
    EXPECT_GT(measured, spot / 1.5);
    EXPECT_LT(measured, spot * 1.5);
  }
}

TEST(Lic, EachSurfaceKeepsItsMassOfTextureOver500Iterations) {
  // Two nested cylinders seen at an angle (silhouettes, rims, two and four layers), a helical
  // field; the noise lowered (Eq. 38) so that each surface's mass is clearly not zero.
  Scene scene = concentricCylinders();
  for (auto& m : scene.meshes)
    for (const auto& p : m.mesh.pointsLps)
      m.vectorsLps.push_back(glm::vec3(-p[1], p[0], 0.0f) / std::hypot(p[0], p[1]) +
                             glm::vec3(0, 0, 0.7f));
  const auto [low, high] = scene.bounds();
  Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  camera.orbit(20.0f, 25.0f);
  LicParameters p;
  p.iterations = 500;
  p.densityOffset = 0.3f;
  const auto r = test::sharedRenderer().renderLic(scene, camera, 160, 120, p, kBlack, true);
  std::map<std::uint32_t, std::pair<double, double>> mass;  // component: (rho0, rho)
  for (std::size_t i = 0; i < r.fragmentCount; ++i) {
    auto& m = mass[r.layers.fragments[i].component];
    m.first += r.fragments.initialNoise[i];
    m.second += r.fragments.rho[i];
  }
  ASSERT_EQ(mass.size(), 2u);
  for (const auto& [component, m] : mass) {
    std::cout << "[ mass ] component " << component << ": " << m.first << " before, " << m.second
              << " after 500 iterations\n";
    EXPECT_GT(std::abs(m.first), 10.0);
    EXPECT_LE(std::abs(m.second - m.first), 0.01 * std::abs(m.first)) << "component " << component;
  }
  // The texture did move: rho is no longer the noise.
  double changed = 0;
  for (std::size_t i = 0; i < r.fragmentCount; ++i)
    changed += std::abs(r.fragments.rho[i] - r.fragments.initialNoise[i]);
  EXPECT_GT(changed / double(r.fragmentCount), 0.05);
}

TEST(Lic, AContinuedFrameRefinesTheSameTextureAndANewCameraStartsAgain) {
  const Field rotational = [](const glm::vec3& p) { return glm::vec3(-p.y, p.x, 0.0f); };
  const Scene scene = withField(plane(kPlaneHalf, 41), rotational);
  auto& renderer = test::sharedRenderer();
  const Camera camera = planeCamera();
  const auto once = renderer.renderLic(scene, camera, 128, 128, plainTexture(100), kBlack);
  const auto first = renderer.renderLic(scene, camera, 128, 128, plainTexture(50), kBlack);
  const auto second =
      renderer.renderLic(scene, camera, 128, 128, plainTexture(50), kBlack, false, true);
  EXPECT_FALSE(first.continued);
  EXPECT_TRUE(second.continued);
  EXPECT_EQ(second.iterationsDone, 100);
  double largest = 0;
  for (std::size_t i = 0; i < once.colour.size(); ++i)
    largest = std::max(largest, double(glm::length(once.colour[i] - second.colour[i])));
  EXPECT_LT(largest, 1e-3);  // 50 + 50 steps are 100 steps
  // New vectors on the same surface (the next frame's velocity): the texture carries on, and
  // its count of steps starts again for the new field.
  const Field uniform = [](const glm::vec3&) { return glm::vec3(1.0f, 0.0f, 0.0f); };
  const auto nextField = renderer.renderLic(withField(plane(kPlaneHalf, 41), uniform), camera, 128,
                                            128, plainTexture(20), kBlack, false, true);
  EXPECT_TRUE(nextField.continued);
  EXPECT_EQ(nextField.iterationsDone, 20);
  Camera turned = camera;
  turned.orbit(5.0f, 0.0f);
  const auto restarted =
      renderer.renderLic(scene, turned, 128, 128, plainTexture(50), kBlack, false, true);
  EXPECT_FALSE(restarted.continued);
  EXPECT_EQ(restarted.iterationsDone, 50);
}

TEST(Lic, AContinuedFrameSamplesTheNoiseAgainForANewSpotSizeOrPhase) {
  // Carrying on keeps where each fragment samples the noise while the spot size and the density
  // stay; a new spot size must place it again, a new phase sample it again.
  const Field uniform = [](const glm::vec3&) { return glm::vec3(1.0f, 0.0f, 0.0f); };
  const Scene scene = withField(plane(kPlaneHalf, 41), uniform);
  auto& renderer = test::sharedRenderer();
  const Camera camera = planeCamera();
  auto texture = [](float spot, float phase) {
    LicParameters p = plainTexture(5);
    p.spotSizePixels = spot;
    p.noisePhase = phase;
    return p;
  };
  // The initial noise per pixel (one layer here; the buffer's fragment order varies per frame).
  const auto perPixel = [](const LicRendering& r) {
    std::vector<float> noise(r.layers.first.size(), 0.0f);
    for (std::size_t p = 0; p < noise.size(); ++p)
      if (r.layers.count[p] > 0) noise[p] = r.fragments.initialNoise[r.layers.first[p]];
    return noise;
  };
  const auto fresh = [&](float spot, float phase) {
    return perPixel(renderer.renderLic(scene, camera, 96, 96, texture(spot, phase), kBlack, true));
  };
  const auto bigSpots = fresh(8.0f, 0.25f), smallSpotsLater = fresh(3.0f, 0.5f);
  renderer.renderLic(scene, camera, 96, 96, texture(8.0f, 0.25f), kBlack);
  const auto continued =
      renderer.renderLic(scene, camera, 96, 96, texture(3.0f, 0.5f), kBlack, true, true);
  ASSERT_TRUE(continued.continued);
  const auto continuedNoise = perPixel(continued);
  double largest = 0.0, fromTheOldSpots = 0.0;
  for (std::size_t p = 0; p < smallSpotsLater.size(); ++p) {
    largest = std::max(largest, double(std::abs(continuedNoise[p] - smallSpotsLater[p])));
    fromTheOldSpots = std::max(fromTheOldSpots, double(std::abs(bigSpots[p] - smallSpotsLater[p])));
  }
  EXPECT_LT(largest, 1e-6);
  EXPECT_GT(fromTheOldSpots, 0.5);  // the two noises differ: the check above can fail
}

TEST(Lic, RejectsParametersOutOfRangeAndVectorsThatDoNotMatchThePoints) {
  LicParameters p;
  p.timeStep = 1.5f;
  EXPECT_THROW(checkLicParameters(p), RenderError);
  // The ends of the ranges the command line offers (one definition, Lic.h) pass, and just
  // beyond them the library refuses too, naming the range.
  for (float contrast : {kContrastRange.low, kContrastRange.high}) {
    p = LicParameters{};
    p.contrast = contrast;
    EXPECT_NO_THROW(checkLicParameters(p)) << contrast;
  }
  p.contrast = 0.05f;
  try {
    checkLicParameters(p);
    FAIL() << "expected a RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("contrast r must be 0.1 to 20"), std::string::npos)
        << e.what();
  }
  p = LicParameters{};
  p.spotSizePixels = kSpotSizePixelsRange.high + 1.0f;
  EXPECT_THROW(checkLicParameters(p), RenderError);
  Scene scene = withField(plane(10, 5), [](const glm::vec3&) { return glm::vec3(1, 0, 0); });
  scene.meshes[0].vectorsLps.pop_back();
  const Camera camera = Camera::fit(ViewPreset::Superior, {-10, -10, 0}, {10, 10, 0});
  try {
    test::sharedRenderer().renderLic(scene, camera, 32, 32, LicParameters{});
    FAIL() << "expected a RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("'surface' has 24 vectors for 25 points"),
              std::string::npos)
        << e.what();
  }
}
