// One process's contexts (one per API profile, reused across files), the [require] checks
// against them, and run_shader_test_here.
#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>

#include "gl/dynlib.h"
#include "piglit/runner_internal.h"

namespace sk::piglit {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "PASS";
    case Verdict::Fail: return "FAIL";
    case Verdict::Skip: return "SKIP";
  }
  return "?";
}

namespace detail {

void* get_proc(gl::Backend backend, const char* name) {
  std::string err;
  using GetProc = void* (*)(const char*);
  void* lib = backend == gl::Backend::OSMesa
                  ? gl::detail::open_library({"libOSMesa.so.8", "libOSMesa.so"}, &err)
                  : gl::detail::open_library({"libEGL.so.1", "libEGL.so"}, &err);
  if (!lib) return nullptr;
  auto get = reinterpret_cast<GetProc>(gl::detail::find_symbol(
      lib, backend == gl::Backend::OSMesa ? "OSMesaGetProcAddress" : "eglGetProcAddress"));
  return get ? get(name) : nullptr;
}

}  // namespace detail

namespace {

// Contexts of this process. A forked child must not touch its parent's contexts (their
// driver threads do not exist there): they are dropped (leaked) when the pid changes.
class ContextPool {
 public:
  gl::Context* get(Api api, const PiglitOptions& o, std::string* error) {
    if (pid_ != getpid()) {
      for (auto& [k, c] : contexts_) (void)c.release();
      contexts_.clear();
      errors_.clear();
      pid_ = getpid();
    }
    int key = static_cast<int>(api);
    auto it = contexts_.find(key);
    if (it == contexts_.end()) {
      auto e = errors_.find(key);
      if (e != errors_.end()) {
        *error = e->second;
        return nullptr;
      }
      std::unique_ptr<gl::Context> ctx;
      std::string err;
      gl::ContextRequest req;
      req.backend = o.desktop_backend;
      req.device = o.egl_device;
      if (api == Api::ES) {
        req.backend = gl::Backend::EGL;
        req.profile = gl::Profile::ES;
        req.major = 3;
        req.minor = 2;
        ctx = gl::create_context(req, &err);
        if (!ctx) {
          req.minor = 0;
          ctx = gl::create_context(req, &err);
        }
      } else {
        req.profile = api == Api::Core ? gl::Profile::Core : gl::Profile::Compatibility;
        ctx = gl::create_context(req, &err);
      }
      if (!ctx) {
        errors_[key] = err;
        *error = err;
        return nullptr;
      }
      it = contexts_.emplace(key, std::move(ctx)).first;
    }
    if (!it->second->make_current()) {
      *error = "cannot make the context current";
      return nullptr;
    }
    return it->second.get();
  }

 private:
  pid_t pid_ = getpid();
  std::map<int, std::unique_ptr<gl::Context>> contexts_;
  std::map<int, std::string> errors_;
};

ContextPool& pool() {
  static ContextPool* p = new ContextPool();  // never destroyed: contexts outlive statics
  return *p;
}

// First "N.NN" in a version string -> number (GLSL: 450; GL: 45).
int version_number(const std::string& s, bool glsl) {
  for (std::size_t k = 0; k + 2 < s.size(); ++k) {
    if (std::isdigit(static_cast<unsigned char>(s[k])) && s[k + 1] == '.' &&
        std::isdigit(static_cast<unsigned char>(s[k + 2]))) {
      int major = s[k] - '0';
      int minor = std::atoi(s.c_str() + k + 2);
      if (glsl && minor < 10 && !(k + 3 < s.size() && std::isdigit(static_cast<unsigned char>(s[k + 3]))))
        minor *= 10;
      return glsl ? major * 100 + minor : major * 10 + minor % 10;
    }
  }
  return 0;
}

GLenum limit_enum(const std::string& name) {
  static const std::map<std::string, GLenum> m = {
      {"GL_MAX_VARYING_COMPONENTS", GL_MAX_VARYING_COMPONENTS},
      {"GL_MAX_VARYING_FLOATS", GL_MAX_VARYING_FLOATS},
      {"GL_MAX_VARYING_VECTORS", GL_MAX_VARYING_VECTORS},
      {"GL_MAX_VERTEX_UNIFORM_COMPONENTS", GL_MAX_VERTEX_UNIFORM_COMPONENTS},
      {"GL_MAX_FRAGMENT_UNIFORM_COMPONENTS", GL_MAX_FRAGMENT_UNIFORM_COMPONENTS},
      {"GL_MAX_VERTEX_UNIFORM_VECTORS", GL_MAX_VERTEX_UNIFORM_VECTORS},
      {"GL_MAX_FRAGMENT_UNIFORM_VECTORS", GL_MAX_FRAGMENT_UNIFORM_VECTORS},
      {"GL_MAX_VERTEX_ATTRIBS", GL_MAX_VERTEX_ATTRIBS},
      {"GL_MAX_TEXTURE_IMAGE_UNITS", GL_MAX_TEXTURE_IMAGE_UNITS},
      {"GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS", GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS},
      {"GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS", GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS},
      {"GL_MAX_DRAW_BUFFERS", GL_MAX_DRAW_BUFFERS},
      {"GL_MAX_CLIP_PLANES", GL_MAX_CLIP_PLANES}};
  auto it = m.find(name);
  return it == m.end() ? 0 : it->second;
}

// "" when every requirement holds, else the skip reason (and *line).
std::string check_requirements(const ShaderTest& t, gl::Context& ctx, int* line) {
  if (t.glsl.present) {
    int have = version_number(ctx.glsl_version(), true);
    bool es_ctx = ctx.profile() == gl::Profile::ES;
    if (t.glsl.es != es_ctx || !compare(t.glsl.op, have, t.glsl.num)) {
      *line = t.glsl.line;
      return fmt::format("GLSL{} {} {}.{:02} not supported (context has \"{}\")",
                         t.glsl.es ? " ES" : "", compare_name(t.glsl.op), t.glsl.num / 100,
                         t.glsl.num % 100, ctx.glsl_version());
    }
  }
  if (t.gl.present) {
    int have = ctx.major() * 10 + ctx.minor();
    if (!compare(t.gl.op, have, t.gl.num)) {
      *line = t.gl.line;
      return fmt::format("GL{} {} {}.{} not supported (context has {}.{})", t.gl.es ? " ES" : "",
                         compare_name(t.gl.op), t.gl.num / 10, t.gl.num % 10, ctx.major(),
                         ctx.minor());
    }
  }
  for (const auto& e : t.extensions) {
    bool has = ctx.has_extension(e.name);
    if (has == e.negate) {
      *line = e.line;
      return e.negate ? "Test requires unsupported extension " + e.name + " to be absent"
                      : "Test requires unsupported extension " + e.name;
    }
  }
  for (const auto& l : t.limits) {
    GLenum en = limit_enum(l.name);
    *line = l.line;
    if (!en) return "unsupported limit requirement " + l.name;
    GLint v = 0;
    ctx.gl().GetIntegerv(en, &v);
    if (ctx.gl().GetError() != GL_NO_ERROR) return "cannot query " + l.name;
    if (!compare(l.op, v, static_cast<double>(l.value)))
      return fmt::format("{} {} {} not supported (have {})", l.name, compare_name(l.op), l.value, v);
  }
  *line = 0;
  return {};
}

// Requirements, then the commands, on this process's context for the test's API.
void run_parsed(const ShaderTest& t, const PiglitOptions& o, ShaderTestResult* r) {
  std::string err;
  gl::Context* ctx = pool().get(t.api, o, &err);
  if (!ctx) {
    r->verdict = Verdict::Skip;
    r->message = "no GL context for this test: " + err;
    return;
  }
  int line = 0;
  std::string why = check_requirements(t, *ctx, &line);
  if (why.empty() && !t.skip_reason.empty()) {
    why = t.skip_reason;
    line = t.skip_line;
  }
  if (!why.empty()) {
    r->verdict = Verdict::Skip;
    r->message = why;
    r->line = line;
    return;
  }
  detail::execute_shader_test(t, *ctx, r);
}

bool write_all(int fd, const void* p, std::size_t n) {
  auto* c = static_cast<const char*>(p);
  while (n) {
    ssize_t k = write(fd, c, n);
    if (k <= 0) return false;
    c += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

// A test with "rlimit" runs in a child of its own (the limit cannot be lifted again, and it
// must not starve the files after it). Its death (an allocation the limit refused, a
// crash) is the test's failure, as piglit's "crash" is.
void run_limited(const ShaderTest& t, const PiglitOptions& o, ShaderTestResult* r) {
  int fds[2];
  if (pipe(fds) != 0) {
    r->verdict = Verdict::Fail;
    r->message = "cannot run the rlimit test: pipe failed";
    return;
  }
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // dies with the watchdogged runner
    ShaderTestResult cr;
    run_parsed(t, o, &cr);
    int head[3] = {static_cast<int>(cr.verdict), cr.line, static_cast<int>(cr.message.size())};
    bool ok = write_all(fds[1], head, sizeof head) && write_all(fds[1], cr.message.data(), cr.message.size());
    _exit(ok ? 0 : 3);
  }
  close(fds[1]);
  std::string got;
  char buf[4096];
  for (ssize_t k; (k = read(fds[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(k));
  close(fds[0]);
  int status = 0;
  if (pid > 0) waitpid(pid, &status, 0);
  int head[3];
  if (pid < 0 || got.size() < sizeof head) {
    r->verdict = Verdict::Fail;
    r->message = pid < 0 ? "cannot run the rlimit test: fork failed"
                 : WIFSIGNALED(status)
                     ? fmt::format("crashed (signal {}) under rlimit {}", WTERMSIG(status), t.rlimit_bytes)
                     : fmt::format("crashed (exit {}) under rlimit {}", WEXITSTATUS(status), t.rlimit_bytes);
    return;
  }
  std::memcpy(head, got.data(), sizeof head);
  r->verdict = static_cast<Verdict>(head[0]);
  r->line = head[1];
  r->message = got.substr(sizeof head, static_cast<std::size_t>(head[2]));
}

}  // namespace

ShaderTestResult run_shader_test_here(const std::filesystem::path& file, const PiglitOptions& o) {
  auto t0 = std::chrono::steady_clock::now();
  ShaderTestResult r;
  r.path = file;
  ParseResult p = parse_shader_test_file(file.string());
  if (!p.ok) {
    r.verdict = Verdict::Fail;
    r.malformed = true;
    r.message = p.error;
    auto colon = p.error.find(':', file.string().size());
    if (colon != std::string::npos) r.line = std::atoi(p.error.c_str() + colon + 1);
  } else if (p.test.rlimit_bytes > 0) {
    run_limited(p.test, o, &r);
  } else {
    run_parsed(p.test, o, &r);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace sk::piglit
