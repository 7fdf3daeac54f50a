#include "build/parallel_build.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <optional>

#include "build/program_outputs.h"
#include "validate/glslang_check.h"
#include "validate/mesa_check.h"

namespace sk {

void run_build_job(BuildJob& j, bool spirv, const OutputOptions& o, MesaValidator* mesa) {
  auto start = std::chrono::steady_clock::now();
  ProgramBuild& pb = j.pb;
  if (j.generated) {
    validate_program(pb, spirv, mesa, &j.diags);
    if (pb.glslang == Check::Pass && pb.mesa != Check::Fail) finish_program(pb, o, j.defines, spirv, mesa, &j.diags);
  }
  pb.milliseconds =
      j.generate_ms + std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void run_build_job_ahead(BuildJob& j, bool spirv, const OutputOptions& o, MesaValidator* mesa,
                         std::uint64_t ticket) {
  if (!mesa || !j.generated) return run_build_job(j, spirv, o, mesa);
  auto start = std::chrono::steady_clock::now();
  ProgramBuild& pb = j.pb;
  glslang_validate_program(pb, spirv, &j.diags);
  // Without --strip, finish_program only adds outputs (reflection, Vulkan SPIR-V) and neither
  // reads nor sets the Mesa fields (pb.mesa is not yet Pass, so the reflection names no Mesa
  // context): made ahead on a copy, kept when Mesa does not reject the program.
  std::optional<ProgramBuild> ahead;
  std::vector<Diagnostic> ahead_diags;
  if (!o.strip && pb.glslang == Check::Pass) {
    ahead = pb;
    finish_program(*ahead, o, j.defines, spirv, mesa, &ahead_diags);
  }
  apply_mesa_outcome(pb, mesa->result(ticket), &j.diags);
  if (pb.glslang == Check::Pass && pb.mesa != Check::Fail) {
    if (ahead) {
      ahead->mesa = pb.mesa;
      ahead->mesa_note = pb.mesa_note;
      ahead->nir_instructions = pb.nir_instructions;
      ahead->mesa_renderer = pb.mesa_renderer;
      if (ahead->reflection && pb.mesa == Check::Pass) ahead->reflection->mesa = pb.mesa_renderer;
      pb = std::move(*ahead);
      j.diags.insert(j.diags.end(), ahead_diags.begin(), ahead_diags.end());
    } else {
      finish_program(pb, o, j.defines, spirv, mesa, &j.diags);
    }
  }
  pb.milliseconds =
      j.generate_ms + std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

ParallelBuild::ParallelBuild(int threads, const std::vector<Target>& targets, bool spirv, const OutputOptions& o,
                             MesaValidator* mesa)
    : threads_(std::max(threads, 1)), targets_(targets), spirv_(spirv), outputs_(o) {
  mesa_.assign(static_cast<std::size_t>(threads_), mesa);
  if (mesa) {
    // Mesa's time is mostly its child's start and contexts, paid once per child, while each
    // program costs it a few ms: one child, shared by the threads (MesaValidator takes turns),
    // beat one per thread when measured on 2 cores. It is forked here, before any thread of
    // this build runs, and makes its contexts while the build generates and parses.
    std::string why;
    mesa->start(&why, targets_);  // a failure shows on the first validation, as on one thread
  }
  // The same rules as the jobs' parses: plain for every target, OpenGL SPIR-V with --spirv,
  // Vulkan where finish_program makes Vulkan SPIR-V.
  prepare_ = std::thread([this] {
    for (const Target& t : targets_) {
      glslang_prepare(t, GlslangRules::Plain);
      if (spirv_ && !t.es && t.version >= 330) glslang_prepare(t, GlslangRules::OpenGL);
      if (outputs_.vulkan && t.vulkan_spirv() && t.uniform_blocks()) glslang_prepare(t, GlslangRules::Vulkan);
    }
  });
}

ParallelBuild::~ParallelBuild() {
  if (prepare_.joinable()) prepare_.join();
}

void ParallelBuild::run(std::vector<BuildJob>& jobs) {
  // Target by target in the order the tables are prepared; manifest order within a target.
  auto rank = [&](const Target& t) {
    auto it = std::find(targets_.begin(), targets_.end(), t);
    return it - targets_.begin();
  };
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return rank(jobs[a].pb.target) < rank(jobs[b].pb.target); });
  std::vector<std::exception_ptr> failed(jobs.size());
  std::atomic<std::size_t> next{0};
  auto work = [&](std::size_t worker) {
    for (std::size_t k; (k = next.fetch_add(1)) < order.size();) {
      try {
        run_build_job(jobs[order[k]], spirv_, outputs_, mesa_[worker]);
      } catch (...) {
        failed[order[k]] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(threads_), std::max<std::size_t>(jobs.size(), 1));
  for (std::size_t w = 1; w < n; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
  if (prepare_.joinable()) prepare_.join();
  for (auto& e : failed)
    if (e) std::rethrow_exception(e);
}

}  // namespace sk
