// The GL context the engine draws in: EGL without a window (Mesa's surfaceless platform, or an
// EGL device such as an NVIDIA GPU), or a GLFW window where a display exists (window.cpp).
// 1.20 programs read gl_LightSource & co, so they get a compatibility profile; 4.50 programs a
// core profile.
#pragma once
#include <memory>
#include <string>

namespace engine {

enum class Profile { Compatibility, Core };

class Context {
 public:
  virtual ~Context() = default;
  // GL_RENDERER, for the log.
  virtual std::string renderer() const;
  // A window's frame is done: swap and poll; false when the window was closed.
  virtual bool present() { return true; }
};

// EGL 1.5, OpenGL 4.5 of `profile`, no surface (EGL_KHR_surfaceless_context): the engine draws
// into its own framebuffer objects. device -1: EGL_PLATFORM_SURFACELESS_MESA; N: the Nth
// device of eglQueryDevicesEXT. Null with *error when no such context can be made.
std::unique_ptr<Context> make_egl_context(Profile profile, int device, std::string* error);

// A GLFW window of width x height with an OpenGL 4.5 context of `profile`; null with *error
// without a display, or when the engine was built without GLFW.
std::unique_ptr<Context> make_window_context(Profile profile, int width, int height, std::string* error);

}  // namespace engine
