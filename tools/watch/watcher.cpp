// shadekit::Watcher. Linux inotify through the C library rather than polling file times:
// an edit is seen within microseconds of the editor's close or rename, an idle watcher costs
// no CPU, and a poll loop fast enough for the 50 ms save-to-sources goal would stat every
// dependency every few milliseconds. The toolchain targets Debian only, so portability to
// other kernels buys nothing here.
//
// Folders are watched, not files: editors save by writing a temporary file and renaming it
// over the original, which replaces the inode a file watch would hold. A folder watch sees
// the rename (IN_MOVED_TO) under the file's own name, as well as in-place writes
// (IN_CLOSE_WRITE: the writer is done, so the text read is whole) and removals.
#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include "shadekit/watch.h"

namespace shadekit {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Watcher::Impl {
  Package* package = nullptr;
  WatchOptions options;
  std::string error;
  int fd = -1;
  std::map<int, fs::path> folder_of;                  // inotify watch -> folder
  std::map<fs::path, int> watch_of;                   // folder -> inotify watch
  std::map<std::string, std::set<std::string>> deps;  // program -> files it reads (absolute)

  std::vector<std::string> targets_of(const std::string& program) const {
    return options.targets.empty() ? package->targets(program) : options.targets;
  }

  void watch_folder(const fs::path& folder) {
    if (watch_of.count(folder)) return;
    int wd = inotify_add_watch(fd, folder.c_str(), IN_CLOSE_WRITE | IN_MOVED_TO | IN_DELETE | IN_ONLYDIR);
    if (wd < 0) {
      error = folder.string() + ": cannot watch the folder: " + std::strerror(errno);
      return;
    }
    folder_of[wd] = folder;
    watch_of[folder] = wd;
  }

  // A file that is gone stays watched (a save that removes, then recreates it; a module
  // deleted by mistake and restored): the resolver could not read it, so it is not among the
  // new dependencies, but the program still needs it.
  void set_deps(const std::string& program, const std::vector<std::string>& files) {
    auto& d = deps[program];
    std::set<std::string> next;
    std::error_code ec;
    for (const auto& old : d)
      if (!fs::exists(old, ec)) next.insert(old);
    for (const auto& f : files) next.insert(fs::path(f).lexically_normal().string());
    for (const auto& f : next) watch_folder(fs::path(f).parent_path());
    d = std::move(next);
  }

  // Reads every queued event; adds the watched files they name to *changed.
  void drain(std::set<std::string>* changed) {
    alignas(inotify_event) char buf[16384];
    for (;;) {
      ssize_t n = read(fd, buf, sizeof buf);
      if (n <= 0) return;  // EAGAIN: the queue is empty (the descriptor is non-blocking)
      for (char* p = buf; p < buf + n;) {
        auto* ev = reinterpret_cast<inotify_event*>(p);
        p += sizeof(inotify_event) + ev->len;
        if (ev->mask & IN_IGNORED) {  // the folder went away
          auto it = folder_of.find(ev->wd);
          if (it != folder_of.end()) {
            watch_of.erase(it->second);
            folder_of.erase(it);
          }
          continue;
        }
        auto it = folder_of.find(ev->wd);
        if (it == folder_of.end() || ev->len == 0) continue;
        std::string path = (it->second / ev->name).string();
        for (const auto& [program, files] : deps)
          if (files.count(path)) {
            changed->insert(path);
            break;
          }
      }
    }
  }

  // poll() for at most ms milliseconds; false on timeout or a signal.
  bool readable(int ms) {
    pollfd p{fd, POLLIN, 0};
    return poll(&p, 1, std::max(ms, 0)) > 0 && (p.revents & POLLIN);
  }
};

Watcher::Watcher(Package& package, WatchOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.package = &package;
  w.options = std::move(options);
  if (package.in_memory()) {
    w.error = "an in-memory package has no files to watch: use Package::set_file";
    return;
  }
  w.fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (w.fd < 0) {
    w.error = std::string("inotify_init1: ") + std::strerror(errno);
    return;
  }
  for (const auto& p : package.programs()) w.set_deps(p, package.dependencies(p, w.options.build, w.options.targets));
}

Watcher::~Watcher() {
  if (impl_->fd >= 0) close(impl_->fd);
}

bool Watcher::ok() const { return impl_->fd >= 0 && impl_->error.empty(); }
const std::string& Watcher::error() const { return impl_->error; }

std::vector<std::string> Watcher::watched_files() const {
  std::set<std::string> all;
  for (const auto& [program, files] : impl_->deps) all.insert(files.begin(), files.end());
  return {all.begin(), all.end()};
}

std::vector<std::string> Watcher::affected_by(const std::string& file) const {
  std::string f = fs::path(file).lexically_normal().string();
  std::vector<std::string> out;
  for (const auto& p : impl_->package->programs()) {
    auto it = impl_->deps.find(p);
    if (it != impl_->deps.end() && it->second.count(f)) out.push_back(p);
  }
  return out;
}

std::optional<WatchUpdate> Watcher::wait(int timeout_ms) {
  Impl& w = *impl_;
  if (w.fd < 0) return std::nullopt;
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  std::set<std::string> changed;
  while (changed.empty()) {
    int left = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count());
    if (left <= 0 || !w.readable(left)) return std::nullopt;  // timeout, or a signal: the caller decides
    w.drain(&changed);  // events for files no program reads (editor backups, ...) are dropped
  }
  // One save can be several events (write, then rename; a removal, then the new file):
  // take them all as one change, but never wait more than a few settle periods.
  for (int i = 0; i < 10 && w.readable(w.options.settle_ms); ++i) w.drain(&changed);

  WatchUpdate u;
  u.changed_files.assign(changed.begin(), changed.end());
  for (const auto& p : w.package->programs()) {
    const auto& files = w.deps[p];
    if (std::any_of(changed.begin(), changed.end(), [&](const std::string& f) { return files.count(f) > 0; }))
      u.programs.push_back(p);
  }
  if (!w.options.rebuild) {
    // An edit may add or drop includes.
    for (const auto& p : u.programs) w.set_deps(p, w.package->dependencies(p, w.options.build, w.options.targets));
    return u;
  }
  std::vector<std::pair<std::string, std::string>> jobs;  // program x target, in package order
  for (const auto& p : u.programs)
    for (const auto& t : w.targets_of(p)) jobs.emplace_back(p, t);
  u.results = w.package->build_all(jobs, w.options.build, w.options.threads);
  for (const auto& p : u.programs) {
    // The rebuild resolved every target watched: its dependencies are current.
    std::vector<std::string> files;
    for (const auto& r : u.results)
      if (r.program == p) files.insert(files.end(), r.dependencies.begin(), r.dependencies.end());
    w.set_deps(p, files);
  }
  return u;
}

}  // namespace shadekit
