// Helpers for the robustness tests: the real shadekit binary run as a child (its own
// environment, resource limits, default signal dispositions, output through pipes), folder
// snapshots compared byte for byte, and an output folder holding an "old" state to check
// against. See docs/engine-outputs.md, "Writing the output folder".
#pragma once
#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "../foundation/test_util.h"

namespace rb {

namespace fs = std::filesystem;

// Every entry below root, by relative path: a file's bytes, "<dir>" for a folder, "<link>"
// for anything else. Hidden entries included: a staging leftover inside the output shows.
using Snapshot = std::map<std::string, std::string>;

inline Snapshot snapshot(const fs::path& root) {
  Snapshot s;
  std::error_code ec;
  if (!fs::exists(root, ec)) return s;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    std::string rel = fs::relative(it->path(), root).generic_string();
    if (it->is_symlink()) s[rel] = "<link>";
    else if (it->is_directory()) s[rel] = "<dir>";
    else s[rel] = ft::read_file(it->path());
  }
  return s;
}

// The first difference, for messages ("" when equal).
inline std::string first_difference(const Snapshot& a, const Snapshot& b) {
  for (const auto& [k, v] : a) {
    auto it = b.find(k);
    if (it == b.end()) return k + " only in the first";
    if (it->second != v) return k + " differs";
  }
  for (const auto& [k, v] : b)
    if (!a.count(k)) return k + " only in the second";
  return "";
}

// Names in folder dir other than `keep`: staging folders and temporary files show here.
inline std::vector<std::string> extra_entries(const fs::path& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> extra;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::string n = it->path().filename().string();
    if (std::find(keep.begin(), keep.end(), n) == keep.end()) extra.push_back(n);
  }
  return extra;
}

struct Spawn {
  Spawn(std::vector<std::string> a, std::vector<std::pair<std::string, std::string>> e = {})
      : args(std::move(a)), env(std::move(e)) {}
  std::vector<std::string> args;                         // after the binary
  std::vector<std::pair<std::string, std::string>> env;  // added to (or replacing in) ours
  std::optional<rlim_t> file_size_limit;             // RLIMIT_FSIZE, bytes
  fs::path cwd = fs::path(ft::source_dir());
};

struct Child {
  pid_t pid = -1;
  int out = -1;  // stdout and stderr, merged
};

struct Outcome {
  int status = 0;  // waitpid's
  std::string output;
  bool exited(int code) const { return WIFEXITED(status) && WEXITSTATUS(status) == code; }
  bool killed_by(int sig) const { return WIFSIGNALED(status) && WTERMSIG(status) == sig; }
  std::string describe() const {
    std::string how = WIFEXITED(status)     ? "exit " + std::to_string(WEXITSTATUS(status))
                      : WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                            : "status " + std::to_string(status);
    return how + "\n" + output;
  }
};

// Starts shadekit with the signals tests send at their default disposition (a shell's `&`
// would have SIGINT ignored) and none blocked.
inline Child start(const Spawn& s) {
  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0) return {};
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    std::string kv = *e;
    bool replaced = false;
    for (const auto& [k, v] : s.env) replaced = replaced || kv.compare(0, k.size() + 1, k + "=") == 0;
    if (!replaced) env_strings.push_back(kv);
  }
  for (const auto& [k, v] : s.env) env_strings.push_back(k + "=" + v);
  std::vector<char*> envp, argv;
  for (auto& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::string bin = ft::cli_path();
  std::vector<std::string> args = s.args;
  argv.push_back(bin.data());
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(p[1], 1);
    ::dup2(p[1], 2);
    if (::chdir(s.cwd.c_str()) != 0) ::_exit(126);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGXFSZ}) std::signal(sig, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (s.file_size_limit) {
      struct rlimit r {*s.file_size_limit, *s.file_size_limit};
      if (::setrlimit(RLIMIT_FSIZE, &r) != 0) ::_exit(125);
    }
    ::execve(bin.c_str(), argv.data(), envp.data());
    ::_exit(127);
  }
  ::close(p[1]);
  return {pid, p[0]};
}

// Reads the child's output to its end and reaps it.
inline Outcome finish(Child c) {
  Outcome o;
  char buf[4096];
  for (ssize_t n; (n = ::read(c.out, buf, sizeof buf)) != 0;) {
    if (n > 0) o.output.append(buf, static_cast<std::size_t>(n));
    else if (errno != EINTR) break;
  }
  ::close(c.out);
  while (::waitpid(c.pid, &o.status, 0) < 0 && errno == EINTR) {
  }
  return o;
}

inline Outcome run(const Spawn& s) { return finish(start(s)); }

// Waits (up to 20 s) until the child stops itself at a SHADEKIT_TEST_STOP_AT point. False if
// it ended instead (then *ended holds how).
inline bool wait_stopped(const Child& c, int* ended) {
  for (int i = 0; i < 4000; ++i) {
    int st = 0;
    pid_t r = ::waitpid(c.pid, &st, WUNTRACED | WNOHANG);
    if (r == c.pid && WIFSTOPPED(st)) return true;
    if (r == c.pid) return *ended = st, false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return *ended = -1, false;
}

// The count of error lines ("error: ..." or "FILE:LINE: error: ...") in a build's output.
inline int error_lines(const std::string& output) {
  int n = 0;
  std::size_t at = 0;
  for (std::size_t nl; (nl = output.find('\n', at)) != std::string::npos; at = nl + 1) {
    std::string line = output.substr(at, nl - at);
    n += line.rfind("error: ", 0) == 0 || line.find(": error: ") != std::string::npos;
  }
  return n;
}

// A build for these tests: the bundled package (5 programs, with headers, reflection and
// depfiles) on two targets, glslang only: 80 files (1.2 MB) in about 0.1 s (RelWithDebInfo),
// so that many runs fit the sanitized -O0 tree too.
inline std::vector<std::string> build_args(const fs::path& out, const std::vector<std::string>& more = {}) {
  std::vector<std::string> a = {"build", "--manifest", (fs::path(ft::source_dir()) / "manifest.toml").string(),
                                "--out", out.string(), "--no-mesa", "--depfile", "-j", "2",
                                "--target", "330", "--target", "300es"};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// The planned files of a build (absolute paths), from --list-outputs with the same arguments.
inline std::vector<fs::path> planned(const std::vector<std::string>& args) {
  Spawn s(args);
  s.args.push_back("--list-outputs");
  Outcome o = run(s);
  std::vector<fs::path> files;
  std::size_t at = 0;
  for (std::size_t nl; (nl = o.output.find('\n', at)) != std::string::npos; at = nl + 1) {
    std::string line = o.output.substr(at, nl - at);
    if (!line.empty() && line[0] == '/') files.emplace_back(line);
  }
  return files;
}

inline void write_file(const fs::path& p, const std::string& content) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << content;
}

// An "old" output folder: every planned file with other bytes, minus one (so the new build
// also creates a file), plus files and a folder of the user's that no build writes.
inline void make_old_output(const fs::path& out, const std::vector<fs::path>& files) {
  std::error_code ec;
  fs::remove_all(out, ec);
  fs::create_directories(out / "notes");
  for (std::size_t i = 1; i < files.size(); ++i) {
    fs::create_directories(files[i].parent_path());
    write_file(files[i], "old " + files[i].filename().string() + "\n");
  }
  write_file(out / "README.user", "the user's own file\n");
  write_file(out / "notes" / "keep.txt", "kept\n");
  write_file(out / "330" / "user-shader.frag", "// not shadekit's\n");
}

}  // namespace rb
