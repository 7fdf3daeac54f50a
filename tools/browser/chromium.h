// Headless Chromium as a child process that speaks the DevTools protocol on a socket (its
// --remote-debugging-pipe: commands in on fd 3, replies out on fd 4, each message ended by a
// NUL). The process gets a fresh profile in a temporary folder; ending it ends every process
// it started and removes that folder. The browser dies with its parent however that ends; a
// folder left by a parent that was killed is removed by the next start (it is unlocked).
#pragma once
#include <sys/types.h>

#include <memory>
#include <string>

namespace sk::browser {

// The browser binary: $SHADEKIT_CHROMIUM, else chromium, chromium-browser or google-chrome
// from PATH. Empty with *why (one line, saying how to get one) when there is none.
std::string find_chromium(std::string* why);

class ChromiumProcess {
 public:
  // Starts `binary` headless with WebGL through ANGLE on SwiftShader. nullptr with *error
  // when it cannot be started (fork, socket, temporary folder).
  static std::unique_ptr<ChromiumProcess> start(const std::string& binary, std::string* error);
  ~ChromiumProcess();
  ChromiumProcess(const ChromiumProcess&) = delete;
  ChromiumProcess& operator=(const ChromiumProcess&) = delete;

  int fd() const { return fd_; }  // our end of the protocol socket (non-blocking)
  // Kills the browser's process group and any process that names its profile folder (a crash
  // handler that left the group), reaps the browser, removes the folder. Idempotent.
  void end();
  // The last lines the browser wrote to stderr (for a message when it stopped answering).
  std::string log_tail() const;

 private:
  ChromiumProcess() = default;
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string dir_;  // temporary folder: profile, home, log
  int lock_fd_ = -1; // dir_ open and flock()ed while this process lives
};

}  // namespace sk::browser
