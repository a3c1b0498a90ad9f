#pragma once
// A renderer on a thread of its own, with a headless context made there, so that the slow
// styles (smart transparency, the flow texture: tenths of a second a frame on a 2-core CPU)
// never block the caller's thread: the workstation's GUI thread draws an opaque stand-in and
// shows the image when it arrives.
//
// Jobs run one at a time. Only the newest view matters, so a job not yet started is replaced by
// the next one given; the running one finishes.

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "flowlens/render/GlContext.h"
#include "flowlens/render/Renderer.h"

namespace flowlens::render {

class BackgroundRenderer {
 public:
  // Runs on the renderer's thread and hands its result back by itself (e.g. queued to the
  // GUI); it catches its own errors (a RenderError for too many layers, say). One that escapes
  // is dropped with its result.
  using Job = std::function<void(Renderer& renderer)>;
  // `unavailable` is called once, on the renderer's thread, with why, when no context or
  // renderer could be made there; jobs given after that are dropped.
  explicit BackgroundRenderer(std::function<void(const std::string& why)> unavailable,
                              ContextKind kind = ContextKind::EglSurfaceless);
  // Drops the pending job and waits for the running one.
  ~BackgroundRenderer();
  BackgroundRenderer(const BackgroundRenderer&) = delete;
  BackgroundRenderer& operator=(const BackgroundRenderer&) = delete;

  void submit(Job job);

 private:
  void run(ContextKind kind, const std::function<void(const std::string&)>& unavailable);

  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> pending_;
  bool stopping_ = false;
  bool failed_ = false;
  std::thread thread_;  // last: started once the members above exist
};

}  // namespace flowlens::render
