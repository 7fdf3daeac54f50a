// Backend-independent part of sk::gl::Context: string queries, extension list, version
// check, and the create_context() dispatcher.
#include "gl/context.h"

#include <atomic>

#include <fmt/format.h>

#include <cstdio>

#include "gl/backends.h"

namespace sk::gl {

namespace {

std::string gl_string(const Functions& f, GLenum name) {
  const GLubyte* s = f.GetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

// "4.5 (Compatibility Profile) Mesa 22.3.6" or "OpenGL ES 3.2 Mesa 22.3.6" -> 4,5 / 3,2.
bool parse_version(const std::string& v, int* major, int* minor) {
  size_t i = 0;
  while (i < v.size() && !(v[i] >= '0' && v[i] <= '9')) ++i;
  return std::sscanf(v.c_str() + i, "%d.%d", major, minor) == 2;
}

thread_local Context* t_current = nullptr;  // last context bound on this thread by us

}  // namespace

Context::~Context() {
  if (t_current == this) t_current = nullptr;
}

void Context::before_bind() {
  if (t_current && t_current != this && t_current->backend() != backend()) {
    t_current->release_current();
    t_current = nullptr;
  }
}

void Context::after_bind(bool ok) {
  if (ok) t_current = this;
}

bool Context::has_extension(std::string_view name) const {
  return extensions_.find(name) != extensions_.end();
}

bool Context::init(GetProcFn get, std::string* error) {
  std::string missing;
  if (!load(gl_, get, &missing)) {
    *error = fmt::format("{}: missing GL entry points: {}", describe(request_), missing);
    return false;
  }
  gl_.es = request_.profile == Profile::ES;
  gl_.core = request_.profile == Profile::Core;
  renderer_ = gl_string(gl_, GL_RENDERER);
  version_ = gl_string(gl_, GL_VERSION);
  glsl_version_ = gl_string(gl_, GL_SHADING_LANGUAGE_VERSION);
  if (!parse_version(version_, &major_, &minor_)) {
    *error = fmt::format("{}: unreadable GL_VERSION \"{}\"", describe(request_), version_);
    return false;
  }
  if (major_ * 100 + minor_ < request_.major * 100 + request_.minor) {
    *error = fmt::format("{}: got only version {}.{} (\"{}\")", describe(request_), major_,
                         minor_, version_);
    return false;
  }
  if (major_ >= 3) {
    GLint n = 0;
    gl_.GetIntegerv(GL_NUM_EXTENSIONS, &n);
    for (GLint i = 0; i < n; ++i) {
      if (const GLubyte* e = gl_.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)))
        extensions_.emplace(reinterpret_cast<const char*>(e));
    }
  } else {
    std::string all = gl_string(gl_, GL_EXTENSIONS);
    size_t pos = 0;
    while (pos < all.size()) {
      size_t end = all.find(' ', pos);
      if (end == std::string::npos) end = all.size();
      if (end > pos) extensions_.emplace(all.substr(pos, end - pos));
      pos = end + 1;
    }
  }
  while (gl_.GetError() != GL_NO_ERROR) {
  }
  return true;
}

const char* backend_name(Backend b) { return b == Backend::OSMesa ? "osmesa" : "egl"; }

const char* profile_name(Profile p) {
  switch (p) {
    case Profile::Compatibility: return "compatibility";
    case Profile::Core: return "core";
    case Profile::ES: return "es";
  }
  return "?";
}

std::string describe(const ContextRequest& r) {
  if (r.backend == Backend::Browser)
    return r.profile == Profile::ES ? (r.major == 1 || r.major == 2 ? fmt::format("Chromium WebGL {}", r.major)
                                                                   : std::string("Chromium (no WebGL for GLSL ES 3.10 and later)"))
                                    : fmt::format("Chromium (no WebGL for OpenGL {}.{} {})", r.major, r.minor,
                                                  profile_name(r.profile));
  std::string where = r.backend == Backend::OSMesa ? "OSMesa"
                      : r.device < 0               ? "EGL surfaceless"
                                                   : fmt::format("EGL device {}", r.device);
  if (r.profile == Profile::ES) return fmt::format("{} OpenGL ES {}.{}", where, r.major, r.minor);
  return fmt::format("{} OpenGL {}.{} {}", where, r.major, r.minor, profile_name(r.profile));
}

namespace {
std::atomic<bool> g_made_context{false};
}  // namespace

bool process_has_context() { return g_made_context.load(); }

std::unique_ptr<Context> create_context(const ContextRequest& request, std::string* error) {
  // Set before trying: a failed attempt may already have loaded and initialised the driver.
  g_made_context = true;
  std::string local;
  std::string* err = error ? error : &local;
  err->clear();
  if (request.backend == Backend::Browser) {
    *err = "the browser backend draws in Chromium's WebGL, not in a GL context of this process "
           "(only shadekit test and shadekit eval run on it)";
    return nullptr;
  }
  if (request.major < 1 || request.minor < 0) {
    *err = fmt::format("{}: invalid version", describe(request));
    return nullptr;
  }
  auto make = [](const ContextRequest& r, std::string* e) {
    return r.backend == Backend::OSMesa ? detail::create_osmesa_context(r, e) : detail::create_egl_context(r, e);
  };
  auto c = make(request, err);
  if (c) return c;
  // Refused: say what the driver does offer for this profile (its answer to the lowest
  // version), so a version it lacks reads as such ("softpipe offers 3.3 (Core Profile)").
  ContextRequest low = request;
  low.major = request.profile == Profile::Core ? 3 : 2;
  low.minor = request.profile == Profile::Core ? 2 : request.profile == Profile::ES ? 0 : 1;
  if (low.major * 100 + low.minor < request.major * 100 + request.minor) {
    std::string ignored;
    if (auto probe = make(low, &ignored))
      *err += fmt::format("; the driver ({}) offers at most \"{}\"", probe->renderer(), probe->version());
  }
  return nullptr;
}

}  // namespace sk::gl
