#pragma once
// OpenGL 4.5 core contexts the renderer can draw with: headless EGL (surfaceless Mesa platform,
// the default), headless OSMesa, or a context the host application owns (the Qt widget). The
// renderer always draws into its own framebuffer object, so the three behave the same.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "flowlens/core/Error.h"

namespace flowlens::render {

// A context could not be created or lacks what the renderer needs.
struct RenderError : Error {
  using Error::Error;
};

enum class ContextKind { EglSurfaceless, OsMesa };

// "egl" or "osmesa"; throws RenderError otherwise.
ContextKind parseContextKind(const std::string& name);
std::vector<std::string> contextKindNames();  // "egl", "osmesa"

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void makeCurrent() = 0;
  // The address of a GL function (nullptr when unknown), valid while this context exists.
  virtual void* procAddress(const char* name) const = 0;
};

// A new 4.5 core context of that kind, current on the calling thread. Throws RenderError naming
// what failed (no EGL device, no 4.5 core profile, ...).
std::unique_ptr<GlContext> createHeadlessContext(ContextKind kind = ContextKind::EglSurfaceless);

// A context owned by the host: `makeCurrent` and `procAddress` are the host's (for Qt:
// QOpenGLContext::makeCurrent and getProcAddress).
std::unique_ptr<GlContext> wrapHostContext(std::function<void()> makeCurrent,
                                           std::function<void*(const char*)> procAddress);

}  // namespace flowlens::render
