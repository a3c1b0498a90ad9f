#include "flowlens/render/BackgroundRenderer.h"

#include <memory>

namespace flowlens::render {

BackgroundRenderer::BackgroundRenderer(std::function<void(const std::string&)> unavailable,
                                       ContextKind kind)
    : thread_([this, kind, unavailable = std::move(unavailable)] { run(kind, unavailable); }) {}

BackgroundRenderer::~BackgroundRenderer() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    pending_.reset();
  }
  wake_.notify_one();
  thread_.join();
}

void BackgroundRenderer::submit(Job job) {
  {
    std::lock_guard lock(mutex_);
    if (failed_ || stopping_) return;
    pending_ = std::move(job);
  }
  wake_.notify_one();
}

void BackgroundRenderer::run(ContextKind kind,
                             const std::function<void(const std::string&)>& unavailable) {
  std::unique_ptr<GlContext> context;
  std::unique_ptr<Renderer> renderer;
  try {
    context = createHeadlessContext(kind);  // current on this thread from here on
    renderer = std::make_unique<Renderer>(*context);
  } catch (const std::exception& e) {
    {
      std::lock_guard lock(mutex_);
      failed_ = true;
      pending_.reset();
    }
    unavailable(e.what());
    return;
  }
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || pending_; });
      if (stopping_) break;
      job = std::move(*pending_);
      pending_.reset();
    }
    try {
      job(*renderer);
    } catch (const std::exception&) {
      // A job catches its own errors; one that escapes (no memory to hand the image back)
      // must not end the program: the caller keeps its stand-in.
    }
  }
  renderer.reset();  // while its context still exists
}

}  // namespace flowlens::render
