#include "browser/chromium.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

namespace sk::browser {

namespace fs = std::filesystem;

namespace {

bool executable(const std::string& p) { return !p.empty() && access(p.c_str(), X_OK) == 0 && !fs::is_directory(p); }

std::string in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':'))
    if (!dir.empty() && executable(dir + "/" + name)) return dir + "/" + name;
  return {};
}

// Every process whose command line names `dir` (Chromium's crash handler starts a session of
// its own, outside the group; its database lives in the profile folder).
std::vector<pid_t> processes_naming(const std::string& dir) {
  std::vector<pid_t> out;
  DIR* proc = opendir("/proc");
  if (!proc) return out;
  while (dirent* e = readdir(proc)) {
    char* end = nullptr;
    long pid = std::strtol(e->d_name, &end, 10);
    if (!end || *end || pid <= 0 || pid == getpid()) continue;
    std::ifstream f(std::string("/proc/") + e->d_name + "/cmdline", std::ios::binary);
    std::string cmd((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    if (cmd.find(dir + "/") != std::string::npos) out.push_back(static_cast<pid_t>(pid));
  }
  closedir(proc);
  return out;
}

// Removes the profile folders of earlier runs that died without ending their browser (a
// SIGKILL): each folder is flock()ed by its process for its whole life, so one that can be
// locked, and is over a minute old (not one another run has just made and not yet locked), is
// a leftover.
void remove_leftovers(const std::string& tmp) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(tmp, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("shadekit-browser.", 0) != 0 || !e.is_directory(ec)) continue;
    struct stat st {};
    if (stat(e.path().c_str(), &st) != 0 || st.st_uid != getuid() || time(nullptr) - st.st_mtime < 60) continue;
    int fd = open(e.path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) continue;
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) fs::remove_all(e.path(), ec);
    close(fd);
  }
}

}  // namespace

std::string find_chromium(std::string* why) {
  if (const char* env = std::getenv("SHADEKIT_CHROMIUM"); env && *env) {
    if (executable(env)) return env;
    *why = std::string("SHADEKIT_CHROMIUM=") + env + " is not an executable";
    return {};
  }
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"})
    if (auto p = in_path(name); !p.empty()) return p;
  *why = "Chromium not found: no chromium, chromium-browser or google-chrome in PATH "
         "(install Debian's chromium package, as ./setup.sh test does, or set SHADEKIT_CHROMIUM)";
  return {};
}

std::unique_ptr<ChromiumProcess> ChromiumProcess::start(const std::string& binary, std::string* error) {
  std::unique_ptr<ChromiumProcess> p(new ChromiumProcess());
  const char* tmp_env = std::getenv("TMPDIR");
  const std::string tmp = tmp_env && *tmp_env ? tmp_env : "/tmp";
  remove_leftovers(tmp);
  std::string templ = tmp + "/shadekit-browser.XXXXXX";
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) {
    *error = "cannot create a temporary folder for the browser profile (" + templ + "): " + std::strerror(errno);
    return nullptr;
  }
  p->dir_ = buf.data();
  // Held until end(): the mark of a live run for remove_leftovers (close-on-exec: the browser
  // does not inherit it, so the lock goes with this process).
  p->lock_fd_ = open(p->dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (p->lock_fd_ >= 0) flock(p->lock_fd_, LOCK_EX);
  for (const char* sub : {"/profile", "/home", "/config", "/cache", "/tmp"}) fs::create_directories(p->dir_ + sub);
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    *error = std::string("socketpair: ") + std::strerror(errno);
    return nullptr;
  }
  // Everything the child needs, built before fork (no allocation after it).
  std::vector<std::string> args = {
      binary, "--headless=new", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
      "--remote-debugging-pipe", "--no-first-run", "--no-default-browser-check",
      "--disable-background-networking", "--disable-component-update", "--disable-sync",
      "--disable-extensions", "--disable-default-apps", "--disable-breakpad", "--disable-quic",
      "--metrics-recording-only", "--user-data-dir=" + p->dir_ + "/profile", "about:blank"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The caller's environment, with home, config and cache in the temporary folder.
  // Its own temporary files (org.chromium.Chromium.*) go there too.
  std::vector<std::string> env_s = {"HOME=" + p->dir_ + "/home", "XDG_CONFIG_HOME=" + p->dir_ + "/config",
                                    "XDG_CACHE_HOME=" + p->dir_ + "/cache", "TMPDIR=" + p->dir_ + "/tmp"};
  for (char** e = environ; e && *e; ++e) {
    std::string_view kv(*e);
    if (!kv.starts_with("HOME=") && !kv.starts_with("XDG_CONFIG_HOME=") && !kv.starts_with("XDG_CACHE_HOME=") &&
        !kv.starts_with("TMPDIR="))
      env_s.emplace_back(kv);
  }
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  const std::string log = p->dir_ + "/browser.log";
  const pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) {
    *error = std::string("fork: ") + std::strerror(errno);
    close(sv[0]);
    close(sv[1]);
    return nullptr;
  }
  if (pid == 0) {
    setpgid(0, 0);                      // its own group: end() kills all of it at once
    prctl(PR_SET_PDEATHSIG, SIGKILL);   // and it dies with us, however we end
    if (getppid() != parent) _exit(127);
    int logfd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    int devnull = open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (devnull >= 0) dup2(devnull, 0);
    if (logfd >= 0) {
      dup2(logfd, 1);
      dup2(logfd, 2);
    }
    // fd 3 and 4 both on our socket, open across exec (dup2 onto itself, where socketpair gave
    // 3 or 4, keeps close-on-exec: clear it on both).
    if ((sv[1] != 3 && dup2(sv[1], 3) < 0) || (sv[1] != 4 && dup2(sv[1], 4) < 0)) _exit(127);
    fcntl(3, F_SETFD, 0);
    fcntl(4, F_SETFD, 0);
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  setpgid(pid, pid);  // also here: no race with the kill in end()
  close(sv[1]);
  p->pid_ = pid;
  p->fd_ = sv[0];
  fcntl(p->fd_, F_SETFL, fcntl(p->fd_, F_GETFL) | O_NONBLOCK);
  return p;
}

void ChromiumProcess::end() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  if (pid_ > 0) {
    kill(-pid_, SIGKILL);
    kill(pid_, SIGKILL);
    int st = 0;
    while (waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  if (!dir_.empty()) {
    for (pid_t q : processes_naming(dir_)) kill(q, SIGKILL);
    std::error_code ec;
    fs::remove_all(dir_, ec);
    dir_.clear();
  }
  if (lock_fd_ >= 0) close(lock_fd_);
  lock_fd_ = -1;
}

std::string ChromiumProcess::log_tail() const {
  std::ifstream f(dir_ + "/browser.log");
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(f, l))
    if (l.find("dbus") == std::string::npos) lines.push_back(l);  // D-Bus noise: no bus here
  std::string out;
  for (std::size_t i = lines.size() > 3 ? lines.size() - 3 : 0; i < lines.size(); ++i) out += (out.empty() ? "" : " | ") + lines[i];
  return out;
}

ChromiumProcess::~ChromiumProcess() { end(); }

}  // namespace sk::browser
