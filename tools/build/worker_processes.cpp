#include "build/worker_processes.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "validate/process_heap.h"

namespace sk {

namespace {

struct Worker {
  WorkerExit exit;
  int fd = -1;
  bool eof = false, reaped = false;
};

// Kills and waits for whatever is still running when run_worker_processes throws.
struct Reaper {
  std::vector<Worker>& workers;
  ~Reaper() {
    for (auto& w : workers) {
      if (w.fd >= 0) close(w.fd);
      if (w.exit.pid > 0 && !w.reaped) kill(w.exit.pid, SIGKILL), waitpid(w.exit.pid, nullptr, 0);
    }
  }
};

// Reads what is there; false at the end of the pipe.
bool drain(Worker& w) {
  char buf[1 << 16];
  for (;;) {
    ssize_t got = read(w.fd, buf, sizeof buf);
    if (got > 0) {
      w.exit.bytes.append(buf, static_cast<std::size_t>(got));
      continue;
    }
    if (got < 0 && errno == EINTR) continue;
    return got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
  }
}

void reaped(Worker& w, const rusage& u) {
  w.reaped = true;
  w.exit.user_ms = static_cast<double>(u.ru_utime.tv_sec) * 1e3 + static_cast<double>(u.ru_utime.tv_usec) / 1e3;
  w.exit.system_ms = static_cast<double>(u.ru_stime.tv_sec) * 1e3 + static_cast<double>(u.ru_stime.tv_usec) / 1e3;
}

std::runtime_error failure(const char* what) {
  return std::runtime_error(fmt::format("{} ({})", what, std::strerror(errno)));
}

}  // namespace

std::string WorkerExit::how() const {
  if (WIFSIGNALED(status)) return fmt::format("was killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0) return fmt::format("exited with status {}", WEXITSTATUS(status));
  return "";
}

std::vector<WorkerExit> run_worker_processes(std::size_t count, const std::function<void(std::size_t, int)>& body) {
  std::vector<Worker> workers(count);
  Reaper reaper{workers};
  const pid_t parent = getpid();
  for (std::size_t w = 0; w < count; ++w) {
    int p[2];
    if (pipe2(p, O_CLOEXEC) != 0) throw failure("cannot start a build worker");
    fcntl(p[1], F_SETPIPE_SZ, 1 << 20);  // fewer wake-ups; the default 64 KiB works too
    std::fflush(nullptr);
    pid_t pid = fork();
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(5);
      prctl(PR_SET_NAME, "shadekit-build");
      heap_in_huge_pages();
      close(p[0]);
      for (std::size_t k = 0; k < w; ++k) close(workers[k].fd);
      try {
        body(w, p[1]);
      } catch (...) {  // not up through this frame: its Reaper would kill the other workers
      }
      _exit(6);  // body must not return
    }
    close(p[1]);
    if (pid < 0) {
      close(p[0]);
      throw failure("cannot start a build worker");
    }
    fcntl(p[0], F_SETFL, O_NONBLOCK);
    workers[w].exit.pid = pid;
    workers[w].fd = p[0];
  }
  for (;;) {
    std::vector<pollfd> pf;
    std::vector<Worker*> polled;
    for (auto& w : workers)
      if (!w.eof) pf.push_back({w.fd, POLLIN, 0}), polled.push_back(&w);
    if (pf.empty()) {  // every pipe ended: the workers have exited, or are about to
      for (auto& w : workers) {
        rusage u{};
        if (!w.reaped && wait4(w.exit.pid, &w.exit.status, 0, &u) >= 0) reaped(w, u);
        w.reaped = true;
      }
      break;
    }
    // A timeout, to notice a worker gone whose pipe a child of its own still holds.
    if (poll(pf.data(), pf.size(), 50) < 0 && errno != EINTR) throw failure("cannot read from the build workers");
    for (std::size_t k = 0; k < pf.size(); ++k)
      if (pf[k].revents) polled[k]->eof = !drain(*polled[k]);
    for (auto& w : workers) {
      if (w.reaped) continue;
      rusage u{};
      pid_t r = wait4(w.exit.pid, &w.exit.status, WNOHANG, &u);
      if (r == w.exit.pid) reaped(w, u);
      if (r < 0 && errno == ECHILD) w.reaped = true;  // SIGCHLD ignored: no status
      if (w.reaped && !w.eof) drain(w), w.eof = true;
    }
  }
  std::vector<WorkerExit> out;
  for (auto& w : workers) out.push_back(std::move(w.exit));
  return out;
}

void write_record(int fd, const std::string& bytes) {
  auto len = static_cast<std::uint32_t>(bytes.size());
  std::string framed(reinterpret_cast<const char*>(&len), sizeof len);
  framed += bytes;
  const char* p = framed.data();
  std::size_t n = framed.size();
  while (n > 0) {
    ssize_t w = write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) _exit(4);  // the parent is gone
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

bool next_record(const std::string& bytes, std::size_t* at, std::string_view* record) {
  std::uint32_t len = 0;
  if (bytes.size() - *at < sizeof len) return false;
  std::memcpy(&len, bytes.data() + *at, sizeof len);
  if (bytes.size() - *at - sizeof len < len) return false;
  *record = std::string_view(bytes.data() + *at + sizeof len, len);
  *at += sizeof len + len;
  return true;
}

}  // namespace sk
