// The dense flow texture (LIC, thesis chapter 9): time per diffusion iteration per million
// fragments next to the smart-transparency solve on the same buffer, an animated texture
// carried over between frames, and the print stills, headless.
// Usage: lic_passes [egl|osmesa]
//   The scene: two open concentric cylinders around a sphere (the render tests' scene) with a
//   helical field.

#include <chrono>
#include <cstdio>

#include "BenchScene.h"
#include "WallClock.h"
#include "flowlens/render/Renderer.h"

using namespace flowlens;
using namespace flowlens::render;

using flowlens::bench::seconds;

namespace {

Scene helicalScene() {
  Scene s = bench::cylindersAroundSphere();
  for (auto& m : s.meshes)
    for (const auto& p : m.mesh.pointsLps)
      m.vectorsLps.push_back(glm::vec3(-p[1], p[0], 0.0f) / std::max(1.0f, std::hypot(p[0], p[1])) +
                             glm::vec3(0, 0, 0.6f));
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const ContextKind kind = argc > 1 ? parseContextKind(argv[1]) : ContextKind::EglSurfaceless;
  const Scene scene = helicalScene();
  auto context = createHeadlessContext(kind);
  Renderer renderer(*context);
  const auto [low, high] = scene.bounds();
  Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
  camera.orbit(30.0f, 20.0f);
  std::printf("%s; scene: two open cylinders and a sphere, helical field\n",
              renderer.glDescription().c_str());
  std::printf("%6s %10s %12s %14s %14s %14s\n", "size", "fragments", "lic ms/iter", "lic ms/iter/M",
              "smart ms/iter", "smart ms/it/M");
  for (int size : {256, 512, 1024}) {
    LicParameters lic;
    lic.iterations = 100;
    const auto l = renderer.renderLic(scene, camera, size, size, lic);
    TransparencyParameters smart;
    smart.iterations = 100;
    const auto t = renderer.renderTransparent(scene, camera, size, size, smart);
    const double million = double(l.fragmentCount) / 1e6;
    const double licMs = 1000.0 * l.times.solve / lic.iterations;
    const double smartMs = 1000.0 * t.times.solve / smart.iterations;
    std::printf("%6d %10zu %12.2f %14.2f %14.2f %14.2f\n", size, l.fragmentCount, licMs,
                licMs / million, smartMs, smartMs / million);
  }
  // Animation at 512 x 512: the camera still, the noise phase moving through the cycle, 20
  // iterations per frame carried over from the last. Three cycles of 20 frames, each timed: the
  // frame rate on this shared 2-core VM varies by a fifth from one to the next.
  LicParameters step;
  step.iterations = 20;
  renderer.renderLic(scene, camera, 512, 512, step);
  const int frames = 20, cycles = 3;
  PassTimes passes;
  double animated = 0.0;
  std::printf("animated 512 x 512, 20 iterations per frame carried over, frames/s per cycle:");
  for (int cycle = 0; cycle < cycles; ++cycle) {
    const double cycleSeconds = seconds([&] {
      for (int f = 0; f < frames; ++f) {
        step.noisePhase = float(f) / float(frames);
        const auto t =
            renderer.renderLic(scene, camera, 512, 512, step, glm::vec3(1.0f), false, true).times;
        passes.connect += t.connect;
        passes.solve += t.solve;
        passes.compose += t.compose;
      }
    });
    animated += cycleSeconds;
    std::printf(" %.1f", frames / cycleSeconds);
  }
  std::printf(" (goal 10)\n");
  const auto perFrameMs = [&](double total) { return 1000.0 * total / (frames * cycles); };
  std::printf("  per frame: noise %.1f ms, 20 iterations %.1f ms, compose %.1f ms, rest %.1f ms\n",
              perFrameMs(passes.connect), perFrameMs(passes.solve), perFrameMs(passes.compose),
              perFrameMs(animated - passes.connect - passes.solve - passes.compose));
  // A new view each frame: fill, sort, connect and the noise again, then 20 iterations.
  const double moving = seconds([&] {
    for (int f = 0; f < 5; ++f) {
      Camera c = camera;
      c.orbit(2.0f * float(f), 0.0f);
      renderer.renderLic(scene, c, 512, 512, step);
    }
  });
  std::printf("512 x 512 with the camera moving (a new buffer per frame): %.1f frames/s\n",
              5 / moving);
  for (auto [w, h, iterations] : {std::tuple{800, 600, 500}, std::tuple{1024, 1024, 1200}}) {
    LicParameters still;
    still.iterations = iterations;
    LicRendering r;
    const double s = seconds([&] { r = renderer.renderLic(scene, camera, w, h, still); });
    std::printf("still %d x %d, %d iterations: %.1f s (%zu fragments)%s\n", w, h, iterations, s,
                r.fragmentCount, w == 1024 ? " (goal: under 60 s)" : "");
  }
  std::printf(
      "thesis: 800 x 600 with 500 iterations and 1024 x 1024 with 1200 for print; Laramee et al.\n"
      "(image-space surface LIC, 2003 hardware): about 20 frames/s on 250,000 polygons\n");
  return 0;
}
