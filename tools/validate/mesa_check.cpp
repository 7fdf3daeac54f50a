#include "validate/mesa_check.h"

#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>

#include "gl/context.h"
#include "validate/compiler_log.h"
#include "validate/mesa_wire.h"
#include "validate/mesa_worker.h"

namespace sk {

namespace {

using Clock = std::chrono::steady_clock;
using mesa_wire::Message;

// Requests are queued here rather than block the caller: room for a whole build's worth.
void widen_send_buffer(int fd) {
  int bytes = 4 << 20;  // capped by net.core.wmem_max
  setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &bytes, sizeof bytes);
}

}  // namespace

struct MesaValidator::Pending {
  Ticket ticket;
  std::vector<std::string> labels;  // per stage
  std::vector<const LineMap*> maps;
  std::string request;  // framed, to send again to a fresh child
};

struct MesaValidator::Child {
  pid_t pid = -1;         // the child this process waits for; -1 when none (or not ours)
  int fd = -1;            // its socket, or a channel to another process's child (attach)
  std::string out, in;    // request bytes not yet sent, reply bytes not yet decoded
  bool broken = false;    // the socket failed or reached its end
  std::deque<Pending> pending;  // sent or queued, unanswered, in order
  std::map<Ticket, MesaOutcome> done;
  std::unique_ptr<MesaWorker> in_process;  // when this process already has a GL context

  void stop(bool kill_now) {
    if (fd >= 0) close(fd);  // the child reads the end of the stream and exits
    fd = -1;
    out.clear();
    in.clear();
    broken = false;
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

MesaValidator::Child& MesaValidator::child_locked() {
  if (!child_) child_ = std::make_unique<Child>();
  Child& c = *child_;
  if (!c.in_process && c.fd < 0 && gl::process_has_context()) c.in_process = std::make_unique<MesaWorker>(false);
  return c;
}

bool MesaValidator::isolated() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !child_ || !child_->in_process;
}

int MesaValidator::worker_pid() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return child_ ? static_cast<int>(child_->pid) : -1;
}

bool MesaValidator::started() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return child_ && (child_->in_process || child_->fd >= 0);
}

bool MesaValidator::start(std::string* why, const std::vector<Target>& prepare, int channels,
                          std::vector<int>* channel_fds) {
  std::lock_guard<std::mutex> lock(mutex_);
  return start_locked(why, prepare, channels, channel_fds);
}

bool MesaValidator::start_locked(std::string* why, const std::vector<Target>& prepare, int channels,
                                 std::vector<int>* channel_fds) {
  Child& c = child_locked();
  if (c.in_process || c.fd >= 0) return true;
  // [0] stays here (or goes to the process that attaches), [1] goes to the child.
  std::vector<std::array<int, 2>> socks(static_cast<std::size_t>(1 + std::max(channels, 0)));
  for (std::size_t i = 0; i < socks.size(); ++i) {
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, socks[i].data()) == 0) continue;
    *why = fmt::format("cannot start the Mesa validator ({})", std::strerror(errno));
    for (std::size_t k = 0; k < i; ++k) close(socks[k][0]), close(socks[k][1]);
    return false;
  }
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid == 0) {
    std::vector<int> fds;
    for (auto& s : socks) close(s[0]), fds.push_back(s[1]);
    mesa_wire::child_main(fds, options_.count_nir, prepare);
  }
  for (auto& s : socks) close(s[1]);
  if (pid < 0) {
    for (auto& s : socks) close(s[0]);
    *why = fmt::format("cannot start the Mesa validator ({})", std::strerror(errno));
    return false;
  }
  c.pid = pid;
  c.fd = socks[0][0];
  widen_send_buffer(c.fd);
  for (std::size_t i = 1; i < socks.size(); ++i) {
    widen_send_buffer(socks[i][0]);
    if (channel_fds) channel_fds->push_back(socks[i][0]);
    else close(socks[i][0]);
  }
  return true;
}

std::unique_ptr<MesaValidator> MesaValidator::attach(int channel_fd, MesaOptions o) {
  auto v = std::make_unique<MesaValidator>(o);
  v->child_ = std::make_unique<Child>();
  v->child_->fd = channel_fd;  // pid -1: the child is not ours to wait for
  return v;
}

void MesaValidator::forget_child() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!child_) return;
  child_->pid = -1;
  child_->stop(false);
  child_->pending.clear();
}

MesaValidator::Ticket MesaValidator::submit(const Target& t, const std::vector<StageText>& stages) {
  std::lock_guard<std::mutex> lock(mutex_);
  Child& c = child_locked();
  Ticket id = next_ticket_++;
  std::vector<MesaStage> ms;
  for (const auto& st : stages) ms.push_back({st.stage, *st.text});
  Pending p{id, {}, {}, {}};
  for (const auto& st : stages) p.labels.push_back(st.label), p.maps.push_back(st.map);
  if (c.in_process) {
    c.done[id] = outcome_locked(p, c.in_process->compile(t, ms));
    return id;
  }
  if (c.fd < 0) {
    MesaOutcome none;
    if (!start_locked(&none.note, {})) return c.done[id] = std::move(none), id;
  }
  mesa_wire::append_message(&p.request, mesa_wire::encode_request(t, ms));
  c.out += p.request;
  c.pending.push_back(std::move(p));
  pump_locked(0);
  return id;
}

MesaOutcome MesaValidator::validate(const Target& t, const std::vector<StageText>& stages) {
  return result(submit(t, stages));
}

MesaOutcome MesaValidator::result(Ticket ticket) {
  std::lock_guard<std::mutex> lock(mutex_);
  Child& c = child_locked();
  auto wait = std::chrono::milliseconds(static_cast<long long>(options_.timeout_seconds * 1000));
  auto deadline = Clock::now() + wait;  // for the next answer: the driver's time per program
  while (!c.done.count(ticket)) {
    bool known = std::any_of(c.pending.begin(), c.pending.end(), [&](const Pending& p) { return p.ticket == ticket; });
    if (!known) return MesaOutcome{Check::Skipped, "no such Mesa request", {}, {}, {}};
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (c.broken || c.fd < 0 || left <= 0) {
      fail_front_locked(!c.broken && c.fd >= 0);
      deadline = Clock::now() + wait;
      continue;
    }
    std::size_t before = c.pending.size();
    pump_locked(static_cast<int>(std::min<long long>(left, 1 << 30)));
    if (c.pending.size() != before) deadline = Clock::now() + wait;
  }
  MesaOutcome out = std::move(c.done[ticket]);
  c.done.erase(ticket);
  return out;
}

// One round on the socket: send what fits, read what came, decode the whole answers.
void MesaValidator::pump_locked(int wait_ms) {
  Child& c = *child_;
  if (c.fd < 0 || c.broken) return;
  pollfd pf{c.fd, static_cast<short>(POLLIN | (c.out.empty() ? 0 : POLLOUT)), 0};
  int r = poll(&pf, 1, wait_ms);
  if (r < 0 && errno != EINTR) c.broken = true;
  if (r <= 0) return;
  if ((pf.revents & POLLOUT) && !c.out.empty()) {
    ssize_t w = send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (w > 0) c.out.erase(0, static_cast<std::size_t>(w));
    else if (w < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) c.broken = true;
  }
  if (pf.revents & (POLLIN | POLLHUP | POLLERR)) {
    char buf[65536];
    for (;;) {
      ssize_t got = recv(c.fd, buf, sizeof buf, MSG_DONTWAIT);
      if (got > 0) {
        c.in.append(buf, static_cast<std::size_t>(got));
        continue;
      }
      if (got == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) c.broken = true;
      break;
    }
  }
  for (Message m; mesa_wire::take_message(&c.in, &m);) {
    MesaRaw raw;
    if (c.pending.empty() || !mesa_wire::decode_raw(m, &raw)) {
      c.broken = true;
      return;
    }
    Pending p = std::move(c.pending.front());
    c.pending.pop_front();
    c.done[p.ticket] = outcome_locked(p, raw);
  }
}

// The child stopped or did not answer: the oldest open request gets the blame, as the one it
// was compiling, and those after it go to a fresh child.
void MesaValidator::fail_front_locked(bool timed_out) {
  Child& c = *child_;
  Pending front = std::move(c.pending.front());
  c.pending.pop_front();
  std::string what = timed_out ? fmt::format("did not answer within {} s (killed)", options_.timeout_seconds)
                               : "stopped (crashed or killed)";
  MesaOutcome out;
  out.status = Check::Fail;
  out.diags.push_back({front.labels.empty() ? std::string() : front.labels.back(), 0, 0, Severity::Error,
                       fmt::format("Mesa's compiler {} while building this program", what), "mesa"});
  c.done[front.ticket] = std::move(out);
  std::deque<Pending> rest = std::move(c.pending);
  c.pending.clear();
  c.stop(timed_out);
  if (rest.empty()) return;  // the next program starts a fresh child
  MesaOutcome none;
  bool fresh = start_locked(&none.note, {});
  for (auto& p : rest) {
    if (!fresh) {
      c.done[p.ticket] = none;
      continue;
    }
    c.out += p.request;
    c.pending.push_back(std::move(p));
  }
}

MesaOutcome MesaValidator::outcome_locked(const Pending& p, const MesaRaw& raw) {
  MesaOutcome out;
  out.nir_instructions = raw.nir_instructions;
  out.note = raw.note;
  if (!raw.renderer.empty()) renderer_ = raw.renderer;
  out.renderer = raw.renderer;
  if (raw.status == Check::Skipped) return out;
  const std::string label = p.labels.empty() ? std::string() : p.labels.back();
  for (std::size_t i = 0; i < p.labels.size() && i < raw.compile_logs.size(); ++i) {
    auto d = parse_mesa_log(raw.compile_logs[i], p.maps[i], p.labels[i]);
    out.diags.insert(out.diags.end(), d.begin(), d.end());
  }
  if (!raw.link_log.empty()) {
    auto d = parse_mesa_log(raw.link_log, nullptr, label);
    for (auto& x : d) x.message = "link: " + x.message;
    out.diags.insert(out.diags.end(), d.begin(), d.end());
  }
  out.status = raw.status;
  bool ok = raw.status == Check::Pass;
  if (!ok && !has_errors(out.diags))
    out.diags.push_back({label, 0, 0, Severity::Error, fmt::format("Mesa rejects the program ({})", raw.failure), "mesa"});
  // Warnings and notes from a successful build stay; bare notes of a failed one become errors.
  if (!ok)
    for (auto& d : out.diags)
      if (d.severity == Severity::Note) d.severity = Severity::Error;
  return out;
}

}  // namespace sk
