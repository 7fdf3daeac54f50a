#include "common/watched_child.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

namespace sk {

WatchedChild run_watched_child(const std::function<int()>& body, const volatile int* started,
                               double timeout_seconds) {
  WatchedChild c;
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid < 0) return c;
  if (pid == 0) _exit(body());
  c.forked = true;
  int watched = -2;
  auto since = std::chrono::steady_clock::now();
  while (waitpid(pid, &c.status, WNOHANG) != pid) {
    c.started = *started;
    if (c.started != watched) {
      watched = c.started;
      since = std::chrono::steady_clock::now();
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count() > timeout_seconds) {
      kill(pid, SIGKILL);
      waitpid(pid, &c.status, 0);
      c.killed = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return c;
}

}  // namespace sk
