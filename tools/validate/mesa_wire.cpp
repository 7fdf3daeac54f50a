#include "validate/mesa_wire.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>

#include "validate/process_heap.h"

namespace sk::mesa_wire {

namespace {

template <class T>
void append_pod(std::string* out, T v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
T read_pod(const std::string& in, std::size_t at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof v);
  return v;
}

bool send_all(int fd, const std::string& bytes) {
  const char* c = bytes.data();
  std::size_t n = bytes.size();
  while (n > 0) {
    ssize_t w = send(fd, c, n, MSG_NOSIGNAL);  // a dead peer is an error, not SIGPIPE
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    c += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

}  // namespace

void append_message(std::string* out, const Message& m) {
  append_pod(out, static_cast<std::uint32_t>(m.size()));
  for (const auto& f : m) {
    append_pod(out, static_cast<std::uint64_t>(f.size()));
    out->append(f);
  }
}

bool take_message(std::string* in, Message* m) {
  std::size_t at = 0;
  if (in->size() < sizeof(std::uint32_t)) return false;
  auto count = read_pod<std::uint32_t>(*in, at);
  at += sizeof count;
  std::vector<std::pair<std::size_t, std::size_t>> fields;  // offset, length
  for (std::uint32_t i = 0; i < count; ++i) {
    if (in->size() - at < sizeof(std::uint64_t)) return false;
    auto len = read_pod<std::uint64_t>(*in, at);
    at += sizeof len;
    if (in->size() - at < len) return false;
    fields.emplace_back(at, static_cast<std::size_t>(len));
    at += static_cast<std::size_t>(len);
  }
  m->clear();
  for (const auto& [off, len] : fields) m->push_back(in->substr(off, len));
  in->erase(0, at);
  return true;
}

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

void child_main(const std::vector<int>& fds, bool count_nir, const std::vector<Target>& prepare) {
  heap_in_huge_pages();
  MesaWorker worker(count_nir);
  for (const Target& t : prepare) worker.prepare(t);
  struct Connection {
    int fd;
    std::string in;
  };
  std::vector<Connection> conns;
  for (int fd : fds) conns.push_back({fd, {}});
  auto drop = [&](std::size_t i) {
    if (i == 0) _exit(0);  // the validator is gone (or said so)
    close(conns[i].fd);
    conns.erase(conns.begin() + static_cast<std::ptrdiff_t>(i));
  };
  for (;;) {
    std::vector<pollfd> pf;
    for (const auto& c : conns) pf.push_back({c.fd, POLLIN, 0});
    if (poll(pf.data(), pf.size(), -1) < 0) {
      if (errno == EINTR) continue;
      _exit(0);
    }
    // Every connection that is ready gets one answer per round; highest index first, so
    // that dropping one keeps the indices of those still to visit.
    for (std::size_t i = pf.size(); i-- > 0;) {
      if (!(pf[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Connection& c = conns[i];
      char buf[65536];
      ssize_t got = recv(c.fd, buf, sizeof buf, MSG_DONTWAIT);
      if (got < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
      if (got <= 0) {
        drop(i);
        continue;
      }
      c.in.append(buf, static_cast<std::size_t>(got));
      bool ok = true;
      for (Message rq; ok && take_message(&c.in, &rq);) {
        if (rq.empty() || rq.size() % 2 == 0) {
          ok = false;
          break;
        }
        std::optional<Target> t = parse_target(rq[0]);
        std::vector<MesaStage> stages;
        for (std::size_t k = 1; k + 1 < rq.size(); k += 2)
          stages.push_back({rq[k] == "v" ? Stage::Vertex : Stage::Fragment, std::move(rq[k + 1])});
        MesaRaw raw;
        if (t) raw = worker.compile(*t, stages);
        else raw.note = "unknown target " + rq[0];
        std::string reply;
        append_message(&reply, encode_raw(raw));
        ok = send_all(c.fd, reply);
      }
      if (!ok) drop(i);
    }
  }
}

}  // namespace sk::mesa_wire
