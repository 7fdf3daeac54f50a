// The second validator: compile and link each variant with the real driver (Mesa), in an
// OSMesa (or EGL) context of the right profile: compatibility for 1.20 and *compat targets,
// core 4.5 for core targets, GLES (EGL only) for ES targets (validate/mesa_worker.h).
//
// The driver runs in a child process forked at the first validation, so this process never
// makes a Mesa context (a process that has one cannot fork children that make their own: the
// GPU runner's, the bench's), a driver crash or hang costs one diagnostic, not the run, and
// Mesa's NIR printout can be captured for instruction counts. Where this process already has
// a GL context, the work is done in process instead (no NIR counts then).
#pragma once
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/target.h"
#include "validate/check.h"
#include "validate/glslang_check.h"

namespace sk {

struct MesaOutcome {
  Check status = Check::Skipped;
  std::string note;  // why it was skipped
  std::vector<Diagnostic> diags;
  std::vector<long> nir_instructions;  // per stage (MesaOptions::count_nir), -1 where not counted
  std::string renderer;  // of the context that compiled it (see renderer()); empty if none
};

struct MesaOptions {
  bool count_nir = false;        // count the NIR instructions Mesa hands to the driver
  double timeout_seconds = 120;  // per program: a driver that takes longer is killed
};

// One validator, one child process. Thread-safe: calls from several threads take turns (one
// request at a time on the child's socket); a parallel build shares validators between its
// threads (build/parallel_build.h).
class MesaValidator {
 public:
  explicit MesaValidator(MesaOptions o = {});
  ~MesaValidator();
  MesaValidator(const MesaValidator&) = delete;
  MesaValidator& operator=(const MesaValidator&) = delete;
  MesaOutcome validate(const Target& t, const std::vector<StageText>& stages);
  // Forks the child now instead of at the first validation, and has it make the contexts of
  // `prepare` before it reads the first request: a parallel build starts its child before it
  // starts threads (no fork while another thread may hold a lock), and the child's contexts
  // (most of Mesa's time) are made while the build generates and parses. No-op when the
  // child runs or when the work is done in process. False with *why when the child cannot
  // start (validate() then reports it).
  bool start(std::string* why, const std::vector<Target>& prepare = {});
  const MesaOptions& options() const { return options_; }
  // GL_RENDERER and GL_VERSION of the last context used ("llvmpipe (LLVM 15.0.6, 256 bits),
  // 4.5 (Core Profile) Mesa 22.3.6"); empty if none.
  std::string renderer() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return renderer_;
  }
  // Whether the driver runs in a child process (false: in process, see above).
  bool isolated() const;
  // The child's process id, -1 when none runs (for tests of a crashed driver).
  int worker_pid() const;

 private:
  struct Child;
  bool start_locked(std::string* why, const std::vector<Target>& prepare);
  mutable std::mutex mutex_;  // one request at a time
  std::unique_ptr<Child> child_;
  MesaOptions options_;
  std::string renderer_;
};

}  // namespace sk
