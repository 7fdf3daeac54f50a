#include "browser/cdp.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace sk::browser {

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int ms_until(double deadline) {
  double left = deadline - now();
  return left <= 0 ? 0 : static_cast<int>(left * 1000) + 1;
}

// The text of a console call's arguments, as the console would print them.
std::string console_text(const nlohmann::json& args) {
  std::string out;
  if (!args.is_array()) return out;
  for (const auto& a : args) {
    std::string part;
    if (a.contains("value")) part = a["value"].is_string() ? a["value"].get<std::string>() : a["value"].dump();
    else if (a.contains("description")) part = a["description"].get<std::string>();
    out += (out.empty() ? "" : " ") + part;
  }
  return out;
}

}  // namespace

bool CdpClient::send_all(const std::string& text, double deadline, std::string* error, bool* timed_out) {
  std::size_t done = 0;
  while (done < text.size()) {
    // MSG_NOSIGNAL: a browser that died gives EPIPE here, never SIGPIPE to us.
    ssize_t n = send(process_->fd(), text.data() + done, text.size() - done, MSG_NOSIGNAL);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{process_->fd(), POLLOUT, 0};
      int r = poll(&p, 1, ms_until(deadline));
      if (r == 0) {
        *error = "the browser stopped reading commands";
        if (timed_out) *timed_out = true;
        return false;
      }
      continue;
    }
    *error = std::string("the browser closed its DevTools socket (") + std::strerror(errno) + ")";
    return false;
  }
  return true;
}

void CdpClient::note_event(const nlohmann::json& m) {
  const std::string method = m.value("method", "");
  const nlohmann::json& p = m.contains("params") ? m["params"] : nlohmann::json::object();
  if (method == "Runtime.consoleAPICalled") {
    std::string type = p.value("type", "");
    if (type == "error" || type == "warning" || type == "assert")
      problems_.push_back("console " + type + ": " + console_text(p.value("args", nlohmann::json::array())));
  } else if (method == "Runtime.exceptionThrown") {
    const auto& d = p.value("exceptionDetails", nlohmann::json::object());
    std::string text = d.value("text", "exception");
    if (d.contains("exception") && d["exception"].contains("description"))
      text += " " + d["exception"]["description"].get<std::string>();
    problems_.push_back(text);
  } else if (method == "Log.entryAdded") {
    const auto& e = p.value("entry", nlohmann::json::object());
    std::string level = e.value("level", "");
    std::string text = e.value("text", "(log entry without text)");
    // ANGLE's performance notes ("GL Driver Message (OpenGL, Performance, ...): GPU stall due
    // to ReadPixels") are advice on speed, not a fault in what was drawn.
    if ((level == "error" || level == "warning") && text.find("GL Driver Message (OpenGL, Performance,") == std::string::npos)
      problems_.push_back(text);
  }
}

bool CdpClient::call(const std::string& method, const nlohmann::json& params, const std::string& session,
                     double seconds, nlohmann::json* result, std::string* error, bool* timed_out) {
  if (timed_out) *timed_out = false;
  const double deadline = now() + seconds;
  const int id = next_id_++;
  nlohmann::json msg = {{"id", id}, {"method", method}, {"params", params}};
  if (!session.empty()) msg["sessionId"] = session;
  std::string text = msg.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  text.push_back('\0');
  if (!send_all(text, deadline, error, timed_out)) return false;
  char buf[1 << 16];
  for (;;) {
    // Every complete message already read: events noted, our reply returned.
    for (std::size_t end; (end = inbox_.find('\0', scanned_)) != std::string::npos;) {
      scanned_ = 0;
      nlohmann::json m = nlohmann::json::parse(inbox_.begin(), inbox_.begin() + static_cast<std::ptrdiff_t>(end),
                                               nullptr, false);
      inbox_.erase(0, end + 1);
      if (m.is_discarded() || !m.is_object()) continue;
      if (!m.contains("id")) {
        note_event(m);
        continue;
      }
      if (!m["id"].is_number_integer() || m["id"].get<int>() != id) continue;  // a late reply
      if (m.contains("error")) {
        *error = method + ": " + m["error"].value("message", m["error"].dump());
        return false;
      }
      *result = m.value("result", nlohmann::json::object());
      return true;
    }
    pollfd p{process_->fd(), POLLIN, 0};
    int r = poll(&p, 1, ms_until(deadline));
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) {
      *error = "no reply from the browser after " + std::to_string(static_cast<int>(seconds)) + " s";
      if (timed_out) *timed_out = true;
      return false;
    }
    scanned_ = inbox_.size();  // no NUL up to here: a long reply is scanned once, not per read
    ssize_t n = read(process_->fd(), buf, sizeof buf);
    if (n > 0) {
      inbox_.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    *error = "the browser closed its DevTools socket (it exited or crashed)";
    return false;
  }
}

std::vector<std::string> CdpClient::take_problems() {
  std::vector<std::string> out;
  out.swap(problems_);
  return out;
}

}  // namespace sk::browser
