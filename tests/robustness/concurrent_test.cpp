// Two shadekit builds into one output folder at once end with one build's complete output
// (never a mix of the two), both exiting 0, or one with a clear "busy" when the other holds
// the folder longer than SHADEKIT_LOCK_TIMEOUT. Also: builds of different programs at once
// (what a CMake build runs) keep both, and the staging folder of a killed build is removed.
#include <gtest/gtest.h>

#include <sys/file.h>

#include "robustness_util.h"

namespace {

namespace fs = std::filesystem;

class Concurrent : public ::testing::Test {
 protected:
  void SetUp() override {
    out = t / "out";
    a = rb::build_args(out, {"-D", "SK_MAX_LIGHTS=3"});
    b = rb::build_args(out);
    files = rb::planned(b);
    ASSERT_EQ(rb::planned(a), files);  // the same files, other bytes
    reset();
    old = rb::snapshot(out);
    ASSERT_TRUE(rb::run({a}).exited(0));
    ref_a = rb::snapshot(out);
    reset();
    ASSERT_TRUE(rb::run({b}).exited(0));
    ref_b = rb::snapshot(out);
    ASSERT_NE(ref_a, ref_b);
    reset();
  }

  void reset() { rb::make_old_output(out, files); }

  std::string which() {
    rb::Snapshot now = rb::snapshot(out);
    std::vector<std::string> extra = rb::extra_entries(t.path(), {"out"});
    std::string beside = extra.empty() ? "" : " (and " + extra.front() + " beside it)";
    if (now == ref_a) return "a" + beside;
    if (now == ref_b) return "b" + beside;
    if (now == old) return "old" + beside;
    return "mixed: against a, " + rb::first_difference(now, ref_a) + "; against b, " +
           rb::first_difference(now, ref_b) + beside;
  }

  ft::TempDir t;
  fs::path out;
  std::vector<std::string> a, b;
  std::vector<fs::path> files;
  rb::Snapshot old, ref_a, ref_b;
};

TEST_F(Concurrent, TwoBuildsAtOnceEndWithOneCompleteOutput) {
  const int offsets_ms[] = {0, 0, 1, 5, 20, 60};
  for (std::size_t i = 0; i < std::size(offsets_ms); ++i) {
    SCOPED_TRACE("second build after " + std::to_string(offsets_ms[i]) + " ms");
    reset();
    const auto& first = i % 2 ? a : b;
    const auto& second = i % 2 ? b : a;
    rb::Child c1 = rb::start({first});
    std::this_thread::sleep_for(std::chrono::milliseconds(offsets_ms[i]));
    rb::Child c2 = rb::start({second});
    rb::Outcome o1 = rb::finish(c1), o2 = rb::finish(c2);
    EXPECT_TRUE(o1.exited(0)) << o1.describe();
    EXPECT_TRUE(o2.exited(0)) << o2.describe();
    std::string w = which();
    EXPECT_TRUE(w == "a" || w == "b") << w;
  }
}

TEST_F(Concurrent, TwoBuildsAtOnceIntoANewFolder) {
  std::error_code ec;
  fs::remove_all(out, ec);
  ASSERT_TRUE(rb::run({a}).exited(0));
  const rb::Snapshot new_a = rb::snapshot(out);
  fs::remove_all(out, ec);
  ASSERT_TRUE(rb::run({b}).exited(0));
  const rb::Snapshot new_b = rb::snapshot(out);
  for (int round = 0; round < 4; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    fs::remove_all(out, ec);
    rb::Child c1 = rb::start({round % 2 ? a : b});
    rb::Child c2 = rb::start({round % 2 ? b : a});
    rb::Outcome o1 = rb::finish(c1), o2 = rb::finish(c2);
    EXPECT_TRUE(o1.exited(0)) << o1.describe();
    EXPECT_TRUE(o2.exited(0)) << o2.describe();
    rb::Snapshot now = rb::snapshot(out);
    EXPECT_TRUE(now == new_a || now == new_b) << rb::first_difference(now, new_a) << " / " << rb::first_difference(now, new_b);
    EXPECT_EQ(rb::extra_entries(t.path(), {"out"}), std::vector<std::string>{});
  }
}

TEST_F(Concurrent, ASecondBuildWaitsForTheFirstsCommit) {
  // a stops itself halfway through moving its files in, holding the folder's lock; b waits
  // for it, and commits after it.
  rb::Child ca = rb::start({a, {{"SHADEKIT_TEST_STOP_AT", "commit:" + std::to_string(files.size() / 2)}}});
  int ended = 0;
  ASSERT_TRUE(rb::wait_stopped(ca, &ended)) << ended;
  rb::Child cb = rb::start({b});
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  int st = 0;
  EXPECT_EQ(::waitpid(cb.pid, &st, WNOHANG), 0) << "b ended while a held the folder";
  ::kill(ca.pid, SIGCONT);
  rb::Outcome oa = rb::finish(ca), ob = rb::finish(cb);
  EXPECT_TRUE(oa.exited(0)) << oa.describe();
  EXPECT_TRUE(ob.exited(0)) << ob.describe();
  EXPECT_EQ(which(), "b");
}

TEST_F(Concurrent, BusyWhenTheFolderStaysLocked) {
  // Another build holding the folder past SHADEKIT_LOCK_TIMEOUT: one "busy" error, exit 1,
  // nothing written. First a lock held by this process, then a build stopped mid-commit.
  {
    int fd = ::open(out.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX), 0);
    rb::Outcome o = rb::run({b, {{"SHADEKIT_LOCK_TIMEOUT", "0.3"}}});
    ::close(fd);
    EXPECT_TRUE(o.exited(1)) << o.describe();
    EXPECT_EQ(rb::error_lines(o.output), 1) << o.output;
    EXPECT_NE(o.output.find(out.string() + ": busy: another shadekit build"), std::string::npos) << o.output;
    EXPECT_EQ(which(), "old");
  }
  rb::Child ca = rb::start({a, {{"SHADEKIT_TEST_STOP_AT", "commit:3"}}});
  int ended = 0;
  ASSERT_TRUE(rb::wait_stopped(ca, &ended)) << ended;
  rb::Outcome ob = rb::run({b, {{"SHADEKIT_LOCK_TIMEOUT", "0.2"}}});
  EXPECT_TRUE(ob.exited(1)) << ob.describe();
  EXPECT_NE(ob.output.find(": busy: "), std::string::npos) << ob.output;
  ::kill(ca.pid, SIGCONT);
  rb::Outcome oa = rb::finish(ca);
  EXPECT_TRUE(oa.exited(0)) << oa.describe();
  EXPECT_EQ(which(), "a");
}

TEST_F(Concurrent, AKilledBuildsStagingFolderIsRemovedByTheNext) {
  // SIGKILL cannot be handled: a build killed while staging leaves its staging folder beside
  // the output (the output itself untouched); the next build removes it.
  rb::Child ca = rb::start({a, {{"SHADEKIT_TEST_STOP_AT", "stage:50"}}});
  int ended = 0;
  ASSERT_TRUE(rb::wait_stopped(ca, &ended)) << ended;
  ::kill(ca.pid, SIGKILL);
  EXPECT_TRUE(rb::finish(ca).killed_by(SIGKILL));
  std::vector<std::string> extra = rb::extra_entries(t.path(), {"out"});
  ASSERT_EQ(extra.size(), 1u);
  EXPECT_EQ(extra[0].rfind(".out.shadekit-staging-", 0), 0u) << extra[0];
  EXPECT_EQ(rb::first_difference(rb::snapshot(out), old), "");
  rb::Outcome ob = rb::run({b});
  EXPECT_TRUE(ob.exited(0)) << ob.describe();
  EXPECT_EQ(which(), "b");
}

TEST_F(Concurrent, ANewFolderMadeMeanwhileIsWrittenFileByFile) {
  // a, into a folder that did not exist, stops just before renaming its staging folder into
  // place; b makes the folder meanwhile. a then writes into b's folder, file by file.
  std::error_code ec;
  fs::remove_all(out, ec);
  ASSERT_TRUE(rb::run({a}).exited(0));
  const rb::Snapshot new_a = rb::snapshot(out);
  fs::remove_all(out, ec);
  rb::Child ca = rb::start({a, {{"SHADEKIT_TEST_STOP_AT", "commit:0"}}});
  int ended = 0;
  ASSERT_TRUE(rb::wait_stopped(ca, &ended)) << ended;
  ASSERT_TRUE(rb::run({b}).exited(0));
  ::kill(ca.pid, SIGCONT);
  rb::Outcome oa = rb::finish(ca);
  EXPECT_TRUE(oa.exited(0)) << oa.describe();
  EXPECT_EQ(rb::first_difference(rb::snapshot(out), new_a), "");
  EXPECT_EQ(rb::extra_entries(t.path(), {"out"}), std::vector<std::string>{});
}

TEST_F(Concurrent, ProgramsBuiltAtOnceIntoOneFolderAreAllKept) {
  // One command per program into the same folder, at once: what CMake's shadekit_add_shaders
  // runs. Each program's files are its own: the result is what the builds one after the
  // other write.
  const std::vector<std::string> programs = {"lambert", "toon", "gouraud", "uber"};
  std::error_code ec;
  fs::remove_all(out, ec);
  for (const auto& p : programs) ASSERT_TRUE(rb::run({rb::build_args(out, {"--program", p})}).exited(0));
  const rb::Snapshot sequential = rb::snapshot(out);
  for (int round = 0; round < 2; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    fs::remove_all(out, ec);
    std::vector<rb::Child> children;
    for (const auto& p : programs) children.push_back(rb::start({rb::build_args(out, {"--program", p})}));
    for (auto& c : children) {
      rb::Outcome o = rb::finish(c);
      EXPECT_TRUE(o.exited(0)) << o.describe();
    }
    EXPECT_EQ(rb::first_difference(rb::snapshot(out), sequential), "");
    EXPECT_EQ(rb::extra_entries(t.path(), {"out"}), std::vector<std::string>{});
  }
}

}  // namespace
