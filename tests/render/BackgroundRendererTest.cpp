// The renderer on a thread of its own: its image is the one the calling thread's renderer
// draws, only the newest of the jobs given while it is busy runs, and it ends cleanly.

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <vector>

#include "RenderTestSupport.h"
#include "flowlens/render/BackgroundRenderer.h"
#include "flowlens/render/DisplayStyle.h"
#include "flowlens/render/Shapes.h"

using namespace flowlens;
using namespace flowlens::render;

namespace {

// Two nested spheres: smart transparency has layers to work on.
Scene nestedSpheres() {
  Scene s;
  s.meshes.push_back({"outer", sphere({0, 0, 0}, 30.0f, 64, 32), {0.8f, 0.3f, 0.2f}});
  s.meshes.push_back({"inner", sphere({4, 2, 0}, 12.0f, 48, 24), {0.2f, 0.5f, 0.9f}});
  return s;
}

}  // namespace

TEST(BackgroundRenderer, DrawsTheSmartFrameTheCallingThreadDraws) {
  const Scene scene = nestedSpheres();
  const auto [low, high] = scene.bounds();
  const Camera camera = Camera::fit(ViewPreset::Left, low, high);
  StyleParameters parameters;
  const RgbaImage here =
      renderInStyle(test::sharedRenderer(), scene, camera, 96, 80, DisplayStyle::Smart, parameters);
  std::promise<RgbaImage> drawn;
  std::thread::id jobThread;
  {
    BackgroundRenderer background([](const std::string& why) { FAIL() << why; });
    background.submit([&](Renderer& renderer) {
      jobThread = std::this_thread::get_id();
      drawn.set_value(
          renderInStyle(renderer, scene, camera, 96, 80, DisplayStyle::Smart, parameters));
    });
    auto result = drawn.get_future();
    ASSERT_EQ(result.wait_for(std::chrono::minutes(2)), std::future_status::ready);
    const RgbaImage there = result.get();
    EXPECT_EQ(there.pixels, here.pixels);
  }
  EXPECT_NE(jobThread, std::this_thread::get_id());
}

TEST(BackgroundRenderer, AJobNotYetStartedIsReplacedByTheNextOne) {
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::promise<void> firstStarted;
  std::promise<void> lastDone;
  std::vector<int> ran;  // written on the renderer's thread, read after lastDone
  {
    BackgroundRenderer background([](const std::string& why) { FAIL() << why; });
    background.submit([&](Renderer&) {
      ran.push_back(0);
      firstStarted.set_value();
      released.wait();
    });
    firstStarted.get_future().wait();  // the renderer is busy from here on
    for (int job = 1; job <= 5; ++job)
      background.submit([&, job](Renderer&) {
        ran.push_back(job);
        if (job == 5) lastDone.set_value();
      });
    release.set_value();
    ASSERT_EQ(lastDone.get_future().wait_for(std::chrono::minutes(1)), std::future_status::ready);
  }
  EXPECT_EQ(ran, (std::vector<int>{0, 5}));
}

TEST(BackgroundRenderer, EndingWhileAJobRunsWaitsForItAndDropsThePendingOne) {
  std::promise<void> started;
  bool finished = false, pendingRan = false;
  {
    BackgroundRenderer background([](const std::string& why) { FAIL() << why; });
    background.submit([&](Renderer&) {
      started.set_value();
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      finished = true;
    });
    started.get_future().wait();
    background.submit([&](Renderer&) { pendingRan = true; });
  }
  EXPECT_TRUE(finished);
  EXPECT_FALSE(pendingRan);
}
