// The renderer on headless contexts: both kinds give the same image, opaque shading covers
// exactly the analytic silhouette, views are oriented as named, and the illustration buffer
// holds every layer a CPU ray cast finds.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "RenderTestSupport.h"
#include "flowlens/render/Shapes.h"

using namespace flowlens;
using namespace flowlens::render;

namespace {

bool isBackground(const RgbaImage& image, int x, int y) {
  const auto* p = image.at(x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

Scene sphereScene(const Eigen::Vector3f& centre, float radius) {
  Scene s;
  s.meshes.push_back({"sphere", sphere(centre, radius, 128, 64), {0.8f, 0.3f, 0.2f}});
  return s;
}

}  // namespace

TEST(Renderer, EglAndOsMesaContextsGiveTheSameImage) {
  const Scene scene = sphereScene({10, -5, 3}, 30.0f);
  const auto [low, high] = scene.bounds();
  const Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  auto egl = createHeadlessContext(ContextKind::EglSurfaceless);
  Renderer eglRenderer(*egl);
  EXPECT_NE(eglRenderer.glDescription().find("4.5"), std::string::npos);
  const RgbaImage a = eglRenderer.renderOpaque(scene, camera, 96, 80, OpaqueStyle::Phong);
  auto osmesa = createHeadlessContext(ContextKind::OsMesa);
  Renderer osmesaRenderer(*osmesa);
  const RgbaImage b = osmesaRenderer.renderOpaque(scene, camera, 96, 80, OpaqueStyle::Phong);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  int worst = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    worst = std::max(worst, std::abs(a.pixels[i] - b.pixels[i]));
  EXPECT_LE(worst, 1);  // same llvmpipe rasteriser; 1 step of rounding allowed
  // A host-provided context (here an EGL one the "host" owns) renders the same.
  auto owned = createHeadlessContext(ContextKind::EglSurfaceless);
  GlContext* raw = owned.get();
  auto host = wrapHostContext([raw] { raw->makeCurrent(); },
                              [raw](const char* name) { return raw->procAddress(name); });
  Renderer hostRenderer(*host);
  const RgbaImage c = hostRenderer.renderOpaque(scene, camera, 96, 80, OpaqueStyle::Phong);
  EXPECT_EQ(c.pixels, a.pixels);
}

TEST(Renderer, ARendererKeepsWorkingWhenAnotherInTheProcessEnds) {
  // One EGL display serves the process: a context ending once terminated it under the others,
  // and a renderer's queries ran on whichever context another renderer had left current.
  const Scene scene = sphereScene({10, -5, 3}, 30.0f);
  const auto [low, high] = scene.bounds();
  const Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  auto kept = createHeadlessContext(ContextKind::EglSurfaceless);
  Renderer keptRenderer(*kept);
  const RgbaImage before = keptRenderer.renderOpaque(scene, camera, 64, 48, OpaqueStyle::Phong);
  const std::size_t blockBytes = keptRenderer.maxStorageBlockBytes();
  EXPECT_GT(blockBytes, 0u);
  {
    auto other = createHeadlessContext(ContextKind::EglSurfaceless);
    Renderer otherRenderer(*other);
    otherRenderer.renderOpaque(scene, camera, 32, 32, OpaqueStyle::Gooch);
  }
  EXPECT_EQ(keptRenderer.maxStorageBlockBytes(), blockBytes);
  EXPECT_EQ(keptRenderer.renderOpaque(scene, camera, 64, 48, OpaqueStyle::Phong).pixels,
            before.pixels);
}

TEST(Renderer, OpaqueSphereCoversItsAnalyticSilhouette) {
  const float radius = 30.0f;
  const Scene scene = sphereScene({0, 0, 0}, radius);
  const auto [low, high] = scene.bounds();
  const Camera camera = Camera::fit(ViewPreset::Left, low, high);
  const int size = 200;
  const RgbaImage image =
      test::sharedRenderer().renderOpaque(scene, camera, size, size, OpaqueStyle::Gooch);
  int covered = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) covered += !isBackground(image, x, y);
  // Perspective silhouette of a sphere: a disk of angular radius asin(R / d); in pixels its
  // radius is tan(asin(R / d)) / tan(fov / 2) * size / 2. The 128 x 64 tessellation is inscribed
  // (0.03 % smaller in area); the disk edge has about 2 pi r pixels of +-0.5: tolerance 1 %.
  const double angular = std::asin(radius / camera.distanceMm);
  const double r =
      std::tan(angular) / std::tan(glm::radians(0.5 * camera.fieldOfViewDeg)) * size / 2;
  EXPECT_NEAR(covered, M_PI * r * r, 0.01 * M_PI * r * r);
}

TEST(Renderer, GoochIsWarmTowardsItsLightAndCoolAwayAndPhongIsNot) {
  const Scene scene = sphereScene({0, 0, 0}, 30.0f);
  const auto [low, high] = scene.bounds();
  const Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  const RgbaImage gooch =
      test::sharedRenderer().renderOpaque(scene, camera, 120, 120, OpaqueStyle::Gooch);
  const RgbaImage phong =
      test::sharedRenderer().renderOpaque(scene, camera, 120, 120, OpaqueStyle::Phong);
  // Gooch's light is above and to the left: towards the upper-left silhouette the tone is warm,
  // towards the lower-right one it turns cool, so blue minus red grows by far along the
  // diagonal (by 0.55 of the cool-warm difference at the points used). Phong with a headlight
  // is symmetric about the image centre (pixels 44 and 75 are both 15.5 pixels from it).
  const auto insideAlongDiagonal = [&](int from, int step) {
    int i = from;
    while (isBackground(gooch, i, i)) i += step;
    return i + 2 * step;  // two pixels inside the silhouette
  };
  const int upperLeft = insideAlongDiagonal(0, 1), lowerRight = insideAlongDiagonal(119, -1);
  const auto* warm = gooch.at(upperLeft, upperLeft);
  const auto* cool = gooch.at(lowerRight, lowerRight);

  EXPECT_GT(warm[0], warm[2] + 150);
  EXPECT_GT(int(cool[2]) - int(cool[0]), int(warm[2]) - int(warm[0]) + 150);
  const auto* a = phong.at(44, 44);
  const auto* b = phong.at(75, 75);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 2);
}

TEST(Renderer, ViewPresetsShowThePatientAsNamed) {
  // A marker sphere on the patient's left (+L) of a central sphere.
  Scene scene = sphereScene({0, 0, 0}, 10.0f);
  scene.meshes.push_back({"left marker", sphere({40, 0, 0}, 6.0f), {0.1f, 0.8f, 0.1f}});
  scene.meshes.push_back({"anterior marker", sphere({0, -40, 0}, 6.0f), {0.1f, 0.1f, 0.8f}});
  const auto [low, high] = scene.bounds();
  const auto markerColumn = [&](ViewPreset view, int markerMesh) {
    Scene only = scene;
    only.meshes = {scene.meshes[static_cast<std::size_t>(markerMesh)]};
    const Camera camera = Camera::fit(view, low, high);  // fitted to the whole scene
    const RgbaImage image =
        test::sharedRenderer().renderOpaque(only, camera, 100, 100, OpaqueStyle::Phong);
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < 100; ++y) {
      for (int x = 0; x < 100; ++x) {
        if (!isBackground(image, x, y)) sum += x, ++n;
      }
    }
    return n ? sum / n : -1.0;
  };
  EXPECT_GT(markerColumn(ViewPreset::Anterior, 1), 60.0);  // facing the patient: left on the right
  EXPECT_LT(markerColumn(ViewPreset::Posterior, 1), 40.0);
  EXPECT_LT(markerColumn(ViewPreset::Left, 2), 40.0);  // from the left: anterior on the left
  EXPECT_GT(markerColumn(ViewPreset::Right, 2), 60.0);
  EXPECT_LT(markerColumn(ViewPreset::Superior, 1),
            40.0);  // from above, anterior up: left on the left
}

namespace {

// The illustration buffer's layers at every pixel against a CPU ray cast of the same scene.
void checkLayersAgainstRayCast(Renderer& renderer, int w, int h) {
  const Scene scene = concentricCylinders();
  const auto [low, high] = scene.bounds();
  const Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  const FragmentLayers layers = renderer.captureFragments(scene, camera, w, h);
  std::map<std::uint32_t, int> histogram;
  int compared = 0, ambiguous = 0, mismatched = 0;
  double worstDepth = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t p = std::size_t(y) * w + x;
      histogram[layers.count[p]]++;
      const auto hits = test::castRay(scene, camera, w, h, x, y);
      if (hits.ambiguous) {
        ++ambiguous;
        continue;
      }
      ++compared;
      if (hits.depthsMm.size() != layers.count[p]) {
        ++mismatched;
        continue;
      }
      for (std::size_t k = 0; k < hits.depthsMm.size(); ++k) {
        const Fragment& f = layers.fragments[layers.first[p] + k];
        worstDepth = std::max(worstDepth, double(std::abs(f.depthMm - hits.depthsMm[k])));
        if (k > 0) {
          EXPECT_LE(layers.fragments[layers.first[p] + k - 1].depthMm, f.depthMm);
        }
      }
    }
  }
  EXPECT_EQ(mismatched, 0);
  EXPECT_LT(ambiguous, compared / 50);  // rays through an edge or vertex are rare
  EXPECT_LT(worstDepth, 0.05);          // mm; float interpolation of depth over a 300 mm view
  // Seen from the side, rays through the walls (away from the open ends, where a ray can leave
  // through the opening) cross 2 (outer only) or 4 (both) walls.
  EXPECT_GT(histogram[4], 1000);
  EXPECT_GT(histogram[2], 500);
  for (int y = h / 2 - 10; y <= h / 2 + 10; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto n = layers.count[std::size_t(y) * w + x];
      EXPECT_TRUE(n == 0 || n == 2 || n == 4) << n << " layers at " << x << ", " << y;
    }
  }
}

}  // namespace

TEST(IllustrationBuffer, ConcentricCylindersHoldExactlyTheLayersARayCastFinds) {
  // Also at a pixel count that is not a multiple of 4: the buffers' sizes once were not a
  // multiple of their 4-byte elements, GL refused to clear them, and lists ran into garbage
  // (a pixel "with 65535 layers" at 677 x 421).
  checkLayersAgainstRayCast(test::sharedRenderer(), 120, 100);
  SCOPED_TRACE("121 x 99, the first frame of a new renderer");
  const auto context = createHeadlessContext(ContextKind::EglSurfaceless);
  Renderer fresh(*context);
  checkLayersAgainstRayCast(fresh, 121, 99);
}

TEST(IllustrationBuffer, OverflowRepeatsTheFillWithRoomForEveryFragment) {
  const Scene scene = concentricCylinders();
  const auto [low, high] = scene.bounds();
  const Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  const FragmentLayers ample = test::sharedRenderer().captureFragments(scene, camera, 64, 48);
  const FragmentLayers tight = test::sharedRenderer().captureFragments(scene, camera, 64, 48, 100);
  EXPECT_EQ(ample.fillPasses, 1);
  EXPECT_EQ(tight.fillPasses, 2);
  EXPECT_EQ(tight.capacityUsed, ample.fragments.size());
  EXPECT_EQ(tight.count, ample.count);
  for (std::size_t p = 0; p < ample.count.size(); ++p) {
    for (std::uint32_t k = 0; k < ample.count[p]; ++k) {
      EXPECT_EQ(tight.fragments[tight.first[p] + k].depthMm,
                ample.fragments[ample.first[p] + k].depthMm);
      EXPECT_EQ(tight.fragments[tight.first[p] + k].mesh, ample.fragments[ample.first[p] + k].mesh);
    }
  }
}

TEST(Camera, TheRayThroughASpheresPixelsPassesThroughIt) {
  // The rasteriser says where a sphere off the axis lands in a wide image; the ray through
  // the centre of its pixels must pass through the sphere's centre.
  const glm::vec3 centre(25.0f, 10.0f, -15.0f);
  const Scene scene = sphereScene({centre.x, centre.y, centre.z}, 4.0f);
  Camera camera = Camera::fit(ViewPreset::Anterior, {-40, -40, -40}, {40, 40, 40});
  camera.orbit(20.0f, 15.0f);
  const int width = 160, height = 100;
  const RgbaImage image =
      test::sharedRenderer().renderOpaque(scene, camera, width, height, OpaqueStyle::Phong);
  double sx = 0.0, sy = 0.0;
  int n = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (!isBackground(image, x, y)) sx += x + 0.5, sy += y + 0.5, ++n;
  ASSERT_GT(n, 10);
  const glm::vec3 ray = camera.rayThrough(static_cast<float>(sx / n), static_cast<float>(sy / n),
                                          static_cast<float>(width), static_cast<float>(height));
  EXPECT_NEAR(glm::length(ray), 1.0f, 1e-5f);
  const glm::vec3 toCentre = centre - camera.eyeLps();
  const float miss = glm::length(toCentre - glm::dot(toCentre, ray) * ray);
  EXPECT_LT(miss, 0.5f);  // mm; the sphere's radius is 4 mm
  // The image's centre looks at the target.
  EXPECT_LT(glm::length(camera.rayThrough(80, 50, 160, 100) + camera.eyeDirection), 1e-5f);
}
