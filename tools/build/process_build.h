// A parallel build on worker processes (build -j N), for the first parallel build of a
// process: the threads of ParallelBuild (build/parallel_build.h) wait on each other for
// glslang's built-in tables, which glslang makes under one process-wide lock; a worker process
// makes only the tables of its own work, without waiting for anyone.
//
// The work comes in units, one per table set: a target's jobs (validation, strip, reflection,
// and their Vulkan SPIR-V with --strip), and apart from them, without --strip, the Vulkan
// SPIR-V of a target's jobs (Vulkan has tables of its own, as big as the target's). The
// workers take units in order of their estimated cost, largest first, each the next one
// left (a counter shared by the processes), so the cores stay busy to the end whatever the
// estimates. The workers are forked after generation, before this process starts any thread
// or makes any glslang table, and inherit the generated jobs; each sends its results back
// through a pipe, and they are merged in manifest order: a build on N processes prints and
// writes what a build on one does.
//
// Mesa: one child, forked before generation, makes its contexts while the build generates
// and answers every worker on a channel of its own; a worker sends a unit's programs to Mesa
// before it parses them and reads the answers afterwards (run_build_job_ahead).
//
// A worker that stops before it finished (crashed, killed) costs an error naming how it
// stopped and the jobs it left without results, so nothing is written; every worker is
// waited for (a worker dies with this process: PR_SET_PDEATHSIG). SHADEKIT_BUILD_WORKER_FAULT=kill
// makes the first worker kill itself (SIGKILL) as it takes its first unit, for the test of that path.
#pragma once
#include <string>
#include <vector>

#include "build/parallel_build.h"

namespace sk {

// Whether a parallel build of `jobs` jobs with `opts` runs on worker processes: the first of
// this process (later ones, as --watch makes, reuse the glslang tables this process then has,
// on threads), with this process on one thread and Mesa's child not yet started.
// SHADEKIT_BUILD_WORKERS=threads or =processes chooses.
bool build_on_processes(const BuildOptions& opts);

class ProcessBuild {
 public:
  // Before generation: plans the units of `jobs` (program and target set) and starts Mesa's
  // child with a channel per worker, which makes its contexts in the order the units come.
  ProcessBuild(int workers, const std::vector<BuildJob>& jobs, bool spirv, const OutputOptions& o,
               MesaValidator* mesa);
  ~ProcessBuild();
  ProcessBuild(const ProcessBuild&) = delete;
  ProcessBuild& operator=(const ProcessBuild&) = delete;

  // After generation: forks the workers, waits for all of them and merges their results into
  // jobs. A worker that did not finish adds an error (file: `label`) to *diags. Rethrows (as
  // std::runtime_error) the first exception of a job, in job order, once all are done.
  void run(std::vector<BuildJob>& jobs, const std::string& label, std::vector<Diagnostic>* diags);

 private:
  struct Unit {
    Target target;
    bool vulkan = false;  // the Vulkan SPIR-V of the target's jobs, apart
    double cost = 0;      // estimated ms, for the order
  };
  [[noreturn]] void worker_main(std::size_t w, int out_fd, std::vector<BuildJob>& jobs);
  void run_unit(const Unit& u, std::vector<BuildJob>& jobs, MesaValidator* mesa, int out_fd);
  bool wants_vulkan(const ProgramBuild& pb) const;

  std::vector<Unit> units_;
  std::size_t workers_;
  bool spirv_;
  OutputOptions outputs_;
  bool vulkan_apart_;  // Vulkan units apart (no --strip)
  MesaValidator* mesa_;
  std::vector<int> channels_;  // to Mesa's child, one per worker; closed once they are forked
  void* next_unit_ = nullptr;  // the shared counter (an mmap'ed std::atomic<unsigned>)
  bool fault_on_unit_ = false;  // SHADEKIT_BUILD_WORKER_FAULT=kill
};

}  // namespace sk
