// `shadekit build --watch` as a child process: it rebuilds what an edit affects, prints
// the diagnostics, and a SIGINT or SIGTERM ends it with status 0 and no temporary file left,
// even in the middle of writing the outputs.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <thread>

#include "api_util.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* kManifest =
    "[package]\nname = \"t\"\nversion = \"1\"\n[build]\ninclude_dirs = [\"glsl\"]\n"
    "targets = [\"120\", \"450\"]\nuniform_blocks = true\nreflection = true\n"
    "[[program]]\nname = \"lambert\"\nvertex = \"glsl/programs/lambert/lambert.vert\"\n"
    "fragment = \"glsl/programs/lambert/lambert.frag\"\n"
    "[[program]]\nname = \"toon\"\nvertex = \"glsl/programs/toon/toon.vert\"\n"
    "fragment = \"glsl/programs/toon/toon.frag\"\n";

// The watching build, its stdout and stderr on one pipe; every wait has a deadline.
class WatchChild {
 public:
  WatchChild(const fs::path& cwd, const std::vector<std::string>& args) {
    int p[2];
    if (pipe(p) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(p[1], 1);
      dup2(p[1], 2);
      close(p[0]);
      close(p[1]);
      if (chdir(cwd.c_str()) != 0) _exit(127);
      std::vector<char*> argv{const_cast<char*>(ft::cli_path())};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(p[1]);
    fd_ = p[0];
    fcntl(fd_, F_SETFL, O_NONBLOCK);
  }
  ~WatchChild() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) close(fd_);
  }
  const std::string& output() const { return out_; }

  // True once `needle` has appeared `count` times in the output.
  bool wait_for(const std::string& needle, int count, int ms) {
    auto deadline = Clock::now() + std::chrono::milliseconds(ms);
    while (occurrences(needle) < count) {
      int left = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count());
      if (left <= 0) return false;
      pollfd pf{fd_, POLLIN, 0};
      if (poll(&pf, 1, left) > 0) drain();
      if (pf.revents & POLLHUP) {
        drain();
        return occurrences(needle) >= count;
      }
    }
    return true;
  }

  // Sends sig and returns the exit status, or -1 when it had not ended after ms (then killed).
  int stop(int sig, int ms) {
    kill(pid_, sig);
    auto deadline = Clock::now() + std::chrono::milliseconds(ms);
    for (;;) {
      drain();
      int st = 0;
      if (waitpid(pid_, &st, WNOHANG) == pid_) {
        pid_ = -1;
        drain();
        return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      }
      if (Clock::now() > deadline) return -1;  // the destructor kills it
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

 private:
  int occurrences(const std::string& needle) const {
    int n = 0;
    for (std::size_t p = out_.find(needle); p != std::string::npos; p = out_.find(needle, p + 1)) ++n;
    return n;
  }
  void drain() {
    char buf[4096];
    ssize_t n;
    while ((n = read(fd_, buf, sizeof buf)) > 0) out_.append(buf, static_cast<std::size_t>(n));
  }
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string out_;
};

std::vector<std::string> temporary_files(const fs::path& root) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.path().filename().string().find(".tmp") != std::string::npos) out.push_back(e.path().string());
  return out;
}

TEST(apiCliWatch, RebuildsAnEditAndStopsOnSigint) {
  ft::TempDir dir;
  apitest::copy_package(dir, kManifest);
  WatchChild c(dir.path(), {"build", "--watch", "--no-mesa", "--out", "out"});
  ASSERT_TRUE(c.wait_for("watching", 1, 120000)) << c.output();
  ASSERT_TRUE(fs::exists(dir / "out/450/lambert.frag")) << c.output();

  fs::path module = dir / "glsl/shadekit/lambert.glsl";
  std::string good = ft::read_file(module);
  apitest::save_by_rename(module, good + "// watch marker 42\n");
  ASSERT_TRUE(c.wait_for("rebuilt ", 1, 60000)) << c.output();
  EXPECT_NE(c.output().find("rebuilt lambert (2 program x target, 0 failed"), std::string::npos) << c.output();
  EXPECT_NE(ft::read_file(dir / "out/450/lambert.frag").find("// watch marker 42"), std::string::npos);
  EXPECT_NE(ft::read_file(dir / "out/120/lambert.frag").find("// watch marker 42"), std::string::npos);

  // A broken edit: the diagnostic at the module's line, nothing written.
  std::string bad = good + "float sk_oops() { return sk_undefined_name; }\n";
  int line = static_cast<int>(std::count(bad.begin(), bad.end(), '\n'));
  apitest::save_in_place(module, bad);
  ASSERT_TRUE(c.wait_for("rebuilt ", 2, 60000)) << c.output();
  EXPECT_NE(c.output().find("glsl/shadekit/lambert.glsl:" + std::to_string(line) + ":"), std::string::npos)
      << c.output();
  EXPECT_NE(c.output().find("nothing written"), std::string::npos) << c.output();
  EXPECT_NE(ft::read_file(dir / "out/450/lambert.frag").find("// watch marker 42"), std::string::npos);

  EXPECT_EQ(c.stop(SIGINT, 20000), 0) << c.output();
  EXPECT_EQ(temporary_files(dir / "out"), std::vector<std::string>{});
}

// Stopped at several points of a rebuild (before, during and after its writes): exit 0, no
// temporary file, and every output file whole: either as before the edit or as after it.
TEST(apiCliWatch, SigtermDuringARebuildLeavesNoPartialOutput) {
  for (int delay_ms : {0, 5, 20, 60, 150}) {
    SCOPED_TRACE(delay_ms);
    ft::TempDir dir;
    apitest::copy_package(dir, kManifest);
    WatchChild c(dir.path(), {"build", "--watch", "--no-mesa", "--out", "out"});
    ASSERT_TRUE(c.wait_for("watching", 1, 120000)) << c.output();
    auto before = ft::tree(dir / "out");
    fs::path common = dir / "glsl/shadekit/common.glsl";
    apitest::save_by_rename(common, ft::read_file(common) + "// edited " + std::to_string(delay_ms) + "\n");
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ASSERT_EQ(c.stop(SIGTERM, 60000), 0) << c.output();
    EXPECT_EQ(temporary_files(dir / "out"), std::vector<std::string>{});
    auto after = ft::run_cli("build --no-mesa --out after", dir.path());
    ASSERT_EQ(after.code, 0) << after.err;
    std::map<std::string, std::string> old_files(before.begin(), before.end());
    auto new_list = ft::tree(dir / "after");
    std::map<std::string, std::string> new_files(new_list.begin(), new_list.end());
    for (const auto& [rel, content] : ft::tree(dir / "out")) {
      bool whole = (old_files.count(rel) && old_files[rel] == content) || (new_files.count(rel) && new_files[rel] == content);
      EXPECT_TRUE(whole) << rel;
    }
  }
}

}  // namespace
