// Illustration buffer and smart transparency: time per pass against image size and fragment
// count, next to plain constant-alpha blending and opaque rendering of the same scene, headless.
// Usage: render_passes [egl|osmesa] [case-directory]
//   Without a case directory the scene is two open concentric cylinders around a sphere (the
//   test scene); with one, its vessel surface and the lambda2 vortices of its frame 4.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "BenchScene.h"
#include "WallClock.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/VtpFile.h"
#include "flowlens/render/Renderer.h"

using namespace flowlens;
using namespace flowlens::render;

using flowlens::bench::seconds;

namespace {

Scene caseScene(const std::filesystem::path& dir) {
  Scene s;
  s.meshes.push_back(
      {"vessel", io::readVtp(dir / "vessel_surface.vtp").mesh, {0.62f, 0.72f, 0.86f}});
  const auto entries = io::readPvd(dir / "vortices_lambda2.pvd");
  s.meshes.push_back(
      {"vortices", io::readVtp(dir / entries.at(4).relativeFile).mesh, {0.9f, 0.3f, 0.15f}});
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const ContextKind kind = argc > 1 ? parseContextKind(argv[1]) : ContextKind::EglSurfaceless;
  const Scene scene = argc > 2 ? caseScene(argv[2]) : bench::cylindersAroundSphere();
  auto context = createHeadlessContext(kind);
  Renderer renderer(*context);
  std::printf("%s; scene: %s\n", renderer.glDescription().c_str(),
              argc > 2 ? argv[2] : "two open cylinders and a sphere");
  std::printf(
      "times in ms per frame, mean over 5 views (orbit 0..288 degrees); smart: 20 iterations\n");
  std::printf("%6s %10s %7s %7s %7s %8s %7s %8s %8s %8s %9s %8s\n", "size", "fragments", "clear",
              "fill", "sort", "connect", "solve", "compose", "smart", "fps", "blended", "opaque");
  const auto [low, high] = scene.bounds();
  for (int size : {256, 512, 1024}) {
    PassTimes sum;
    double smart = 0, blended = 0, opaque = 0;
    std::size_t fragments = 0;
    const int views = 5;
    for (int v = 0; v < views; ++v) {
      Camera camera = Camera::fit(ViewPreset::Anterior, low, high);
      camera.orbit(72.0f * float(v), 20.0f);
      TransparentRendering r;
      smart += seconds([&] {
        r = renderer.renderTransparent(scene, camera, size, size, TransparencyParameters{},
                                       glm::vec3(1.0f));
      });
      fragments += r.fragmentCount;
      sum.clear += r.times.clear, sum.fill += r.times.fill, sum.sort += r.times.sort;
      sum.connect += r.times.connect, sum.solve += r.times.solve, sum.compose += r.times.compose;
      blended += seconds([&] { renderer.renderAlphaBlended(scene, camera, size, size, 0.4f); });
      opaque +=
          seconds([&] { renderer.renderOpaque(scene, camera, size, size, OpaqueStyle::Phong); });
    }
    const double ms = 1000.0 / views;
    std::printf("%6d %10zu %7.1f %7.1f %7.1f %8.1f %7.1f %8.1f %8.1f %8.2f %9.1f %8.1f\n", size,
                fragments / views, sum.clear * ms, sum.fill * ms, sum.sort * ms, sum.connect * ms,
                sum.solve * ms, sum.compose * ms, smart * ms, views / smart, blended * ms,
                opaque * ms);
  }
  std::printf(
      "smart: the whole frame (mesh upload, all passes, colour read-back); buffers are\n"
      "reused between frames, so the first of the 5 views pays the allocation;\n"
      "the thesis: 512 x 512, 20 iterations, about 15 frames/s on a GTX 470 (2010)\n");
  return 0;
}
