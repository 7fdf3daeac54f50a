// The programs x targets of a package build as jobs, and the threads that run them at once.
//
// build_package generates every variant on its own thread (the source cache is not shared),
// then hands each generated program to a job: validation with glslang and Mesa and the rest
// of its outputs (finish_program). Each job keeps its own diagnostics, and the results are
// merged in manifest order, so a build on N threads prints and writes what a build on one does.
//
// The first parallel build of a process runs on worker processes instead
// (build/process_build.h); threads serve the later ones (--watch), which find glslang's tables
// made, and builds in a process that already runs other threads.
//
// Why the work is ordered by target: glslang builds its table of built-ins on the first parse
// of each version, profile and SPIR-V client, under a lock of its own (validate/glslang_check.h),
// and those first parses are most of a build's glslang time. One thread prepares the tables
// one after the other while the generation and the workers run, and the workers take the jobs
// target by target in the same order, so they seldom wait for a table.
#pragma once
#include <cstdint>
#include <thread>
#include <vector>

#include "build/package_build.h"

namespace sk {

struct BuildJob {
  ProgramBuild pb;
  Defines defines;                // the program's, after the manifest's and -D
  std::vector<Diagnostic> diags;  // generation's, then validation's and the outputs'
  bool generated = false;         // both stages generated without errors
  double generate_ms = 0;
};

// Validates a generated job and makes its outputs; times it into pb.milliseconds.
void run_build_job(BuildJob& j, bool spirv, const OutputOptions& o, MesaValidator* mesa);

// run_build_job for a job whose stages were sent to Mesa beforehand (`ticket`, from
// mesa->submit(j.pb.target, stage_texts(j.pb))): glslang's work, and without --strip the
// outputs too, go ahead while the driver compiles, and Mesa's answer then decides, as in
// run_build_job, what the job keeps. The result is run_build_job's. What a build on worker
// processes runs (build/process_build.h).
void run_build_job_ahead(BuildJob& j, bool spirv, const OutputOptions& o, MesaValidator* mesa,
                         std::uint64_t ticket);

class ParallelBuild {
 public:
  // Starts Mesa's child (which makes the contexts of `targets` at once) and then the thread
  // that prepares glslang's tables for `targets`, in that order.
  ParallelBuild(int threads, const std::vector<Target>& targets, bool spirv, const OutputOptions& o,
                MesaValidator* mesa);
  ~ParallelBuild();
  ParallelBuild(const ParallelBuild&) = delete;
  ParallelBuild& operator=(const ParallelBuild&) = delete;

  // Runs every job, the calling thread included; rethrows the first exception of a job (in
  // job order) once all threads are done.
  void run(std::vector<BuildJob>& jobs);

 private:
  int threads_;
  std::vector<Target> targets_;
  bool spirv_;
  OutputOptions outputs_;
  std::vector<MesaValidator*> mesa_;  // the validator of each thread
  std::thread prepare_;
};

}  // namespace sk
