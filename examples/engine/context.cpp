#include "context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstdio>
#include <vector>

namespace engine {

std::string Context::renderer() const {
  const GLubyte* r = glGetString(GL_RENDERER);
  return r ? reinterpret_cast<const char*>(r) : "?";
}

namespace {

class EglContext : public Context {
 public:
  ~EglContext() override {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }

  bool create(Profile profile, int device, std::string* error) {
    // Extension functions come through eglGetProcAddress (EGL 1.5 has them by name, but
    // not every vendor exports them from libEGL).
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) return fail(error, "EGL has no eglGetPlatformDisplayEXT");
    if (device < 0) {
      display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    } else {
      auto query = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
      if (!query) return fail(error, "EGL has no eglQueryDevicesEXT (EGL_EXT_device_enumeration)");
      EGLint n = 0;
      if (!query(0, nullptr, &n) || n <= device)
        return fail(error, "EGL device " + std::to_string(device) + " asked for, " + std::to_string(n) + " found");
      std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(n));
      query(n, devices.data(), &n);
      display_ = get_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(device)], nullptr);
    }
    if (display_ == EGL_NO_DISPLAY) return fail(error, "no EGL display");
    if (!eglInitialize(display_, nullptr, nullptr)) {
      display_ = EGL_NO_DISPLAY;
      return fail(error, "eglInitialize failed");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) return fail(error, "EGL has no desktop OpenGL");
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              profile == Profile::Core ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                                       : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                              EGL_NONE};
    // No config and no surface: the engine renders into framebuffer objects only
    // (EGL_KHR_no_config_context, EGL_KHR_surfaceless_context; Mesa and NVIDIA have both).
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (context_ == EGL_NO_CONTEXT) return fail(error, "eglCreateContext (OpenGL 4.5) failed");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return fail(error, "eglMakeCurrent failed");
    return true;
  }

 private:
  static bool fail(std::string* error, const std::string& why) {
    *error = why + " (EGL error 0x" + hex(eglGetError()) + ")";
    return false;
  }
  static std::string hex(EGLint v) {
    char b[16];
    std::snprintf(b, sizeof b, "%04x", static_cast<unsigned>(v));
    return b;
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<Context> make_egl_context(Profile profile, int device, std::string* error) {
  auto c = std::make_unique<EglContext>();
  if (!c->create(profile, device, error)) return nullptr;
  return c;
}

#ifndef ENGINE_HAS_GLFW
std::unique_ptr<Context> make_window_context(Profile, int, int, std::string* error) {
  *error = "this engine was built without GLFW (install libglfw3-dev and configure again)";
  return nullptr;
}
#endif

}  // namespace engine
