#include "validate/mesa_check.h"

#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>

#include "gl/context.h"
#include "validate/compiler_log.h"
#include "validate/mesa_worker.h"

namespace sk {

namespace {

using Clock = std::chrono::steady_clock;
using Message = std::vector<std::string>;

// Framing on a stream socket: u32 field count, then per field a u64 length and the bytes.
bool send_all(int fd, const void* p, std::size_t n) {
  const char* c = static_cast<const char*>(p);
  while (n > 0) {
    ssize_t w = send(fd, c, n, MSG_NOSIGNAL);  // a dead peer is an error, not SIGPIPE
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    c += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool send_message(int fd, const Message& m) {
  auto count = static_cast<std::uint32_t>(m.size());
  if (!send_all(fd, &count, sizeof count)) return false;
  for (const auto& f : m) {
    auto len = static_cast<std::uint64_t>(f.size());
    if (!send_all(fd, &len, sizeof len) || !send_all(fd, f.data(), f.size())) return false;
  }
  return true;
}

// deadline: none (wait forever) when empty. False on end of stream, error or timeout.
bool recv_all(int fd, void* p, std::size_t n, const std::optional<Clock::time_point>& deadline, bool* timed_out) {
  char* c = static_cast<char*>(p);
  while (n > 0) {
    int wait_ms = -1;
    if (deadline) {
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
      if (left <= 0) return *timed_out = true, false;
      wait_ms = static_cast<int>(std::min<long long>(left, 1 << 30));
    }
    pollfd pf{fd, POLLIN, 0};
    int r = poll(&pf, 1, wait_ms);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return false;
    if (r == 0) return *timed_out = true, false;
    ssize_t got = recv(fd, c, n, 0);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    c += got;
    n -= static_cast<std::size_t>(got);
  }
  return true;
}

bool recv_message(int fd, Message* m, const std::optional<Clock::time_point>& deadline, bool* timed_out) {
  std::uint32_t count = 0;
  if (!recv_all(fd, &count, sizeof count, deadline, timed_out)) return false;
  m->assign(count, {});
  for (auto& f : *m) {
    std::uint64_t len = 0;
    if (!recv_all(fd, &len, sizeof len, deadline, timed_out)) return false;
    f.resize(len);
    if (len && !recv_all(fd, f.data(), len, deadline, timed_out)) return false;
  }
  return true;
}

// Request: target, then stage ("v"/"f") and text per stage. Response: status, note, renderer,
// failure, link log, then a compile log and a NIR count per stage.
Message encode_request(const Target& t, const std::vector<MesaStage>& stages) {
  Message m = {t.name()};
  for (const auto& s : stages) {
    m.push_back(s.stage == Stage::Vertex ? "v" : "f");
    m.push_back(s.text);
  }
  return m;
}

Message encode_raw(const MesaRaw& r) {
  Message m = {std::to_string(static_cast<int>(r.status)), r.note, r.renderer, r.failure, r.link_log};
  for (std::size_t i = 0; i < r.compile_logs.size() || i < r.nir_instructions.size(); ++i) {
    m.push_back(i < r.compile_logs.size() ? r.compile_logs[i] : "");
    m.push_back(std::to_string(i < r.nir_instructions.size() ? r.nir_instructions[i] : -1));
  }
  return m;
}

bool decode_raw(const Message& m, MesaRaw* r) {
  if (m.size() < 5 || (m.size() - 5) % 2) return false;
  r->status = static_cast<Check>(std::stoi(m[0]));
  r->note = m[1];
  r->renderer = m[2];
  r->failure = m[3];
  r->link_log = m[4];
  for (std::size_t i = 5; i < m.size(); i += 2) {
    r->compile_logs.push_back(m[i]);
    r->nir_instructions.push_back(std::stol(m[i + 1]));
  }
  return true;
}

[[noreturn]] void child_main(int fd, bool count_nir, const std::vector<Target>& prepare) {
  MesaWorker worker(count_nir);
  for (const Target& t : prepare) worker.prepare(t);
  for (Message rq;;) {
    bool timed_out = false;
    if (!recv_message(fd, &rq, std::nullopt, &timed_out) || rq.empty() || rq.size() % 2 == 0) _exit(0);
    std::optional<Target> t = parse_target(rq[0]);
    std::vector<MesaStage> stages;
    for (std::size_t i = 1; i + 1 < rq.size(); i += 2)
      stages.push_back({rq[i] == "v" ? Stage::Vertex : Stage::Fragment, rq[i + 1]});
    MesaRaw raw;
    if (t) raw = worker.compile(*t, stages);
    else raw.note = "unknown target " + rq[0];
    if (!send_message(fd, encode_raw(raw))) _exit(0);
  }
}

}  // namespace

struct MesaValidator::Child {
  pid_t pid = -1;
  int fd = -1;
  std::unique_ptr<MesaWorker> in_process;  // when this process already has a GL context

  void stop(bool kill_now) {
    if (fd >= 0) close(fd);  // the child reads the end of the stream and exits
    fd = -1;
    if (pid <= 0) return;
    if (kill_now) kill(pid, SIGKILL);
    for (int i = 0; i < 2000; ++i) {  // up to 2 s, then kill; polled by the millisecond, as
      int st = 0;                      // a child that reads the end of its stream exits at once
      if (waitpid(pid, &st, WNOHANG) == pid) return void(pid = -1);
      usleep(1000);
    }
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    pid = -1;
  }
  ~Child() { stop(false); }
};

MesaValidator::MesaValidator(MesaOptions o) : options_(o) {}
MesaValidator::~MesaValidator() = default;

bool MesaValidator::isolated() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !child_ || !child_->in_process;
}

int MesaValidator::worker_pid() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return child_ ? static_cast<int>(child_->pid) : -1;
}

bool MesaValidator::start(std::string* why, const std::vector<Target>& prepare) {
  std::lock_guard<std::mutex> lock(mutex_);
  return start_locked(why, prepare);
}

bool MesaValidator::start_locked(std::string* why, const std::vector<Target>& prepare) {
  if (!child_) child_ = std::make_unique<Child>();
  Child& c = *child_;
  if (!c.in_process && c.pid < 0 && gl::process_has_context()) c.in_process = std::make_unique<MesaWorker>(false);
  if (c.in_process || c.pid >= 0) return true;
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    *why = fmt::format("cannot start the Mesa validator ({})", std::strerror(errno));
    return false;
  }
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid == 0) {
    close(sv[0]);
    child_main(sv[1], options_.count_nir, prepare);
  }
  close(sv[1]);
  if (pid < 0) {
    close(sv[0]);
    *why = fmt::format("cannot start the Mesa validator ({})", std::strerror(errno));
    return false;
  }
  c.pid = pid;
  c.fd = sv[0];
  return true;
}

MesaOutcome MesaValidator::validate(const Target& t, const std::vector<StageText>& stages) {
  std::lock_guard<std::mutex> lock(mutex_);
  MesaOutcome out;
  std::vector<MesaStage> ms;
  for (const auto& st : stages) ms.push_back({st.stage, *st.text});
  if (!child_) child_ = std::make_unique<Child>();
  Child& c = *child_;
  MesaRaw raw;
  if (!c.in_process && c.pid < 0 && gl::process_has_context()) c.in_process = std::make_unique<MesaWorker>(false);
  if (c.in_process) {
    raw = c.in_process->compile(t, ms);
  } else {
    if (c.pid < 0 && !start_locked(&out.note, {})) return out;
    Message reply;
    bool timed_out = false;
    auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<long long>(options_.timeout_seconds * 1000));
    if (!send_message(c.fd, encode_request(t, ms)) || !recv_message(c.fd, &reply, deadline, &timed_out) ||
        !decode_raw(reply, &raw)) {
      c.stop(timed_out);
      std::string what = timed_out ? fmt::format("did not answer within {} s (killed)", options_.timeout_seconds)
                                   : "stopped (crashed or killed)";
      out.status = Check::Fail;
      out.diags.push_back({stages.back().label, 0, 0, Severity::Error,
                           fmt::format("Mesa's compiler {} while building this program", what), "mesa"});
      return out;  // the next program starts a fresh child
    }
  }
  out.nir_instructions = raw.nir_instructions;
  out.note = raw.note;
  if (!raw.renderer.empty()) renderer_ = raw.renderer;
  out.renderer = raw.renderer;
  if (raw.status == Check::Skipped) return out;
  for (std::size_t i = 0; i < stages.size() && i < raw.compile_logs.size(); ++i) {
    auto d = parse_mesa_log(raw.compile_logs[i], stages[i].map, stages[i].label);
    out.diags.insert(out.diags.end(), d.begin(), d.end());
  }
  if (!raw.link_log.empty()) {
    auto d = parse_mesa_log(raw.link_log, nullptr, stages.back().label);
    for (auto& x : d) x.message = "link: " + x.message;
    out.diags.insert(out.diags.end(), d.begin(), d.end());
  }
  out.status = raw.status;
  bool ok = raw.status == Check::Pass;
  if (!ok && !has_errors(out.diags))
    out.diags.push_back({stages.back().label, 0, 0, Severity::Error,
                         fmt::format("Mesa rejects the program ({})", raw.failure), "mesa"});
  // Warnings and notes from a successful build stay; bare notes of a failed one become errors.
  if (!ok)
    for (auto& d : out.diags)
      if (d.severity == Severity::Note) d.severity = Severity::Error;
  return out;
}

}  // namespace sk
