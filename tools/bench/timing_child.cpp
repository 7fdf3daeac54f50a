#include "bench/timing_child.h"

#include <fmt/format.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <memory>

#include "common/watched_child.h"
#include "gl/framebuffer.h"
#include "gl/program.h"
#include "gl/quad.h"
#include "gl/texture.h"
#include "render/mesh.h"

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define SK_HAVE_CALLGRIND 1
#else
#define SK_HAVE_CALLGRIND 0
#endif

namespace sk {

namespace {

constexpr int kMaxFrames = 512;
constexpr std::size_t kErrorBytes = 4096;

struct Header {
  volatile int started = -1, finished = -1, context_failed = 0, queries = 0;
  char context_error[1024];
  char renderer[256];
  char version[256];
};

struct Slot {
  int ok, frames;
  long long covered;
  double ns[kMaxFrames];
  char error[kErrorBytes];
};

void copy_str(char* dst, std::size_t cap, const std::string& s) {
  std::size_t n = std::min(cap - 1, s.size());
  std::memcpy(dst, s.data(), n);
  dst[n] = '\0';
}

// Sphere vertex buffers (generic attributes or conventional arrays for legacy built-ins).
class SphereBuffers {
 public:
  SphereBuffers(const gl::Functions& g, GLuint program, bool legacy) : g_(g), legacy_(legacy) {
    Mesh m = make_sphere(96, 64, 1.0f);
    g.GenVertexArrays(1, &vao_);
    g.BindVertexArray(vao_);
    g.GenBuffers(3, b_);
    g.BindBuffer(GL_ARRAY_BUFFER, b_[0]);
    g.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.positions.size() * 4), m.positions.data(), GL_STATIC_DRAW);
    g.BindBuffer(GL_ARRAY_BUFFER, b_[1]);
    g.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.normals.size() * 4), m.normals.data(), GL_STATIC_DRAW);
    g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, b_[2]);
    g.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * 4), m.indices.data(), GL_STATIC_DRAW);
    count_ = static_cast<GLsizei>(m.indices.size());
    if (legacy) {
      g.BindBuffer(GL_ARRAY_BUFFER, b_[0]);
      g.EnableClientState(GL_VERTEX_ARRAY);
      g.VertexPointer(3, GL_FLOAT, 0, nullptr);
      g.BindBuffer(GL_ARRAY_BUFFER, b_[1]);
      g.EnableClientState(GL_NORMAL_ARRAY);
      g.NormalPointer(GL_FLOAT, 0, nullptr);
    } else {
      GLint loc[2] = {g.GetAttribLocation(program, "sk_Vertex"), g.GetAttribLocation(program, "sk_Normal")};
      for (int i = 0; i < 2; ++i) {
        if (loc[i] < 0) continue;
        g.BindBuffer(GL_ARRAY_BUFFER, b_[i]);
        g.EnableVertexAttribArray(static_cast<GLuint>(loc[i]));
        g.VertexAttribPointer(static_cast<GLuint>(loc[i]), 3, GL_FLOAT, GL_FALSE, 0, nullptr);
      }
    }
  }
  ~SphereBuffers() {
    if (legacy_) {
      g_.DisableClientState(GL_VERTEX_ARRAY);
      g_.DisableClientState(GL_NORMAL_ARRAY);
    }
    g_.BindVertexArray(0);
    g_.DeleteBuffers(3, b_);
    g_.DeleteVertexArrays(1, &vao_);
  }
  void draw() const { g_.DrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr); }

 private:
  const gl::Functions& g_;
  bool legacy_;
  GLuint vao_ = 0, b_[3] = {0, 0, 0};
  GLsizei count_ = 0;
};

void run_one(const gl::Context& ctx, const TimedDraw& d, const TimingOptions& o, bool queries, Slot* slot) {
  const gl::Functions& g = ctx.gl();
  slot->ok = 0;
  slot->frames = 0;
  gl::BuildResult b = gl::build_program(g, {{GL_VERTEX_SHADER, d.vertex}, {GL_FRAGMENT_SHADER, d.fragment}}, true);
  if (!b.ok) {
    std::string log;
    for (const auto& l : b.compile_logs) log += l;
    copy_str(slot->error, kErrorBytes, fmt::format("{} failed: {}{}", b.failure(), log, b.link_log));
    return;
  }
  gl::Framebuffer fb(g, gl::FramebufferSpec{d.width, d.height, gl::ColorFormat::RGBA32F, d.sphere, 0});
  if (!fb.ok()) {
    copy_str(slot->error, kErrorBytes, "framebuffer: " + fb.error());
    g.DeleteProgram(b.program);
    return;
  }
  g.UseProgram(b.program);
  std::vector<std::unique_ptr<gl::Texture2D>> tex;
  for (std::size_t i = 0; i < d.inputs.size(); ++i) {
    tex.push_back(std::make_unique<gl::Texture2D>(g));
    tex.back()->upload_rgba32f(d.width, d.height, d.inputs[i]);
    tex.back()->bind(static_cast<int>(i));
    GLint loc = g.GetUniformLocation(b.program, fmt::format("sk_in{}", i).c_str());
    if (loc >= 0) g.Uniform1i(loc, static_cast<GLint>(i));
  }
  GLint size_loc = g.GetUniformLocation(b.program, "sk_in_size");
  if (size_loc >= 0) g.Uniform2f(size_loc, static_cast<float>(d.width), static_cast<float>(d.height));
  for (const auto& [n, v] : d.uniforms_f) {
    GLint loc = g.GetUniformLocation(b.program, n.c_str());
    if (loc >= 0) g.Uniform1f(loc, v);
  }
  std::unique_ptr<gl::FullscreenQuad> quad;
  std::unique_ptr<SphereBuffers> sphere;
  UniformBuffers ubos(g);  // uniform blocks of a block-mode program, for every timed draw
  if (d.sphere) {
    std::string err;
    if (!apply_shading_state(g, b.program, d.legacy, d.state, &err, &ubos)) {
      copy_str(slot->error, kErrorBytes, err);
      g.DeleteProgram(b.program);
      return;
    }
    sphere = std::make_unique<SphereBuffers>(g, b.program, d.legacy);
  } else {
    GLint pos = g.GetAttribLocation(b.program, "sk_Vertex");
    quad = std::make_unique<gl::FullscreenQuad>(g, static_cast<GLuint>(pos < 0 ? 0 : pos),
                                                ctx.profile() == gl::Profile::Core);
  }
  fb.bind();
  if (d.sphere) {
    g.Enable(GL_DEPTH_TEST);
    g.DepthFunc(GL_LESS);
    g.ClearColor(0, 0, 0, 0);
  }
  auto frame = [&] {
    if (d.sphere) {
      g.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      sphere->draw();
    } else {
      quad->draw();
    }
  };
  GLuint query = 0;
  if (queries) g.GenQueries(1, &query);
  for (int i = 0; i < o.warmup; ++i) {
    frame();
    g.Finish();
  }
  int n = std::min(o.frames, kMaxFrames);
  if (o.callgrind) n = 1;
  for (int i = 0; i < n; ++i) {
    if (queries) {
      g.BeginQuery(GL_TIME_ELAPSED, query);
      frame();
      g.EndQuery(GL_TIME_ELAPSED);
      GLuint64 ns = 0;
      g.GetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
      slot->ns[i] = static_cast<double>(ns);
    } else {
      auto t0 = std::chrono::steady_clock::now();
#if SK_HAVE_CALLGRIND
      if (o.callgrind) CALLGRIND_START_INSTRUMENTATION;
#endif
      frame();
      g.Finish();
#if SK_HAVE_CALLGRIND
      if (o.callgrind) CALLGRIND_STOP_INSTRUMENTATION;
#endif
      slot->ns[i] = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    }
    slot->frames = i + 1;
  }
  if (queries) g.DeleteQueries(1, &query);
  if (d.sphere) g.Disable(GL_DEPTH_TEST);
  sphere.reset();
  quad.reset();
  slot->covered = static_cast<long long>(d.width) * d.height;
  if (d.sphere && !o.callgrind) {
    std::vector<float> px;
    if (fb.read_rgba32f(px)) {
      long long c = 0;
      for (std::size_t i = 3; i < px.size(); i += 4) c += px[i] > 0.0f;
      slot->covered = c;
    }
  }
  GLenum e = g.GetError();
  g.UseProgram(0);
  g.DeleteProgram(b.program);
  if (e != GL_NO_ERROR) {
    copy_str(slot->error, kErrorBytes, fmt::format("GL error {} while drawing", gl::error_name(e)));
    return;
  }
  slot->ok = 1;
}

int run_here(std::vector<TimedDraw>& draws, std::size_t first, const TimingOptions& o, Header* h, Slot* slots) {
  std::string err;
  auto ctx = gl::create_context(o.context, &err);
  if (!ctx) {
    h->context_failed = 1;
    copy_str(h->context_error, sizeof h->context_error, err);
    return 3;
  }
  copy_str(h->renderer, sizeof h->renderer, ctx->renderer());
  copy_str(h->version, sizeof h->version, ctx->version());
  bool llvmpipe = ctx->renderer().find("llvmpipe") != std::string::npos;
  bool can_query = ctx->gl().GetQueryObjectui64v != nullptr && !ctx->gl().es;
  bool queries = can_query && !o.callgrind &&
                 (o.clock == TimingClock::Query || (o.clock == TimingClock::Auto && !llvmpipe));
  h->queries = queries ? 1 : 0;
  // The first draw of a fresh llvmpipe context times 2-3x slow even after its warm-up frames
  // (measured: the same program as the first or second of a scene's draws, 250 vs 95 ns/px),
  // so it runs once untimed and again for real.
  if (!o.callgrind && first < draws.size()) {
    h->started = static_cast<int>(first);
    run_one(*ctx, draws[first], o, queries, &slots[first]);
  }
  for (std::size_t i = first; i < draws.size(); ++i) {
    h->started = static_cast<int>(i);
    run_one(*ctx, draws[i], o, queries, &slots[i]);
    h->finished = static_cast<int>(i);
  }
  return 0;
}

void take(TimedDraw& d, const Slot& s) {
  d.ok = s.ok != 0;
  if (!d.ok) d.error = s.error;
  d.frame_ns.assign(s.ns, s.ns + s.frames);
  d.covered = s.covered;
}

}  // namespace

bool callgrind_available() { return SK_HAVE_CALLGRIND != 0; }

Spread spread_of(std::vector<double> v) {
  Spread s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto q = [&](double f) {
    double x = f * static_cast<double>(v.size() - 1);
    std::size_t i = static_cast<std::size_t>(x);
    double t = x - static_cast<double>(i);
    return i + 1 < v.size() ? v[i] * (1 - t) + v[i + 1] * t : v[i];
  };
  s.min = v.front();
  s.max = v.back();
  s.median = q(0.5);
  s.q1 = q(0.25);
  s.q3 = q(0.75);
  return s;
}

TimingRun run_timed_draws(std::vector<TimedDraw>& draws, const TimingOptions& o) {
  TimingRun r;
  std::size_t bytes = sizeof(Header) + sizeof(Slot) * (draws.size() + 1);
  void* base = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (base == MAP_FAILED) {
    r.context_error = "cannot allocate shared memory";
    return r;
  }
  auto* h = new (base) Header();
  auto* slots = reinterpret_cast<Slot*>(static_cast<char*>(base) + sizeof(Header));
  std::memset(static_cast<void*>(slots), 0, sizeof(Slot) * draws.size());
  r.context_ok = true;
  std::size_t next = 0;
  while (next < draws.size()) {
    h->started = static_cast<int>(next) - 1;
    h->finished = static_cast<int>(next) - 1;
    if (!o.isolate) {
      run_here(draws, next, o, h, slots);
      for (std::size_t i = next; i < draws.size(); ++i) take(draws[i], slots[i]);
      break;
    }
    WatchedChild child = run_watched_child([&] { return run_here(draws, next, o, h, slots); }, &h->started,
                                           o.timeout_seconds);
    if (!child.forked) {
      r.context_ok = false;
      r.context_error = "fork failed";
      break;
    }
    if (h->context_failed) {
      r.context_ok = false;
      r.context_error = h->context_error;
      break;
    }
    int done = h->finished;
    for (std::size_t i = next; static_cast<int>(i) <= done; ++i) take(draws[i], slots[i]);
    if (done + 1 < static_cast<int>(draws.size())) {
      std::size_t bad = static_cast<std::size_t>(done + 1);
      draws[bad].error = child.killed
                             ? fmt::format("{}: no result after {:.0f} s; killed", draws[bad].name, o.timeout_seconds)
                             : fmt::format("{}: the GPU process died", draws[bad].name);
      next = bad + 1;
    } else {
      next = draws.size();
    }
  }
  r.renderer = h->renderer;
  r.version = h->version;
  r.used_queries = h->queries != 0;
  munmap(base, bytes);
  return r;
}

}  // namespace sk
