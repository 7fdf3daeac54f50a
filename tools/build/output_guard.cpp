#include "build/output_guard.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <string_view>
#include <thread>
#include <vector>

namespace sk::output_detail {
namespace fs = std::filesystem;

namespace {

constexpr int kDeferred[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
constexpr std::size_t kCount = std::size(kDeferred);

std::atomic<int> g_came[kCount];     // set by the handler: async-signal-safe (lock-free)
bool g_fatal[kCount];                // the previous disposition was SIG_DFL
bool g_installed[kCount];
struct sigaction g_previous[kCount];
struct sigaction g_previous_xfsz;
bool g_xfsz_ignored = false;
std::mutex g_mutex;
int g_depth = 0;

extern "C" void on_deferred_signal(int sig) {
  for (std::size_t i = 0; i < kCount; ++i)
    if (kDeferred[i] == sig) g_came[i].store(1);
}

}  // namespace

SignalDeferral::SignalDeferral() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_depth++ > 0) return;
  for (std::size_t i = 0; i < kCount; ++i) {
    g_came[i].store(0);
    g_installed[i] = false;
    struct sigaction old {};
    if (sigaction(kDeferred[i], nullptr, &old) != 0) continue;
    bool plain = !(old.sa_flags & SA_SIGINFO);
    if (plain && old.sa_handler == SIG_IGN) continue;  // ignored (nohup, `cmd &`): stays so
    struct sigaction sa {};
    sa.sa_handler = on_deferred_signal;
    sigemptyset(&sa.sa_mask);
    for (int s : kDeferred) sigaddset(&sa.sa_mask, s);
    sa.sa_flags = SA_RESTART;
    if (sigaction(kDeferred[i], &sa, &g_previous[i]) != 0) continue;
    g_installed[i] = true;
    g_fatal[i] = plain && old.sa_handler == SIG_DFL;
  }
  struct sigaction ign {};
  ign.sa_handler = SIG_IGN;
  sigemptyset(&ign.sa_mask);
  g_xfsz_ignored = sigaction(SIGXFSZ, &ign, &g_previous_xfsz) == 0;
}

SignalDeferral::~SignalDeferral() {
  int came[kCount] = {};
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    if (--g_depth > 0) return;
    for (std::size_t i = 0; i < kCount; ++i) {
      if (!g_installed[i]) continue;
      sigaction(kDeferred[i], &g_previous[i], nullptr);
      g_installed[i] = false;
      came[i] = g_came[i].exchange(0);
    }
    if (g_xfsz_ignored) sigaction(SIGXFSZ, &g_previous_xfsz, nullptr);
    g_xfsz_ignored = false;
  }
  // Now as if they came just here: the default ends the process, a handler runs.
  for (std::size_t i = 0; i < kCount; ++i)
    if (came[i]) std::raise(kDeferred[i]);
}

int SignalDeferral::fatal_pending() {
  for (std::size_t i = 0; i < kCount; ++i)
    if (g_installed[i] && g_fatal[i] && g_came[i].load()) return kDeferred[i];
  return 0;
}

double lock_timeout_s() {
  if (const char* v = std::getenv("SHADEKIT_LOCK_TIMEOUT")) {
    char* end = nullptr;
    double s = std::strtod(v, &end);
    if (end != v && *end == '\0' && s >= 0 && s < 1e6) return s;
  }
  return 60;
}

int lock_folder(int fd, double* waited_s) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const double timeout = lock_timeout_s();
  for (;;) {
    *waited_s = std::chrono::duration<double>(clock::now() - start).count();
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return 0;
    int e = errno;
    if (e == EINTR) continue;
    if (e != EWOULDBLOCK) return 0;  // no flock here (NFS folders): unserialized, as before
    if (SignalDeferral::fatal_pending()) return EINTR;
    if (*waited_s >= timeout) return EWOULDBLOCK;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string staging_prefix(const std::string& name) { return "." + name + ".shadekit-staging-"; }

void remove_stale_staging(const fs::path& parent, const std::string& name) {
  const std::string prefix = staging_prefix(name);
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (n.compare(0, prefix.size(), prefix) != 0) continue;
    int fd = ::open(it->path().c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      std::error_code rm;
      fs::remove_all(it->path(), rm);
    }
    ::close(fd);
  }
}

namespace {

bool hook_matches(const char* variable, const char* phase, std::size_t n) {
  const char* v = std::getenv(variable);
  return v && *v && std::string(phase) + ":" + std::to_string(n) == v;
}

}  // namespace

void stop_point(const char* phase, std::size_t n) {
  if (hook_matches("SHADEKIT_TEST_STOP_AT", phase, n)) std::raise(SIGSTOP);
}

bool fail_point(const char* phase, std::size_t n) { return hook_matches("SHADEKIT_TEST_FAIL_AT", phase, n); }

bool place_of(const fs::path& p, Place* out) {
  struct statx sx {};
  if (::statx(AT_FDCWD, p.c_str(), 0, STATX_BASIC_STATS | STATX_MNT_ID, &sx) == 0) {
    out->dev = (static_cast<unsigned long long>(sx.stx_dev_major) << 32) | sx.stx_dev_minor;
    out->mount = (sx.stx_mask & STATX_MNT_ID) ? sx.stx_mnt_id : 0;
    return true;
  }
  if (errno != ENOSYS && errno != EINVAL) return false;
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return false;
  out->dev = st.st_dev;
  out->mount = 0;
  return true;
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    case SIGQUIT: return "SIGQUIT";
    default: return fmt::format("signal {}", sig);
  }
}

// Creates dir and its missing parents; each folder made is appended to *made (outermost
// first). False with *en on a failure.
bool make_dirs(const fs::path& dir, std::vector<fs::path>* made, int* en) {
  std::vector<fs::path> missing;
  for (fs::path d = dir;; d = d.parent_path()) {
    struct stat st {};
    if (::stat(d.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) return *en = ENOTDIR, false;
      break;
    }
    if (errno != ENOENT) return *en = errno, false;
    missing.push_back(d);
    if (d == d.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) == 0) made->push_back(*it);
    else if (errno != EEXIST) return *en = errno, false;
  }
  return true;
}

unsigned current_umask() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, 6, "Umask:") == 0) return static_cast<unsigned>(std::strtoul(line.c_str() + 6, nullptr, 8));
  return 022;
}

}  // namespace sk::output_detail
