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
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/target.h"
#include "validate/check.h"
#include "validate/glslang_check.h"

namespace sk {

struct MesaRaw;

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
// request at a time on the child's socket); a parallel build on threads shares validators
// between its threads, one on processes gives each worker a channel of its own to the same
// child (build/parallel_build.h, build/process_build.h).
class MesaValidator {
 public:
  explicit MesaValidator(MesaOptions o = {});
  ~MesaValidator();
  MesaValidator(const MesaValidator&) = delete;
  MesaValidator& operator=(const MesaValidator&) = delete;
  MesaOutcome validate(const Target& t, const std::vector<StageText>& stages);
  // validate() in two halves, so that the driver compiles while the caller works on: submit
  // sends the request and returns at once, result waits for its outcome (each ticket once).
  // The child answers in order. The stages' maps must live until result.
  using Ticket = std::uint64_t;
  Ticket submit(const Target& t, const std::vector<StageText>& stages);
  MesaOutcome result(Ticket ticket);
  // Forks the child now instead of at the first validation, and has it make the contexts of
  // `prepare` before it reads the first request: a parallel build starts its child before it
  // starts threads or worker processes (no fork while another thread may hold a lock), and
  // the child's contexts (most of Mesa's time) are made while the build generates and parses.
  // With `channels`, the child also answers that many more connections, whose other ends are
  // returned in *channel_fds for processes forked afterwards (attach()); the caller closes
  // them. No-op when the child runs or when the work is done in process (no channels then).
  // False with *why when the child cannot start (validate() then reports it).
  bool start(std::string* why, const std::vector<Target>& prepare = {}, int channels = 0,
             std::vector<int>* channel_fds = nullptr);
  // In a process forked after start(): validates through the child of that start(), over
  // `channel_fd` (taken over; -1: none). Should that child stop, this validator starts one of
  // its own, as any does.
  static std::unique_ptr<MesaValidator> attach(int channel_fd, MesaOptions o);
  // In a process forked while this validator had a child: forgets the child (its owner is
  // the other process) and closes this process's copy of its socket.
  void forget_child();
  const MesaOptions& options() const { return options_; }
  // GL_RENDERER and GL_VERSION of the last context used ("llvmpipe (LLVM 15.0.6, 256 bits),
  // 4.5 (Core Profile) Mesa 22.3.6"); empty if none.
  std::string renderer() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return renderer_;
  }
  // Whether the driver runs in a child process (false: in process, see above).
  bool isolated() const;
  // The child's process id, -1 when none runs or this validator does not own it (for tests of
  // a crashed driver).
  int worker_pid() const;
  // Whether a child runs (or the work is done in process): start() would not fork.
  bool started() const;

 private:
  struct Child;
  struct Pending;
  bool start_locked(std::string* why, const std::vector<Target>& prepare, int channels = 0,
                    std::vector<int>* channel_fds = nullptr);
  Child& child_locked();
  void pump_locked(int wait_ms);
  void fail_front_locked(bool timed_out);
  MesaOutcome outcome_locked(const Pending& p, const MesaRaw& raw);
  mutable std::mutex mutex_;  // one caller at a time
  std::unique_ptr<Child> child_;
  MesaOptions options_;
  std::string renderer_;
  Ticket next_ticket_ = 0;
};

}  // namespace sk
