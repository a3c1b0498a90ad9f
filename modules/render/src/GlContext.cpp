#include "flowlens/render/GlContext.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <mutex>
#include <string>
#include <vector>

#include "flowlens/core/NameTable.h"

namespace flowlens::render {
namespace {

// A use of the process's EGL surfaceless display, initialised while any context uses it:
// eglInitialize does not count its callers, and one eglTerminate ends every context on the
// display, so a renderer ending took the contexts of the others in the process with it.
class SurfacelessDisplay {
 public:
  SurfacelessDisplay() {
    std::lock_guard lock(mutex_);
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) throw RenderError("EGL lacks eglGetPlatformDisplayEXT");
    display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || (users_ == 0 && !eglInitialize(display_, &major, &minor)))
      throw RenderError("cannot initialise the EGL surfaceless display (Mesa's EGL needed)");
    ++users_;
  }
  ~SurfacelessDisplay() {
    std::lock_guard lock(mutex_);
    if (--users_ == 0) eglTerminate(display_);
  }
  SurfacelessDisplay(const SurfacelessDisplay&) = delete;
  SurfacelessDisplay& operator=(const SurfacelessDisplay&) = delete;
  EGLDisplay get() const { return display_; }

 private:
  static inline std::mutex mutex_;
  static inline int users_ = 0;
  EGLDisplay display_ = EGL_NO_DISPLAY;
};

class EglContext final : public GlContext {
 public:
  EglContext() : display_(surfaceless_.get()) {
    // The surfaceless platform offers pbuffer configurations; we render to an FBO anyway.
    const EGLint attributes[] = {EGL_RED_SIZE,
                                 8,
                                 EGL_GREEN_SIZE,
                                 8,
                                 EGL_BLUE_SIZE,
                                 8,
                                 EGL_ALPHA_SIZE,
                                 8,
                                 EGL_RENDERABLE_TYPE,
                                 EGL_OPENGL_BIT,
                                 EGL_SURFACE_TYPE,
                                 EGL_PBUFFER_BIT,
                                 EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, attributes, &config, 1, &count) || count < 1)
      throw RenderError("no RGBA8 OpenGL configuration on the EGL display");
    if (!eglBindAPI(EGL_OPENGL_API)) throw RenderError("EGL cannot bind the OpenGL API");
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        4,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        5,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttributes);
    if (context_ == EGL_NO_CONTEXT)
      throw RenderError("EGL cannot create an OpenGL 4.5 core context");
    makeCurrent();
  }
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }
  void makeCurrent() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw RenderError("eglMakeCurrent failed");
  }
  void* procAddress(const char* name) const override {
    return reinterpret_cast<void*>(eglGetProcAddress(name));
  }

 private:
  SurfacelessDisplay surfaceless_;  // first: the display outlives the context
  EGLDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
};

// OSMesa is opened when a context is asked for, not linked: the library pulls in LLVM, and
// loading it at start-up costs every command about 50 MB of memory, rendering or not.
struct OsMesaApi {
  decltype(&OSMesaCreateContextAttribs) createContextAttribs;
  decltype(&OSMesaDestroyContext) destroyContext;
  decltype(&OSMesaMakeCurrent) makeCurrent;
  decltype(&OSMesaGetProcAddress) getProcAddress;

  static const OsMesaApi& get() {
    static const OsMesaApi api = [] {
      void* library = ::dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
      if (!library) throw RenderError(std::string("OSMesa is not installed: ") + ::dlerror());
      auto symbol = [&](const char* name) {
        void* p = ::dlsym(library, name);
        if (!p) throw RenderError(std::string("libOSMesa.so.8 lacks ") + name);
        return p;
      };
      return OsMesaApi{
          reinterpret_cast<decltype(&OSMesaCreateContextAttribs)>(
              symbol("OSMesaCreateContextAttribs")),
          reinterpret_cast<decltype(&OSMesaDestroyContext)>(symbol("OSMesaDestroyContext")),
          reinterpret_cast<decltype(&OSMesaMakeCurrent)>(symbol("OSMesaMakeCurrent")),
          reinterpret_cast<decltype(&OSMesaGetProcAddress)>(symbol("OSMesaGetProcAddress"))};
    }();
    return api;
  }
};

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() : api_(OsMesaApi::get()) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              5,
                              0};
    context_ = api_.createContextAttribs(attributes, nullptr);
    if (!context_) throw RenderError("OSMesa cannot create an OpenGL 4.5 core context");
    makeCurrent();
  }
  ~OsMesaContext() override { api_.destroyContext(context_); }
  void makeCurrent() override {
    // OSMesa needs a colour buffer to become current; the renderer draws into its own FBO.
    if (!api_.makeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1))
      throw RenderError("OSMesaMakeCurrent failed");
  }
  void* procAddress(const char* name) const override {
    return reinterpret_cast<void*>(api_.getProcAddress(name));
  }

 private:
  const OsMesaApi& api_;
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_ = std::vector<unsigned char>(4);
};

class HostContext final : public GlContext {
 public:
  HostContext(std::function<void()> makeCurrent, std::function<void*(const char*)> procAddress)
      : makeCurrent_(std::move(makeCurrent)), procAddress_(std::move(procAddress)) {}
  void makeCurrent() override { makeCurrent_(); }
  void* procAddress(const char* name) const override { return procAddress_(name); }

 private:
  std::function<void()> makeCurrent_;
  std::function<void*(const char*)> procAddress_;
};

}  // namespace

namespace {
constexpr std::pair<ContextKind, const char*> kKindNames[] = {{ContextKind::EglSurfaceless, "egl"},
                                                              {ContextKind::OsMesa, "osmesa"}};
}  // namespace

std::vector<std::string> contextKindNames() { return nameListIn(kKindNames); }

ContextKind parseContextKind(const std::string& name) {
  if (const auto kind = parseIn(kKindNames, name)) return *kind;
  throw RenderError("unknown OpenGL context kind '" + name + "' (known: " + namesIn(kKindNames) +
                    ")");
}

std::unique_ptr<GlContext> createHeadlessContext(ContextKind kind) {
  if (kind == ContextKind::OsMesa) return std::make_unique<OsMesaContext>();
  return std::make_unique<EglContext>();
}

std::unique_ptr<GlContext> wrapHostContext(std::function<void()> makeCurrent,
                                           std::function<void*(const char*)> procAddress) {
  return std::make_unique<HostContext>(std::move(makeCurrent), std::move(procAddress));
}

}  // namespace flowlens::render
