// sk::gl::Context: one headless GL context (OSMesa or EGL), created by create_context().
// All rendering goes into framebuffer objects (gl/framebuffer.h); no window, no default
// framebuffer worth drawing to. Several contexts may live in one process: make_current()
// switches between them (per thread, as in GL itself).
#pragma once
#include <memory>
#include <set>
#include <string>
#include <string_view>

#include "gl/functions.h"

namespace sk::gl {

// Browser: WebGL in headless Chromium (tools/browser); it has no context in this process, so
// create_context refuses it and only run_gpu_jobs (tools/run/gpu_batch.h) draws with it.
enum class Backend { OSMesa, EGL, Browser };
enum class Profile { Compatibility, Core, ES };

struct ContextRequest {
  Backend backend = Backend::OSMesa;
  Profile profile = Profile::Compatibility;
  int major = 4, minor = 5;
  // EGL only: -1 = Mesa surfaceless platform (EGL_PLATFORM_SURFACELESS_MESA);
  // N >= 0 = EGL device N (eglQueryDevicesEXT + EGL_PLATFORM_DEVICE_EXT, e.g. an NVIDIA GPU).
  // Browser: major is the WebGL version (1 or 2), profile ES.
  int device = -1;
};

class Context {
 public:
  virtual ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Entry points of this context; valid only while it is current on the calling thread.
  const Functions& gl() const { return gl_; }
  // Makes this context current on the calling thread. False if the backend refused.
  virtual bool make_current() = 0;

  // Strings read once at creation (GL_RENDERER, GL_VERSION, GL_SHADING_LANGUAGE_VERSION).
  std::string renderer() const { return renderer_; }
  std::string version() const { return version_; }
  std::string glsl_version() const { return glsl_version_; }
  // Version actually obtained (parsed from GL_VERSION), e.g. 4 and 5; ES 3.2 gives 3 and 2.
  int major() const { return major_; }
  int minor() const { return minor_; }

  Backend backend() const { return request_.backend; }
  Profile profile() const { return request_.profile; }
  const ContextRequest& request() const { return request_; }
  bool has_extension(std::string_view name) const;
  const std::set<std::string, std::less<>>& extensions() const { return extensions_; }

 protected:
  explicit Context(const ContextRequest& request) : request_(request) {}
  // Called by a backend once the new context is current: loads the entry points, reads
  // the strings and extensions, checks the version obtained is at least the one asked for.
  bool init(GetProcFn get, std::string* error);
  // Backends call before_bind() first thing in make_current(): OSMesa and EGL share Mesa's
  // GL dispatch, so a context of the other backend current on this thread is released
  // first (else eglMakeCurrent of an already-current EGL context is a no-op that leaves
  // OSMesa's dispatch in place, and a later EGL unbind would cut OSMesa's). after_bind(ok)
  // records which context this thread now has.
  void before_bind();
  void after_bind(bool ok);
  // Unbinds this context from the calling thread.
  virtual void release_current() = 0;

 private:
  ContextRequest request_;
  Functions gl_;
  std::string renderer_, version_, glsl_version_;
  int major_ = 0, minor_ = 0;
  std::set<std::string, std::less<>> extensions_;
};

// Creates and makes current a context. On failure returns nullptr and sets *error to one
// line (library missing, display or context refused, version unavailable, ...); where the
// version was refused but the profile's lowest version is not, the line ends with what the
// driver offers ("; the driver (softpipe) offers at most \"3.3 (Core Profile) Mesa 22.3.6\"").
// Never throws or aborts.
std::unique_ptr<Context> create_context(const ContextRequest& request, std::string* error);

// Whether this process has ever made a context. Mesa's state then stays in the process: a
// child forked afterwards that makes a context of its own hangs, so GPU work that forks
// (run/gpu_batch, validate/mesa_check) checks this first.
bool process_has_context();

// "OSMesa OpenGL 4.5 compatibility", "EGL surfaceless OpenGL ES 3.0", "EGL device 1 ...".
std::string describe(const ContextRequest& request);
const char* backend_name(Backend b);   // "osmesa", "egl"
const char* profile_name(Profile p);   // "compatibility", "core", "es"

}  // namespace sk::gl
