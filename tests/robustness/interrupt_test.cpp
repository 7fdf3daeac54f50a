// shadekit build interrupted (SIGINT, SIGTERM, SIGHUP) at any point leaves the output folder
// byte for byte as it was or complete, never a mix, with the user's own files kept and no
// staging folder or temporary file left anywhere. Exact points through the test-only
// SHADEKIT_TEST_STOP_AT hook (the process stops itself there; the test signals and continues
// it), and random moments of a real run.
#include <gtest/gtest.h>

#include "robustness_util.h"

namespace {

namespace fs = std::filesystem;

class Interrupt : public ::testing::Test {
 protected:
  void SetUp() override {
    out = t / "out";
    args = rb::build_args(out);
    files = rb::planned(args);
    ASSERT_GE(files.size(), 80u);
    rb::make_old_output(out, files);
    old = rb::snapshot(out);
    rb::Outcome o = rb::run({args});
    ASSERT_TRUE(o.exited(0)) << o.describe();
    complete = rb::snapshot(out);
    ASSERT_NE(complete, old);
    for (const char* user : {"README.user", "notes/keep.txt", "330/user-shader.frag"})
      ASSERT_EQ(complete.at(user), old.at(user)) << "the build changed the user's " << user;
  }

  void reset() {
    rb::make_old_output(out, files);
    ASSERT_EQ(rb::first_difference(rb::snapshot(out), old), "");
  }

  // "old", "complete" or what differs; and nothing but the output folder beside it.
  std::string state() {
    rb::Snapshot now = rb::snapshot(out);
    std::vector<std::string> extra = rb::extra_entries(t.path(), {"out"});
    std::string beside = extra.empty() ? "" : " (and " + extra.front() + " beside it)";
    if (now == old) return "old" + beside;
    if (now == complete) return "complete" + beside;
    return "mixed: against the old, " + rb::first_difference(now, old) + "; against the complete, " +
           rb::first_difference(now, complete) + beside;
  }

  // Runs the build stopped at `point`, sends sig, continues it; returns how it ended.
  rb::Outcome signal_at(const std::string& point, int sig) {
    rb::Spawn s{args, {{"SHADEKIT_TEST_STOP_AT", point}}};
    rb::Child c = rb::start(s);
    int ended = 0;
    bool stopped = rb::wait_stopped(c, &ended);
    EXPECT_TRUE(stopped) << point << ": never stopped there (status " << ended << ")";
    ::kill(c.pid, sig);
    ::kill(c.pid, SIGCONT);
    return rb::finish(c);
  }

  ft::TempDir t;
  fs::path out;
  std::vector<std::string> args;
  std::vector<fs::path> files;
  rb::Snapshot old, complete;
};

TEST_F(Interrupt, WhileStagingLeavesTheOldOutput) {
  const std::size_t n = files.size();
  const std::pair<std::size_t, int> points[] = {{0, SIGINT}, {1, SIGTERM}, {n / 2, SIGINT}, {n - 1, SIGTERM}, {n / 3, SIGHUP}};
  for (auto [k, sig] : points) {
    SCOPED_TRACE("stage:" + std::to_string(k) + " signal " + std::to_string(sig));
    reset();
    rb::Outcome o = signal_at("stage:" + std::to_string(k), sig);
    EXPECT_TRUE(o.killed_by(sig)) << o.describe();
    EXPECT_EQ(state(), "old");
  }
}

TEST_F(Interrupt, WhileCommittingFinishesTheCommitThenEnds) {
  const std::size_t n = files.size();
  const std::pair<std::size_t, int> points[] = {{0, SIGTERM}, {1, SIGINT}, {n / 2, SIGTERM}, {n - 1, SIGINT}};
  for (auto [k, sig] : points) {
    SCOPED_TRACE("commit:" + std::to_string(k) + " signal " + std::to_string(sig));
    reset();
    rb::Outcome o = signal_at("commit:" + std::to_string(k), sig);
    EXPECT_TRUE(o.killed_by(sig)) << o.describe();  // the signal still ends it, once done
    EXPECT_EQ(state(), "complete");
  }
}

TEST_F(Interrupt, IntoANewFolder) {
  // A folder that did not exist: interrupted, it still does not; committed, it is complete.
  std::error_code ec;
  fs::remove_all(out, ec);
  ASSERT_TRUE(rb::run({args}).exited(0));
  const rb::Snapshot fresh = rb::snapshot(out);
  for (const char* point : {"stage:0", "stage:60"}) {
    SCOPED_TRACE(point);
    fs::remove_all(out, ec);
    rb::Outcome o = signal_at(point, SIGINT);
    EXPECT_TRUE(o.killed_by(SIGINT)) << o.describe();
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(rb::extra_entries(t.path(), {}), std::vector<std::string>{});
  }
  fs::remove_all(out, ec);
  rb::Outcome o = signal_at("commit:0", SIGTERM);  // just before the one rename
  EXPECT_TRUE(o.killed_by(SIGTERM)) << o.describe();
  EXPECT_EQ(rb::first_difference(rb::snapshot(out), fresh), "");
  EXPECT_EQ(rb::extra_entries(t.path(), {"out"}), std::vector<std::string>{});
  struct stat st {};
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  const mode_t mask = ::umask(022);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0777u & ~mask) << "the new folder has the umask's mode, not mkdtemp's 0700";
}

TEST_F(Interrupt, AtRandomMoments) {
  // The length of one build, then signals from 0 to past its end.
  reset();
  auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(rb::run({args}).exited(0));
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double fractions[] = {0, 0.002, 0.02, 0.1, 0.3, 0.5, 0.7, 0.85, 0.92, 0.97, 1.0, 1.1};
  int killed = 0, finished = 0;
  for (std::size_t i = 0; i < std::size(fractions); ++i) {
    const int sig = i % 2 ? SIGTERM : SIGINT;
    SCOPED_TRACE("after " + std::to_string(fractions[i] * build_s) + " s, signal " + std::to_string(sig));
    reset();
    rb::Child c = rb::start({args});
    std::this_thread::sleep_for(std::chrono::duration<double>(fractions[i] * build_s));
    ::kill(c.pid, sig);
    rb::Outcome o = rb::finish(c);
    if (o.exited(0)) {
      ++finished;
      EXPECT_EQ(state(), "complete");
    } else {
      ++killed;
      EXPECT_TRUE(o.killed_by(sig)) << o.describe();
      std::string s = state();
      EXPECT_TRUE(s == "old" || s == "complete") << s;
    }
  }
  EXPECT_GT(killed, 0);
  std::cout << "build " << build_s << " s: " << killed << " interrupted, " << finished << " finished first\n";
}

TEST_F(Interrupt, WatchModeFinishesTheWriteAndStops) {
  // --watch handles SIGINT itself (a flag): a signal during its write lets the write finish,
  // and the watch then stops with exit 0.
  reset();
  std::vector<std::string> watch = args;
  watch.push_back("--watch");
  rb::Spawn s{watch, {{"SHADEKIT_TEST_STOP_AT", "stage:5"}}};
  rb::Child c = rb::start(s);
  int ended = 0;
  ASSERT_TRUE(rb::wait_stopped(c, &ended)) << ended;
  ::kill(c.pid, SIGINT);
  ::kill(c.pid, SIGCONT);
  rb::Outcome o = rb::finish(c);
  EXPECT_TRUE(o.exited(0)) << o.describe();
  EXPECT_NE(o.output.find("stopped"), std::string::npos) << o.output;
  EXPECT_EQ(state(), "complete");
}

}  // namespace
