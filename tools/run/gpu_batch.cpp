#include "run/gpu_batch.h"

#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstring>

#include "browser/browser_jobs.h"
#include "common/huge_pages.h"
#include "common/watched_child.h"
#include "gl/framebuffer.h"
#include "gl/program.h"
#include "gl/quad.h"
#include "gl/texture.h"

namespace sk {

namespace {

constexpr std::size_t kErrorBytes = 8192;

// One job's results, in memory shared with the child.
struct SharedHeader {
  volatile int started = -1;   // index of the job the child is running
  volatile int finished = -1;  // index of the last job whose results are in place
  volatile int context_failed = 0;
  char context_error[1024];
  char renderer[256];
};

struct JobSlot {
  int ok;
  char error[kErrorBytes];
};

void copy_str(char* dst, std::size_t cap, const std::string& s) {
  std::size_t n = std::min(cap - 1, s.size());
  std::memcpy(dst, s.data(), n);
  dst[n] = '\0';
}

// The last job's linked program, kept while the next job has the same shader texts: a
// test's second batches (swapped or transformed inputs of the same function) compile once.
struct ProgramCache {
  const GpuJob* job = nullptr;
  GLuint program = 0;
  void drop(const gl::Functions& g) {
    if (program) g.DeleteProgram(program);
    program = 0;
    job = nullptr;
  }
};

// Draws one job in the current context; writes output and status.
void draw_job(const gl::Context& ctx, const GpuJob& job, float* out, JobSlot* slot, ProgramCache* cache) {
  const gl::Functions& g = ctx.gl();
  slot->ok = 0;
  gl::BuildResult b;
  if (cache->job && cache->job->vertex == job.vertex && cache->job->fragment == job.fragment) {
    b.ok = true;
    b.program = cache->program;
  } else {
    cache->drop(g);
    b = gl::build_program(g, {{GL_VERTEX_SHADER, job.vertex}, {GL_FRAGMENT_SHADER, job.fragment}}, true);
    if (!b.ok) {
      std::string log;
      for (const auto& l : b.compile_logs) log += l;
      log += b.link_log;
      copy_str(slot->error, kErrorBytes, fmt::format("{} failed: {}", b.failure(), log));
      return;
    }
  }
  cache->job = &job;
  cache->program = b.program;
  std::vector<std::unique_ptr<gl::Texture2D>> tex;
  for (std::size_t i = 0; i < job.inputs.size(); ++i) {
    tex.push_back(std::make_unique<gl::Texture2D>(g));
    if (!tex.back()->upload_rgba32f(job.width, job.height, job.inputs[i])) {
      copy_str(slot->error, kErrorBytes, "cannot upload an input texture");
      return;
    }
  }
  gl::Framebuffer fb(g, job.width, job.height, gl::ColorFormat::RGBA32F);
  if (!fb.ok()) {
    copy_str(slot->error, kErrorBytes, "framebuffer: " + fb.error());
    return;
  }
  g.UseProgram(b.program);
  for (std::size_t i = 0; i < tex.size(); ++i) {
    tex[i]->bind(static_cast<int>(i));
    GLint loc = g.GetUniformLocation(b.program, fmt::format("sk_in{}", i).c_str());
    if (loc >= 0) g.Uniform1i(loc, static_cast<GLint>(i));
  }
  GLint size_loc = g.GetUniformLocation(b.program, "sk_in_size");
  if (size_loc >= 0) g.Uniform2f(size_loc, static_cast<float>(job.width), static_cast<float>(job.height));
  fb.bind();
  GLint pos = g.GetAttribLocation(b.program, "sk_Vertex");
  if (pos < 0) pos = 0;  // gl_Vertex aliases attribute 0 in compatibility contexts
  {
    gl::FullscreenQuad quad(g, static_cast<GLuint>(pos), ctx.profile() == gl::Profile::Core);
    quad.draw();
  }
  // Straight into the shared memory the parent reads.
  bool read = fb.read_rgba32f(out);
  g.UseProgram(0);
  if (!read) {
    copy_str(slot->error, kErrorBytes, "readback failed");
    return;
  }
  slot->ok = 1;
}

struct Shared {
  void* base = nullptr;
  std::size_t bytes = 0;
  SharedHeader* header = nullptr;
  JobSlot* slots = nullptr;
  float* floats = nullptr;
  std::vector<std::size_t> offsets;  // per job, into floats
  ~Shared() {
    if (base) munmap(base, bytes);
  }
};

bool make_shared(std::vector<GpuJob>& jobs, Shared* s) {
  std::size_t floats = 0;
  for (const auto& j : jobs) {
    s->offsets.push_back(floats);
    floats += static_cast<std::size_t>(j.width) * static_cast<std::size_t>(j.height) * 4;
  }
  s->bytes = sizeof(SharedHeader) + sizeof(JobSlot) * jobs.size() + floats * sizeof(float) + 64;
  s->base = mmap(nullptr, s->bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (s->base == MAP_FAILED) {
    s->base = nullptr;
    return false;
  }
  auto* p = static_cast<char*>(s->base);
  s->header = new (p) SharedHeader();
  s->slots = reinterpret_cast<JobSlot*>(p + sizeof(SharedHeader));
  std::size_t off = sizeof(SharedHeader) + sizeof(JobSlot) * jobs.size();
  off = (off + 15) & ~std::size_t(15);
  s->floats = reinterpret_cast<float*>(p + off);
  return true;
}

// The child's (or in-process) loop over jobs [first, n).
int run_jobs_here(std::vector<GpuJob>& jobs, std::size_t first, const GpuOptions& o, Shared& s) {
  std::string err;
  auto ctx = gl::create_context(o.context, &err);
  if (!ctx) {
    s.header->context_failed = 1;
    copy_str(s.header->context_error, sizeof s.header->context_error, err);
    return 3;
  }
  copy_str(s.header->renderer, sizeof s.header->renderer, ctx->renderer());
  ProgramCache cache;
  for (std::size_t i = first; i < jobs.size(); ++i) {
    s.header->started = static_cast<int>(i);
    draw_job(*ctx, jobs[i], s.floats + s.offsets[i], &s.slots[i], &cache);
    s.header->finished = static_cast<int>(i);
  }
  cache.drop(ctx->gl());
  return 0;
}

// A job's status from its slot (the output is read separately).
void take(GpuJob& job, const JobSlot& slot) {
  job.ok = slot.ok != 0;
  if (!job.ok) job.error = slot.error;
}

}  // namespace

GpuRunResult run_gpu_jobs(std::vector<GpuJob>& jobs, const GpuOptions& o) {
  if (o.context.backend == gl::Backend::Browser) return browser::run_browser_jobs(jobs, o);
  GpuRunResult r;
  Shared s;
  if (!make_shared(jobs, &s)) {
    r.context_error = "cannot allocate shared memory for the results";
    return r;
  }
  std::size_t next = 0;
  r.context_ok = true;
  while (next < jobs.size()) {
    s.header->started = static_cast<int>(next) - 1;
    s.header->finished = static_cast<int>(next) - 1;
    if (!o.isolate) {
      run_jobs_here(jobs, next, o, s);
      next = jobs.size();
      break;
    }
    // Watchdog: each job gets timeout_seconds from the moment it starts.
    WatchedChild child = run_watched_child([&] { return run_jobs_here(jobs, next, o, s); },
                                           &s.header->started, o.timeout_seconds);
    if (!child.forked) {
      r.context_ok = false;
      r.context_error = "fork failed";
      return r;
    }
    if (child.killed) {
      std::size_t hung = static_cast<std::size_t>(std::max(child.started, static_cast<int>(next)));
      jobs[hung].timed_out = true;
      jobs[hung].error = fmt::format("{}: no result after {:.0f} s (a shader that never "
                                     "terminates?); the job was killed",
                                     jobs[hung].name, o.timeout_seconds);
      for (std::size_t i = next; i < hung; ++i) take(jobs[i], s.slots[i]);
      next = hung + 1;
      continue;
    }
    if (s.header->context_failed) {
      r.context_ok = false;
      r.context_error = s.header->context_error;
      return r;
    }
    int done_to = s.header->finished;
    for (std::size_t i = next; i < jobs.size() && static_cast<int>(i) <= done_to; ++i)
      take(jobs[i], s.slots[i]);
    if (done_to + 1 < static_cast<int>(jobs.size())) {
      // The child died inside a job (a driver crash): report it, go on after it.
      std::size_t bad = static_cast<std::size_t>(done_to + 1);
      const int st = child.status;
      jobs[bad].error = fmt::format("{}: the GPU process died ({})", jobs[bad].name,
                                    WIFSIGNALED(st) ? strsignal(WTERMSIG(st)) : "exit");
      next = bad + 1;
    } else {
      next = jobs.size();
    }
  }
  if (!o.isolate && s.header->context_failed) {
    r.context_ok = false;
    r.context_error = s.header->context_error;
    return r;
  }
  if (!o.isolate)
    for (std::size_t i = 0; i < jobs.size(); ++i) take(jobs[i], s.slots[i]);
  r.renderer = s.header->renderer;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (jobs[i].ok) {
      reserve_huge(jobs[i].output, static_cast<std::size_t>(jobs[i].width) * jobs[i].height * 4);
      jobs[i].output.assign(s.floats + s.offsets[i],
                            s.floats + s.offsets[i] + static_cast<std::size_t>(jobs[i].width) * jobs[i].height * 4);
    }
  return r;
}

}  // namespace sk
