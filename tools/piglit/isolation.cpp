// run_shader_tests: every file in one forked child (as run/gpu_batch.cpp does), results in
// shared memory, a per-file watchdog; after a timeout or a crash the rest runs in a fresh child.
#include <fmt/format.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <new>
#include <thread>

#include "piglit/piglit.h"

namespace sk::piglit {

namespace {

constexpr std::size_t kMessageBytes = 4096;

struct Header {
  volatile int started = -1;   // index of the file the child is running
  volatile int finished = -1;  // index of the last file whose slot is filled
};

struct Slot {
  int verdict;
  int line;
  int malformed;
  double seconds;
  char message[kMessageBytes];
};

class SharedResults {
 public:
  explicit SharedResults(std::size_t n) {
    bytes_ = sizeof(Header) + sizeof(Slot) * std::max<std::size_t>(n, 1);
    base_ = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (base_ == MAP_FAILED) {
      base_ = nullptr;
      return;
    }
    header_ = new (base_) Header();
    slots_ = reinterpret_cast<Slot*>(static_cast<char*>(base_) + sizeof(Header));
  }
  ~SharedResults() {
    if (base_) munmap(base_, bytes_);
  }
  SharedResults(const SharedResults&) = delete;
  SharedResults& operator=(const SharedResults&) = delete;
  bool ok() const { return base_ != nullptr; }
  Header* header() { return header_; }
  Slot& slot(std::size_t i) { return slots_[i]; }

 private:
  void* base_ = nullptr;
  std::size_t bytes_ = 0;
  Header* header_ = nullptr;
  Slot* slots_ = nullptr;
};

void store(Slot& s, const ShaderTestResult& r) {
  s.verdict = static_cast<int>(r.verdict);
  s.line = r.line;
  s.malformed = r.malformed ? 1 : 0;
  s.seconds = r.seconds;
  std::size_t n = std::min(kMessageBytes - 1, r.message.size());
  std::memcpy(s.message, r.message.data(), n);
  s.message[n] = '\0';
}

void load(const Slot& s, ShaderTestResult* r) {
  r->verdict = static_cast<Verdict>(s.verdict);
  r->line = s.line;
  r->malformed = s.malformed != 0;
  r->seconds = s.seconds;
  r->message = s.message;
}

[[noreturn]] void child(const std::vector<std::filesystem::path>& files, std::size_t first,
                        const PiglitOptions& o, SharedResults& sh) {
  for (std::size_t i = first; i < files.size(); ++i) {
    sh.header()->started = static_cast<int>(i);
    ShaderTestResult r = run_shader_test_here(files[i], o);
    store(sh.slot(i), r);
    sh.header()->finished = static_cast<int>(i);
  }
  std::fflush(nullptr);
  _exit(0);  // no static destructors: the contexts die with the process
}

}  // namespace

std::vector<ShaderTestResult> run_shader_tests(const std::vector<std::filesystem::path>& files,
                                               const PiglitOptions& o) {
  std::vector<ShaderTestResult> out(files.size());
  for (std::size_t i = 0; i < files.size(); ++i) out[i].path = files[i];
  SharedResults sh(files.size());
  if (!sh.ok()) {
    for (auto& r : out) r.message = "cannot allocate shared memory for the results";
    return out;
  }
  std::size_t next = 0;
  while (next < files.size()) {
    sh.header()->started = static_cast<int>(next) - 1;
    sh.header()->finished = static_cast<int>(next) - 1;
    std::fflush(nullptr);
    pid_t pid = fork();
    if (pid < 0) {
      for (std::size_t i = next; i < files.size(); ++i) out[i].message = "fork failed";
      return out;
    }
    if (pid == 0) child(files, next, o, sh);
    int watched = -2;
    auto since = std::chrono::steady_clock::now();
    int status = 0;
    bool exited = false, killed = false;
    std::size_t hung = 0;
    while (true) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      int cur = sh.header()->started;
      auto now = std::chrono::steady_clock::now();
      if (cur != watched) {
        watched = cur;
        since = now;
      }
      if (std::chrono::duration<double>(now - since).count() > o.timeout_seconds) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        killed = true;
        hung = static_cast<std::size_t>(std::max(cur, static_cast<int>(next)));
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    int done_to = sh.header()->finished;
    for (std::size_t i = next; static_cast<int>(i) <= done_to && i < files.size(); ++i)
      load(sh.slot(i), &out[i]);
    if (killed) {
      // The child may have finished the file just before the kill; trust the slot then.
      if (static_cast<int>(hung) > done_to) {
        out[hung].verdict = Verdict::Fail;
        out[hung].timed_out = true;
        out[hung].seconds = o.timeout_seconds;
        out[hung].message = fmt::format(
            "timeout: no result after {:g} s (a shader that never terminates?); killed",
            o.timeout_seconds);
        next = hung + 1;
      } else {
        next = static_cast<std::size_t>(done_to + 1);
      }
      continue;
    }
    if (exited && done_to + 1 < static_cast<int>(files.size())) {
      auto bad = static_cast<std::size_t>(done_to + 1);
      out[bad].verdict = Verdict::Fail;
      out[bad].message = fmt::format(
          "the test process died ({})",
          WIFSIGNALED(status) ? strsignal(WTERMSIG(status)) : fmt::format("exit {}", WEXITSTATUS(status)));
      next = bad + 1;
    } else {
      next = files.size();
    }
  }
  return out;
}

}  // namespace sk::piglit
