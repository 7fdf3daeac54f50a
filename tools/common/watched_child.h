// A child process under a watchdog, for the GL work that runs isolated (a shader that never
// terminates, a driver that crashes): the child reports which item it has started in shared
// memory; the parent kills it when that index stands still for too long.
#pragma once
#include <functional>

namespace sk {

struct WatchedChild {
  bool forked = false;  // false: fork failed and nothing ran
  bool killed = false;  // the watchdog killed it (SIGKILL)
  int status = 0;       // waitpid's status
  int started = -1;     // *started when it was last read (at the kill, the item that hung)
};

// Flushes stdio and forks; the child runs `body` and _exits with what it returns. The parent
// polls every 2 ms until the child exits, and kills it once *started has not changed for
// timeout_seconds (the clock restarts at each change).
WatchedChild run_watched_child(const std::function<int()>& body, const volatile int* started,
                               double timeout_seconds);

}  // namespace sk
