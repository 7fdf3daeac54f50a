#include "browser/browser_jobs.h"

#include <fmt/format.h>

#include <cstring>
#include <memory>

#include "browser/cdp.h"
#include "browser/chromium.h"

namespace sk::browser {

extern const char* const kRunnerJs;  // runner.js, embedded by CMake

namespace {

std::string base64(const float* f, std::size_t n) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = reinterpret_cast<const unsigned char*>(f);
  const std::size_t bytes = n * sizeof(float);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes; i += 3) {
    unsigned v = static_cast<unsigned>(b[i]) << 16;
    if (i + 1 < bytes) v |= static_cast<unsigned>(b[i + 1]) << 8;
    if (i + 2 < bytes) v |= b[i + 2];
    out += abc[(v >> 18) & 63];
    out += abc[(v >> 12) & 63];
    out += i + 1 < bytes ? abc[(v >> 6) & 63] : '=';
    out += i + 2 < bytes ? abc[v & 63] : '=';
  }
  return out;
}

bool unbase64(const std::string& s, std::vector<float>* out) {
  auto val = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  if (s.size() % 4) return false;
  std::string bytes;
  bytes.reserve(s.size() / 4 * 3);
  for (std::size_t i = 0; i < s.size(); i += 4) {
    int v[4];
    for (int k = 0; k < 4; ++k) v[k] = s[i + k] == '=' ? 0 : val(s[i + k]);
    if (v[0] < 0 || v[1] < 0 || v[2] < 0 || v[3] < 0) return false;
    unsigned w = (unsigned(v[0]) << 18) | (unsigned(v[1]) << 12) | (unsigned(v[2]) << 6) | unsigned(v[3]);
    bytes += static_cast<char>(w >> 16);
    if (s[i + 2] != '=') bytes += static_cast<char>((w >> 8) & 255);
    if (s[i + 3] != '=') bytes += static_cast<char>(w & 255);
  }
  if (bytes.size() % sizeof(float)) return false;
  out->resize(bytes.size() / sizeof(float));
  std::memcpy(out->data(), bytes.data(), bytes.size());
  return true;
}

// The browser kept between calls: process, protocol client, the page's session.
struct Session {
  std::unique_ptr<ChromiumProcess> process;
  std::unique_ptr<CdpClient> cdp;
  std::string page;  // session id of the page the runner lives in
  void end() {
    cdp.reset();
    if (process) process->end();
    process.reset();
    page.clear();
  }
  ~Session() { end(); }
};

Session& session() {
  static Session s;  // destroyed at exit: the browser never outlives the run
  return s;
}

// Runtime.evaluate of `expr` in the page, its value by value. False with *error when the
// call failed or the script threw.
bool evaluate(Session& s, const std::string& expr, double seconds, nlohmann::json* value, std::string* error,
              bool* timed_out) {
  nlohmann::json r;
  if (!s.cdp->call("Runtime.evaluate", {{"expression", expr}, {"returnByValue", true}}, s.page, seconds, &r, error,
                   timed_out))
    return false;
  if (r.contains("exceptionDetails")) {
    const auto& d = r["exceptionDetails"];
    *error = "the page threw: " + (d.contains("exception") && d["exception"].contains("description")
                                       ? d["exception"]["description"].get<std::string>()
                                       : d.value("text", "an exception"));
    return false;
  }
  *value = r.contains("result") ? r["result"].value("value", nlohmann::json()) : nlohmann::json();
  return true;
}

// Starts the browser and loads the runner into a blank page, unless that is done already.
// A cold start takes ~0.4 s (2 cores); `seconds` bounds each step of it.
bool open(Session& s, double seconds, std::string* error) {
  if (s.process) return true;
  std::string why;
  const std::string bin = find_chromium(&why);
  if (bin.empty()) {
    *error = why;
    return false;
  }
  s.process = ChromiumProcess::start(bin, error);
  if (!s.process) return false;
  s.cdp = std::make_unique<CdpClient>(s.process.get());
  nlohmann::json r, v;
  bool ok = s.cdp->call("Target.createTarget", {{"url", "about:blank"}}, "", seconds, &r, error) &&
            s.cdp->call("Target.attachToTarget", {{"targetId", r.value("targetId", "")}, {"flatten", true}}, "",
                        seconds, &r, error);
  if (ok) s.page = r.value("sessionId", "");
  ok = ok && s.cdp->call("Runtime.enable", nlohmann::json::object(), s.page, seconds, &r, error) &&
       s.cdp->call("Log.enable", nlohmann::json::object(), s.page, seconds, &r, error) &&
       evaluate(s, kRunnerJs, seconds, &v, error, nullptr);
  if (!ok) {
    std::string tail = s.process->log_tail();
    *error = fmt::format("{} did not start as a DevTools client: {}{}", bin, *error,
                         tail.empty() ? "" : "; its log ends: " + tail);
    s.end();
    return false;
  }
  s.cdp->take_problems();  // the blank page's own start-up, before any job
  return true;
}

std::string job_expression(const GpuJob& j, int webgl) {
  nlohmann::json in = nlohmann::json::array();
  for (const auto& t : j.inputs) in.push_back(base64(t.data(), t.size()));
  nlohmann::json job = {{"webgl", webgl}, {"vertex", j.vertex}, {"fragment", j.fragment},
                        {"width", j.width},  {"height", j.height}, {"inputs", std::move(in)}};
  return "sk_run(" + job.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + ")";
}

}  // namespace

void end_browser() { session().end(); }

GpuRunResult run_browser_jobs(std::vector<GpuJob>& jobs, const GpuOptions& o) {
  GpuRunResult r;
  const int webgl = o.context.major;
  if (o.context.profile != gl::Profile::ES || (webgl != 1 && webgl != 2)) {
    r.context_error = "the browser backend runs GLSL ES targets only: 100es in WebGL 1, 300es in WebGL 2";
    return r;
  }
  Session& s = session();
  std::string error;
  nlohmann::json info;
  bool timed_out = false;
  if (!open(s, o.timeout_seconds, &error) ||
      !evaluate(s, fmt::format("sk_info({})", webgl), o.timeout_seconds, &info, &error, &timed_out)) {
    r.context_error = error;
    s.end();
    return r;
  }
  if (!info.is_object() || !info.value("error", "").empty()) {
    r.context_error = info.is_object() ? info.value("error", "") : "sk_info gave no object";
    return r;
  }
  std::string agent = info.value("agent", "");
  auto at = agent.find("Chrome/");
  std::string chrome = at == std::string::npos ? "Chromium" : "Chromium " + agent.substr(at + 7, agent.find(' ', at) - at - 7);
  r.context_ok = true;
  r.renderer = fmt::format("{} ({}, {})", info.value("renderer", ""), info.value("version", ""), chrome);
  for (auto& j : jobs) {
    std::string err;
    if (!s.process && !open(s, o.timeout_seconds, &err)) {  // after a killed job: a fresh browser
      j.error = fmt::format("{}: {}", j.name, err);
      continue;
    }
    s.cdp->take_problems();
    nlohmann::json v;
    if (!evaluate(s, job_expression(j, webgl), o.timeout_seconds, &v, &err, &timed_out)) {
      j.timed_out = timed_out;
      j.error = timed_out ? fmt::format("{}: no result after {:.0f} s (a shader that never terminates?); the "
                                        "browser was killed", j.name, o.timeout_seconds)
                          : fmt::format("{}: {}", j.name, err);
      if (timed_out || !err.starts_with("the page threw")) s.end();  // it may be wedged: start afresh
      continue;
    }
    auto problems = s.cdp->take_problems();
    if (!v.is_object()) {
      j.error = j.name + ": the runner returned no result";
      continue;
    }
    std::string reported;
    for (const auto& p : problems) reported += (reported.empty() ? "" : "; ") + p;
    if (!v.value("ok", false)) {  // the runner's own error (compile log, ...), and what the page logged
      j.error = v.value("error", "failed") + (reported.empty() ? "" : "; the page reported " + reported);
      continue;
    }
    if (!reported.empty()) {
      j.error = fmt::format("{}: the page reported {}", j.name, reported);
      continue;
    }
    const std::size_t want = static_cast<std::size_t>(j.width) * static_cast<std::size_t>(j.height) * 4;
    if (!unbase64(v.value("output", ""), &j.output) || j.output.size() != want) {
      j.output.clear();
      j.error = fmt::format("{}: the page's readback is not {} floats", j.name, want);
      continue;
    }
    j.ok = true;
  }
  return r;
}

}  // namespace sk::browser
