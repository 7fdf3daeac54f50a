#include "build/process_build.h"

#include <fmt/format.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

#include "build/build_wire.h"
#include "build/program_outputs.h"
#include "build/worker_processes.h"
#include "validate/glslang_check.h"
#include "validate/mesa_check.h"

namespace sk {

namespace {

using Clock = std::chrono::steady_clock;

enum Record : std::uint32_t { kJob = 1, kVulkan = 2, kException = 3, kUnit = 4, kEnd = 9 };

bool single_threaded() {
  std::error_code ec;
  std::size_t n = 0;
  for (auto it = std::filesystem::directory_iterator("/proc/self/task", ec); !ec && it != decltype(it)(); ++it) ++n;
#if defined(__SANITIZE_THREAD__)
  if (n == 2) n = 1;  // ThreadSanitizer's own background thread, which its fork() handles
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
  if (n == 2) n = 1;
#endif
#endif
  return n == 1;
}

// Estimated CPU ms of a unit, for the order: glslang's built-in tables, then each job (fitted
// to SHADEKIT_BUILD_TRACE=1 on the 2-core build machine, glslang 12, heap in huge pages: 450
// 160 ms, its Vulkan SPIR-V 170, 330 80, 300es 45, 120 and 100es 40, for 5 jobs each).
double table_ms(const Target& t, bool vulkan) {
  if (vulkan) return 140;
  if (t.es) return t.version >= 310 ? 40 : t.version >= 300 ? 15 : 8;
  return t.version >= 430 ? 130 : t.version >= 400 ? 100 : t.version >= 150 ? 50 : 10;
}
constexpr double kJobMs = 6, kVulkanJobMs = 6;

build_wire::Out record(Record kind, std::size_t index) {
  build_wire::Out o;
  o.u32(kind);
  o.u32(static_cast<std::uint32_t>(index));
  return o;
}

void send(int fd, build_wire::Out& r) { write_record(fd, r.bytes()); }

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double cpu_ms() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
}

// SHADEKIT_BUILD_TRACE: the Mesa child's CPU time so far, from /proc.
void trace_mesa_child(int pid) {
  std::FILE* f = std::fopen(fmt::format("/proc/{}/stat", pid).c_str(), "r");
  unsigned long ut = 0, st = 0;
  if (f && std::fscanf(f, "%*d %*s %*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %lu %lu", &ut, &st) == 2)
    std::fprintf(stderr, "Mesa child: %.1f ms user, %.1f ms system\n", static_cast<double>(ut) * 1e3 / sysconf(_SC_CLK_TCK),
                 static_cast<double>(st) * 1e3 / sysconf(_SC_CLK_TCK));
  if (f) std::fclose(f);
}

}  // namespace

bool build_on_processes(const BuildOptions& opts) {
  static std::atomic<bool> first{true};
  const char* env = std::getenv("SHADEKIT_BUILD_WORKERS");
  std::string choice = env ? env : "";
  if (choice == "threads" || !single_threaded()) return false;
  if (choice != "processes" && (!first.load() || (opts.mesa && opts.mesa->started()))) return false;
  first = false;
  return true;
}

ProcessBuild::ProcessBuild(int workers, const std::vector<BuildJob>& jobs, bool spirv, const OutputOptions& o,
                           MesaValidator* mesa)
    : spirv_(spirv), outputs_(o), vulkan_apart_(!o.strip), mesa_(mesa) {
  const char* fault = std::getenv("SHADEKIT_BUILD_WORKER_FAULT");
  fault_on_unit_ = fault && std::string(fault) == "kill";
  for (const auto& j : jobs) {
    const Target& t = j.pb.target;
    auto find = [&](bool vulkan) {
      return std::find_if(units_.begin(), units_.end(), [&](const Unit& u) { return u.target == t && u.vulkan == vulkan; });
    };
    if (find(false) == units_.end()) {
      double cost = table_ms(t, false) + (spirv && !t.es && t.version >= 330 ? table_ms(t, true) : 0);
      bool vulkan = o.vulkan && t.vulkan_spirv() && t.uniform_blocks();
      if (vulkan && !vulkan_apart_) cost += table_ms(t, true);
      units_.push_back({t, false, cost});
      if (vulkan && vulkan_apart_) units_.push_back({t, true, table_ms(t, true)});
    }
    find(false)->cost += kJobMs;
    if (auto v = find(true); v != units_.end()) v->cost += kVulkanJobMs;
  }
  std::stable_sort(units_.begin(), units_.end(), [](const Unit& a, const Unit& b) { return a.cost > b.cost; });
  workers_ = std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(workers), units_.size()));
  if (mesa_ && !mesa_->started()) {
    std::vector<Target> prepare;  // the contexts in the order the units need them
    for (const auto& u : units_)
      if (!u.vulkan) prepare.push_back(u.target);
    std::string why;
    mesa_->start(&why, prepare, static_cast<int>(workers_), &channels_);  // a failure shows on the first validation
  }
  next_unit_ = mmap(nullptr, sizeof(std::atomic<unsigned>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (next_unit_ == MAP_FAILED) next_unit_ = nullptr;
  else new (next_unit_) std::atomic<unsigned>(0);
}

ProcessBuild::~ProcessBuild() {
  for (int fd : channels_)
    if (fd >= 0) close(fd);
  if (next_unit_) munmap(next_unit_, sizeof(std::atomic<unsigned>));
}

bool ProcessBuild::wants_vulkan(const ProgramBuild& pb) const {
  // finish_program's order: the Vulkan SPIR-V comes last, after a reflection that did not fail.
  return vulkan_apart_ && outputs_.vulkan && pb.target.vulkan_spirv() && pb.target.uniform_blocks() &&
         pb.glslang == Check::Pass && pb.mesa != Check::Fail &&
         (!(outputs_.reflection || outputs_.header) || pb.reflection.has_value());
}

void ProcessBuild::run_unit(const Unit& u, std::vector<BuildJob>& jobs, MesaValidator* mesa, int out_fd) {
  std::vector<std::size_t> mine;  // every job of the target: each gets its record
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (jobs[i].pb.target == u.target && (!u.vulkan || jobs[i].generated)) mine.push_back(i);
  OutputOptions o = outputs_;
  if (vulkan_apart_) o.vulkan = false;
  std::map<std::size_t, MesaValidator::Ticket> tickets;
  if (mesa && !u.vulkan)
    for (std::size_t i : mine)
      if (jobs[i].generated) tickets[i] = mesa->submit(jobs[i].pb.target, stage_texts(jobs[i].pb));
  for (std::size_t i : mine) {
    BuildJob& j = jobs[i];
    std::size_t from = j.diags.size();
    auto start = Clock::now();
    try {
      if (u.vulkan) {
        std::vector<std::vector<std::uint32_t>> words;
        std::vector<Diagnostic> d;
        glslang_vulkan_spirv(j.pb.target, stage_texts(j.pb), &words, &d);
        build_wire::Out r = record(kVulkan, i);
        r.f64(ms_since(start));
        build_wire::put_diags(r, d);
        build_wire::put_words(r, words);
        send(out_fd, r);
        continue;
      }
      auto t = tickets.find(i);
      if (t != tickets.end()) run_build_job_ahead(j, spirv_, o, mesa, t->second);
      else run_build_job(j, spirv_, o, mesa);
    } catch (const std::exception& e) {
      build_wire::Out r = record(kException, i);
      r.str(e.what());
      send(out_fd, r);
      continue;
    }
    build_wire::Out r = record(kJob, i);
    r.u32(wants_vulkan(j.pb) ? 1 : 0);
    build_wire::put_result(r, j.pb, j.diags, from);
    send(out_fd, r);
  }
}

void ProcessBuild::worker_main(std::size_t w, int out_fd, std::vector<BuildJob>& jobs) {
  if (mesa_) mesa_->forget_child();  // the parent's socket; this worker has a channel
  for (std::size_t k = 0; k < channels_.size(); ++k)
    if (k != w) close(channels_[k]);
  std::unique_ptr<MesaValidator> mesa;
  if (mesa_) mesa = MesaValidator::attach(w < channels_.size() ? channels_[w] : -1, mesa_->options());
  auto* next = static_cast<std::atomic<unsigned>*>(next_unit_);
  auto start = Clock::now();
  for (unsigned u; (u = next->fetch_add(1)) < units_.size();) {
    double begin = ms_since(start), cpu = cpu_ms();
    // For the test of a worker that dies mid-build (tests/foundation/parallel_build_test.cpp).
    if (w == 0 && fault_on_unit_) raise(SIGKILL);
    run_unit(units_[u], jobs, mesa.get(), out_fd);
    build_wire::Out r = record(kUnit, u);
    for (double v : {begin, ms_since(start), cpu_ms() - cpu}) r.f64(v);
    send(out_fd, r);
  }
  build_wire::Out end = record(kEnd, 0);
  send(out_fd, end);
  mesa.reset();  // closes the channel (and stops a Mesa child of its own, if it needed one)
  _exit(0);
}

void ProcessBuild::run(std::vector<BuildJob>& jobs, const std::string& label, std::vector<Diagnostic>* diags) {
  if (!next_unit_) throw std::runtime_error(fmt::format("cannot share memory with build workers ({})", std::strerror(errno)));
  auto forked = Clock::now();
  std::vector<WorkerExit> exits;
  try {
    exits = run_worker_processes(workers_, [&](std::size_t w, int fd) { worker_main(w, fd, jobs); });
  } catch (...) {
    for (int& fd : channels_) close(fd), fd = -1;
    throw;
  }
  for (int& fd : channels_) close(fd), fd = -1;  // (the workers have theirs since they started)
  const bool trace = std::getenv("SHADEKIT_BUILD_TRACE") != nullptr;
  // The records, into the jobs; the Vulkan parts wait for their job's.
  std::vector<char> got(jobs.size(), 0), wants(jobs.size(), 0), got_vulkan(jobs.size(), 0);
  std::map<std::size_t, std::string> exceptions;
  std::map<std::size_t, std::pair<double, std::vector<Diagnostic>>> vulkan_diags;
  std::map<std::size_t, std::vector<std::vector<std::uint32_t>>> vulkan_words;
  std::vector<std::string> failures;
  for (const auto& w : exits) {
    bool ended = false;
    std::size_t at = 0;
    for (std::string_view rec; !ended && next_record(w.bytes, &at, &rec);) {
      build_wire::In in(rec.data(), rec.size());
      auto kind = in.u32();
      std::size_t i = in.u32();
      if (kind == kEnd) ended = true;
      if (kind != kEnd && i >= (kind == kUnit ? units_.size() : jobs.size())) break;
      if (kind == kJob) {
        wants[i] = in.u32() != 0;
        got[i] = build_wire::get_result(in, &jobs[i].pb, &jobs[i].diags);
      } else if (kind == kVulkan) {
        double ms = in.f64();
        vulkan_diags[i] = {ms, build_wire::get_diags(in)};
        vulkan_words[i] = build_wire::get_words(in);
        got_vulkan[i] = in.ok();
      } else if (kind == kException) {
        exceptions[i] = in.str();
      } else if (kind == kUnit && trace) {
        double begin = in.f64(), end = in.f64(), cpu = in.f64();
        std::fprintf(stderr, "build worker %d: %s%s from %.1f to %.1f ms after the fork, %.1f ms CPU\n", w.pid,
                     units_[i].target.name().c_str(), units_[i].vulkan ? " (Vulkan)" : "", begin, end, cpu);
      }
    }
    if (trace) std::fprintf(stderr, "build worker %d: %.1f ms user, %.1f ms system\n", w.pid, w.user_ms, w.system_ms);
    std::string how = w.how();
    if (how.empty() && !ended) how = "stopped without sending all its results";
    if (!how.empty()) failures.push_back(fmt::format("a build worker (process {}) {}", w.pid, how));
  }
  if (trace) {
    std::fprintf(stderr, "build workers: %.1f ms from the first fork; this process %.1f ms CPU so far\n",
                 ms_since(forked), cpu_ms());
    if (mesa_ && mesa_->worker_pid() > 0) trace_mesa_child(mesa_->worker_pid());
  }
  std::string missing;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    ProgramBuild& pb = jobs[i].pb;
    if (got[i] && wants[i] && got_vulkan[i]) {
      auto& [ms, d] = vulkan_diags[i];
      jobs[i].diags.insert(jobs[i].diags.end(), d.begin(), d.end());
      pb.vulkan_spirv = std::move(vulkan_words[i]);
      pb.milliseconds += ms;
    }
    if ((got[i] && (!wants[i] || got_vulkan[i])) || exceptions.count(i)) continue;
    pb.glslang = Check::Fail;
    pb.mesa_note = "not validated: its build worker stopped";
    missing += fmt::format("{}{} for {}", missing.empty() ? "" : ", ", pb.program, pb.target.name());
  }
  if (!missing.empty() && failures.empty()) failures.push_back("a build worker stopped without sending all its results");
  for (std::size_t k = 0; k < failures.size(); ++k)
    diags->push_back({label, 0, 0, Severity::Error,
                      failures[k] + (k == 0 && !missing.empty() ? "; not validated: " + missing : std::string()),
                      "build"});
  if (!exceptions.empty()) throw std::runtime_error(exceptions.begin()->second);
}

}  // namespace sk
