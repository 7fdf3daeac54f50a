// EGL backend: Mesa surfaceless display (device -1) or EGL device N, a configless context
// (EGL_KHR_no_config_context) made current with no surface (EGL_KHR_surfaceless_context).
// Where either extension is missing it falls back to a pbuffer config / 1x1 pbuffer.
// Setting SHADEKIT_EGL_FORCE_CONFIG=1 forces that fallback (to test it).
#include <fmt/format.h>

#include <cstdlib>
#include <mutex>
#include <vector>

#include "gl/backends.h"
#include "gl/egl_api.h"

namespace sk::gl::detail {

namespace {

// Displays stay initialized for the life of the process: eglTerminate would end every
// other context on the same display (eglGetPlatformDisplay hands out one per platform), and
// it unloads Mesa's driver, whose leftovers then show up as LeakSanitizer reports.
std::mutex display_mutex;

void* egl_get_proc(const char* name) {
  std::string ignored;
  const EglApi* egl = egl_api(&ignored);
  return egl ? reinterpret_cast<void*>(egl->GetProcAddress(name)) : nullptr;
}

std::string last_error(const EglApi& egl) { return egl_error_name(egl.GetError()); }

// Finds the platform display for `device` (-1: surfaceless). Null with *why on failure.
EGLDisplay find_display(const EglApi& egl, int device, std::string* why) {
  const char* client = egl.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!egl.GetPlatformDisplayEXT || !egl_has_extension(client, "EGL_EXT_platform_base")) {
    *why = "EGL has no EGL_EXT_platform_base (eglGetPlatformDisplayEXT)";
    return EGL_NO_DISPLAY;
  }
  if (device < 0) {
    if (!egl_has_extension(client, "EGL_MESA_platform_surfaceless")) {
      *why = "EGL has no EGL_MESA_platform_surfaceless (try an EGL device >= 0)";
      return EGL_NO_DISPLAY;
    }
    EGLDisplay d = egl.GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                             nullptr);
    if (d == EGL_NO_DISPLAY) *why = "no surfaceless display (" + last_error(egl) + ")";
    return d;
  }
  if (!egl.QueryDevicesEXT || !egl_has_extension(client, "EGL_EXT_platform_device")) {
    *why = "EGL has no device enumeration (EGL_EXT_device_enumeration, EGL_EXT_platform_device)";
    return EGL_NO_DISPLAY;
  }
  EGLint count = 0;
  if (!egl.QueryDevicesEXT(0, nullptr, &count) || count <= 0) {
    *why = "eglQueryDevicesEXT found no devices (" + last_error(egl) + ")";
    return EGL_NO_DISPLAY;
  }
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
  egl.QueryDevicesEXT(count, devices.data(), &count);
  if (device >= count) {
    *why = fmt::format("EGL device {} does not exist ({} device{})", device, count,
                       count == 1 ? "" : "s");
    return EGL_NO_DISPLAY;
  }
  EGLDisplay d = egl.GetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT,
                                           devices[static_cast<size_t>(device)], nullptr);
  if (d == EGL_NO_DISPLAY) *why = "no display for the device (" + last_error(egl) + ")";
  return d;
}

std::vector<EGLint> context_attribs(const ContextRequest& r) {
  std::vector<EGLint> a = {EGL_CONTEXT_MAJOR_VERSION, r.major, EGL_CONTEXT_MINOR_VERSION, r.minor};
  if (r.profile != Profile::ES && r.major * 10 + r.minor >= 32) {
    a.push_back(EGL_CONTEXT_OPENGL_PROFILE_MASK);
    a.push_back(r.profile == Profile::Core ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                           : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT);
  }
  a.push_back(EGL_NONE);
  return a;
}

class EglContextImpl final : public Context {
 public:
  EglContextImpl(const ContextRequest& r, const EglApi* egl, EGLDisplay dpy)
      : Context(r), egl_(egl), dpy_(dpy) {}
  ~EglContextImpl() override {
    if (ctx_ != EGL_NO_CONTEXT) {
      if (egl_->GetCurrentContext() == ctx_)
        egl_->MakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      egl_->DestroyContext(dpy_, ctx_);
    }
    if (surface_ != EGL_NO_SURFACE) egl_->DestroySurface(dpy_, surface_);
  }
  bool make_current() override {
    before_bind();
    bool ok = egl_->MakeCurrent(dpy_, surface_, surface_, ctx_) == EGL_TRUE;
    after_bind(ok);
    return ok;
  }
  void release_current() override {
    if (egl_->GetCurrentContext() == ctx_)
      egl_->MakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  // Creates the context (and a pbuffer where needed); false with *why.
  bool create(std::string* why);
  bool finish_init(std::string* error) { return init(&egl_get_proc, error); }

 private:
  const EglApi* egl_;
  EGLDisplay dpy_;
  EGLContext ctx_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
};

bool EglContextImpl::create(std::string* why) {
  const ContextRequest& r = request();
  const bool es = r.profile == Profile::ES;
  if (!egl_->BindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API)) {
    *why = fmt::format("eglBindAPI({}) failed ({})", es ? "EGL_OPENGL_ES_API" : "EGL_OPENGL_API",
                       last_error(*egl_));
    return false;
  }
  const char* exts = egl_->QueryString(dpy_, EGL_EXTENSIONS);
  const char* force = std::getenv("SHADEKIT_EGL_FORCE_CONFIG");
  const bool forced = force && *force && *force != '0';
  const bool no_config = !forced && (egl_has_extension(exts, "EGL_KHR_no_config_context") ||
                                     egl_has_extension(exts, "EGL_MESA_configless_context"));
  const bool surfaceless = !forced && egl_has_extension(exts, "EGL_KHR_surfaceless_context");
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!no_config || !surfaceless) {
    EGLint renderable = !es ? EGL_OPENGL_BIT : r.major >= 3 ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_ES2_BIT;
    const EGLint want[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, renderable,
                           EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                           EGL_ALPHA_SIZE, 8, EGL_NONE};
    EGLint n = 0;
    if (!egl_->ChooseConfig(dpy_, want, &config, 1, &n) || n < 1) {
      *why = "no EGL_KHR_no_config_context and no pbuffer config (" + last_error(*egl_) + ")";
      return false;
    }
  }
  std::vector<EGLint> attribs = context_attribs(r);
  ctx_ = egl_->CreateContext(dpy_, config, EGL_NO_CONTEXT, attribs.data());
  if (ctx_ == EGL_NO_CONTEXT) {
    *why = "eglCreateContext failed (" + last_error(*egl_) + "): version/profile not available";
    return false;
  }
  if (!surfaceless) {
    const EGLint size[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    surface_ = egl_->CreatePbufferSurface(dpy_, config, size);
    if (surface_ == EGL_NO_SURFACE) {
      *why = "no EGL_KHR_surfaceless_context and eglCreatePbufferSurface failed (" +
             last_error(*egl_) + ")";
      return false;
    }
  }
  if (!make_current()) {
    *why = "eglMakeCurrent failed (" + last_error(*egl_) + ")";
    return false;
  }
  return true;
}

}  // namespace

std::unique_ptr<Context> create_egl_context(const ContextRequest& r, std::string* error) {
  if (r.profile == Profile::ES && (r.major < 2 || r.major > 3)) {
    *error = describe(r) + ": only OpenGL ES 2.x and 3.x contexts are supported";
    return nullptr;
  }
  std::string why;
  const EglApi* egl = egl_api(&why);
  if (!egl) {
    *error = describe(r) + ": " + why;
    return nullptr;
  }
  EGLDisplay dpy = find_display(*egl, r.device, &why);
  if (dpy == EGL_NO_DISPLAY) {
    *error = describe(r) + ": " + why;
    return nullptr;
  }
  {
    std::lock_guard<std::mutex> lock(display_mutex);
    EGLint maj = 0, min = 0;
    if (!egl->Initialize(dpy, &maj, &min)) {
      *error = describe(r) + ": eglInitialize failed (" + last_error(*egl) + ")";
      return nullptr;
    }
  }
  auto c = std::make_unique<EglContextImpl>(r, egl, dpy);
  if (!c->create(&why)) {
    *error = describe(r) + ": " + why;
    return nullptr;
  }
  if (!c->finish_init(error)) return nullptr;
  return c;
}

}  // namespace sk::gl::detail
