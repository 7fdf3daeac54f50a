#include "render/render_job.h"

#include <fmt/format.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <thread>

#include "gl/program.h"

namespace sk {

namespace {

struct Header {
  volatile int started = -1;   // frame the child is drawing
  volatile int finished = -1;  // last frame whose image is in place
  volatile int status = static_cast<int>(RenderStatus::Failed);
  char message[8192];
  char renderer[256];
};

void copy_str(char* dst, std::size_t cap, const std::string& s) {
  std::size_t n = std::min(cap - 1, s.size());
  std::memcpy(dst, s.data(), n);
  dst[n] = '\0';
}

struct UniformInfo {
  GLenum type;
  GLint size;
};

// Active uniforms of a linked program: name (without a trailing "[0]") -> type.
std::map<std::string, UniformInfo> active_uniforms(const gl::Functions& g, GLuint p) {
  std::map<std::string, UniformInfo> out;
  GLint n = 0, maxlen = 0;
  g.GetProgramiv(p, GL_ACTIVE_UNIFORMS, &n);
  g.GetProgramiv(p, GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxlen);
  std::vector<char> buf(static_cast<std::size_t>(std::max(maxlen, 1)) + 1);
  for (GLint i = 0; i < n; ++i) {
    GLsizei len = 0;
    GLint size = 0;
    GLenum type = 0;
    g.GetActiveUniform(p, static_cast<GLuint>(i), static_cast<GLsizei>(buf.size()), &len, &size, &type, buf.data());
    std::string name(buf.data(), static_cast<std::size_t>(len));
    if (name.size() > 3 && name.compare(name.size() - 3, 3, "[0]") == 0 && size > 1) name.resize(name.size() - 3);
    out[name] = {type, size};
  }
  return out;
}

struct TypeShape {
  const char* name;
  int count;
  bool integer;
};

bool shape_of(GLenum t, TypeShape* s) {
  switch (t) {
    case GL_FLOAT: *s = {"float", 1, false}; return true;
    case GL_FLOAT_VEC2: *s = {"vec2", 2, false}; return true;
    case GL_FLOAT_VEC3: *s = {"vec3", 3, false}; return true;
    case GL_FLOAT_VEC4: *s = {"vec4", 4, false}; return true;
    case GL_FLOAT_MAT3: *s = {"mat3", 9, false}; return true;
    case GL_FLOAT_MAT4: *s = {"mat4", 16, false}; return true;
    case GL_INT: *s = {"int", 1, true}; return true;
    case GL_INT_VEC2: *s = {"ivec2", 2, true}; return true;
    case GL_BOOL: *s = {"bool", 1, true}; return true;
    case GL_BOOL_VEC2: *s = {"bvec2", 2, true}; return true;
    default: return false;
  }
}

// Resolves the frame's uniforms (and the defaults) into the state's typed maps.
// "roughness" also finds "sk_roughness" (the package's prefix may be left out).
bool resolve_uniforms(const std::map<std::string, UniformInfo>& active, const RenderFrame& f,
                      ShadingState& st, std::string* err) {
  std::map<std::string, bool> named;
  auto set = [&](const UniformArg& u, bool is_default) {
    std::string name = u.name;
    auto it = active.find(name);
    if (it == active.end() && name.rfind("sk_", 0) != 0) {
      it = active.find("sk_" + name);
      if (it != active.end()) name = "sk_" + name;
    }
    if (it == active.end()) {
      if (is_default) return true;
      std::string known;
      for (const auto& [k, v] : active)
        if (k.find('.') == std::string::npos && k.rfind("sk_LightSource", 0) != 0) known += (known.empty() ? "" : ", ") + k;
      *err = fmt::format("{}: the program has no active uniform '{}' (settable: {})", u.where, u.name,
                         known.empty() ? "none" : known);
      return false;
    }
    if (is_default && named.count(name)) return true;
    TypeShape s;
    if (!shape_of(it->second.type, &s)) {
      *err = fmt::format("{}: uniform '{}' has a type (GL 0x{:04x}) that --uniform cannot set", u.where, name, it->second.type);
      return false;
    }
    if (static_cast<int>(u.values.size()) != s.count) {
      *err = fmt::format("{}: uniform '{}' ({}) takes {} value{}, got {}", u.where, name, s.name, s.count,
                         s.count == 1 ? "" : "s", u.values.size());
      return false;
    }
    st.uniforms_f.erase(name);
    st.uniforms_i.erase(name);
    if (s.integer) {
      std::vector<int> v;
      for (double d : u.values) {
        if (d != std::floor(d) || std::fabs(d) > 1e9) {
          *err = fmt::format("{}: uniform '{}' ({}): {} is not an integer", u.where, name, s.name, d);
          return false;
        }
        v.push_back(static_cast<int>(d));
      }
      st.uniforms_i[name] = v;
    } else {
      st.uniforms_f[name] = std::vector<float>(u.values.begin(), u.values.end());
    }
    if (!is_default) named[name] = true;
    return true;
  };
  for (const auto& u : f.uniforms)
    if (!set(u, false)) return false;
  for (const auto& u : default_uniforms())
    if (!set(u, true)) return false;
  return true;
}

// The child's work (or the in-process run): every frame into `floats`.
void draw_frames(const RenderJob& job, Header* h, float* floats) {
  std::string err;
  auto ctx = gl::create_context(job.context, &err);
  if (!ctx) {
    h->status = static_cast<int>(RenderStatus::NoContext);
    copy_str(h->message, sizeof h->message, fmt::format("no GL context ({}): {}", gl::describe(job.context), err));
    return;
  }
  copy_str(h->renderer, sizeof h->renderer, ctx->renderer());
  const gl::Functions& g = ctx->gl();
  gl::BuildResult b = gl::build_program(g, {{GL_VERTEX_SHADER, job.vertex}, {GL_FRAGMENT_SHADER, job.fragment}}, true);
  if (!b.ok) {
    std::string log;
    for (const auto& l : b.compile_logs) log += l;
    copy_str(h->message, sizeof h->message, fmt::format("{} failed: {}{}", b.failure(), log, b.link_log));
    return;
  }
  auto active = active_uniforms(g, b.program);
  g.DeleteProgram(b.program);
  const std::size_t px = static_cast<std::size_t>(job.target.width) * job.target.height * 4;
  for (std::size_t i = 0; i < job.frames.size(); ++i) {
    h->started = static_cast<int>(i);
    ShadingState st = job.frames[i].state;
    if (!resolve_uniforms(active, job.frames[i], st, &err)) {
      h->status = static_cast<int>(RenderStatus::BadUniform);
      copy_str(h->message, sizeof h->message, err);
      return;
    }
    Image img;
    if (!render_with_program(*ctx, job.vertex, job.fragment, job.legacy_builtins, job.mesh, st, job.target, &img, &err)) {
      copy_str(h->message, sizeof h->message, err);
      return;
    }
    std::memcpy(floats + i * px, img.rgba.data(), px * sizeof(float));
    h->finished = static_cast<int>(i);
  }
  h->status = static_cast<int>(RenderStatus::Ok);
}

}  // namespace

const std::vector<UniformArg>& default_uniforms() {
  static const std::vector<UniformArg> d = {
      {"sk_roughness", {0.3}, "default"}, {"sk_F0", {-1.0}, "default"},       {"sk_nu", {100.0}, "default"},
      {"sk_nv", {100.0}, "default"},      {"sk_specular_model", {2.0}, "default"}};
  return d;
}

std::string describe_nan(const Image& img) {
  std::size_t count = 0, first = 0;
  for (std::size_t p = 0; p * 4 < img.rgba.size(); ++p) {
    bool nan = false;
    for (int c = 0; c < 4; ++c) nan = nan || std::isnan(img.rgba[p * 4 + c]);
    if (nan && count++ == 0) first = p;
  }
  if (!count) return "";
  int x = static_cast<int>(first % static_cast<std::size_t>(img.width));
  int y = img.height - 1 - static_cast<int>(first / static_cast<std::size_t>(img.width));
  return fmt::format("{} pixel{} NaN (first at x {}, y {} from the top-left)", count, count == 1 ? " is" : "s are", x, y);
}

RenderResult run_render(const RenderJob& job) {
  RenderResult r;
  const std::size_t px = static_cast<std::size_t>(job.target.width) * job.target.height * 4;
  const std::size_t bytes = sizeof(Header) + 64 + px * job.frames.size() * sizeof(float);
  void* base = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (base == MAP_FAILED) {
    r.message = "cannot allocate shared memory for the images";
    return r;
  }
  auto* h = new (base) Header();
  float* floats = reinterpret_cast<float*>(static_cast<char*>(base) + ((sizeof(Header) + 63) & ~std::size_t(63)));
  if (!job.isolate) {
    draw_frames(job, h, floats);
  } else {
    std::fflush(nullptr);
    pid_t pid = fork();
    if (pid < 0) {
      munmap(base, bytes);
      r.message = "fork failed";
      return r;
    }
    if (pid == 0) {
      draw_frames(job, h, floats);
      _exit(0);
    }
    int watched = -2, status = 0;
    auto since = std::chrono::steady_clock::now();
    while (true) {
      if (waitpid(pid, &status, WNOHANG) == pid) break;
      int cur = h->started;
      if (cur != watched) watched = cur, since = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count() > job.timeout_seconds) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        r.status = RenderStatus::TimedOut;
        r.message = fmt::format("frame {} of {}: no image after {:.0f} s (a shader that never terminates?); "
                                "the render was killed", std::max(cur, 0) + 1, job.frames.size(), job.timeout_seconds);
        munmap(base, bytes);
        return r;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (WIFSIGNALED(status) && h->status == static_cast<int>(RenderStatus::Failed) && !h->message[0])
      copy_str(h->message, sizeof h->message, fmt::format("the render process died (signal {})", WTERMSIG(status)));
  }
  r.status = static_cast<RenderStatus>(h->status);
  r.message = h->message;
  r.renderer = h->renderer;
  if (r.status == RenderStatus::Ok) {
    for (std::size_t i = 0; i < job.frames.size(); ++i) {
      Image img;
      img.width = job.target.width;
      img.height = job.target.height;
      img.rgba.assign(floats + i * px, floats + (i + 1) * px);
      r.images.push_back(std::move(img));
    }
  } else if (r.message.empty()) {
    r.message = "the render failed without a message";
  }
  munmap(base, bytes);
  return r;
}

}  // namespace sk
