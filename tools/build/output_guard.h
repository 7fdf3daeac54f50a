// What build/output_folder.cpp needs around its transaction: signals that wait for it, the
// folder's lock, leftovers of killed builds, and the test-only stop points. Internal to
// tools/build.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sk::output_detail {

// While one lives, SIGINT, SIGTERM, SIGHUP and SIGQUIT only set a flag (any thread may take
// them) and SIGXFSZ is ignored (a write over RLIMIT_FSIZE fails with EFBIG instead of ending
// the process). A signal the process ignored stays ignored. The destructor puts the previous
// dispositions back and then raises each signal that came, so it does what it would have
// done: end the process (after the transaction cleaned up), or run the caller's own handler
// (`shadekit build --watch`'s stop flag). Nested or concurrent ones share the first's.
class SignalDeferral {
 public:
  SignalDeferral();
  ~SignalDeferral();
  SignalDeferral(const SignalDeferral&) = delete;
  SignalDeferral& operator=(const SignalDeferral&) = delete;
  // A signal came that would have ended the process: stop staging and put everything back.
  // (One the caller handles itself does not stop a write: it is delivered after it.)
  static int fatal_pending();  // its number, or 0
};

// flock(LOCK_EX) on the open folder fd, retried every few ms until `timeout_s` (the
// environment's SHADEKIT_LOCK_TIMEOUT, in seconds, when set; else 60). Returns 0 when held,
// EWOULDBLOCK when still busy at the timeout, EINTR when a fatal signal came meanwhile.
// File systems without flock on folders (ENOLCK, EBADF, EOPNOTSUPP, EINVAL) count as held.
int lock_folder(int fd, double* waited_s);
double lock_timeout_s();

// Removes the staging folders "<parent>/.<name>.shadekit-staging-*" whose build is gone:
// each is flock()ed by its build for its whole life, so one that can be locked is a leftover
// of a killed process.
void remove_stale_staging(const std::filesystem::path& parent, const std::string& name);
std::string staging_prefix(const std::string& name);  // ".<name>.shadekit-staging-"

// Test hook, documented in docs/engine-outputs.md: with SHADEKIT_TEST_STOP_AT=PHASE:N in the
// environment the process stops itself (SIGSTOP) before step N of PHASE ("stage": writing the
// N-th staged file; "commit": moving the N-th file in, or 0 for a new folder's one rename),
// so a test can send a signal at that exact point and continue it.
void stop_point(const char* phase, std::size_t n);

// With SHADEKIT_TEST_FAIL_AT=commit:N, step N of the commit fails as a disk would (EIO),
// so a test can see the steps before it undone. True when step N of PHASE is to fail.
bool fail_point(const char* phase, std::size_t n);

// Where a path is: its file system and mount (a rename works only within one mount, and
// bind mounts share st_dev). False when it cannot be stat()ed (errno set).
struct Place {
  unsigned long long dev = 0, mount = 0;
  bool operator==(const Place& o) const { return dev == o.dev && mount == o.mount; }
  bool operator!=(const Place& o) const { return !(*this == o); }
};
bool place_of(const std::filesystem::path& p, Place* out);

// "SIGINT", "SIGTERM"...
std::string signal_name(int sig);

// Creates dir and its missing parents; each folder made is appended to *made (outermost
// first). False with *en on a failure.
bool make_dirs(const std::filesystem::path& dir, std::vector<std::filesystem::path>* made, int* en);

// The process's umask, read without changing it (from /proc/self/status).
unsigned current_umask();

}  // namespace sk::output_detail
