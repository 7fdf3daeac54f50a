// A client of the Chrome DevTools protocol over ChromiumProcess's socket: one command at a
// time, each bounded in time. Events that arrive meanwhile are kept only where they say
// something went wrong in the page (console warnings and errors, uncaught exceptions, WebGL's
// own warnings), for the caller to fail the work they came from.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "browser/chromium.h"

namespace sk::browser {

class CdpClient {
 public:
  explicit CdpClient(ChromiumProcess* process) : process_(process) {}

  // Sends `method` (to the page session `session`, or to the browser when empty) and waits at
  // most `seconds` for its reply. True with the reply's "result"; false with *error on a
  // protocol error reply, a timeout (*timed_out set), or a browser that closed the socket.
  bool call(const std::string& method, const nlohmann::json& params, const std::string& session,
            double seconds, nlohmann::json* result, std::string* error, bool* timed_out = nullptr);

  // Console warnings and errors, exceptions and log entries seen since the last call, one
  // line each ("console error: ...", "WebGL: INVALID_OPERATION: ...").
  std::vector<std::string> take_problems();

 private:
  bool send_all(const std::string& text, double deadline, std::string* error, bool* timed_out);
  void note_event(const nlohmann::json& msg);

  ChromiumProcess* process_;
  int next_id_ = 1;
  std::string inbox_;         // bytes read after the last complete message
  std::size_t scanned_ = 0;   // inbox_ holds no NUL before this offset
  std::vector<std::string> problems_;
};

}  // namespace sk::browser
