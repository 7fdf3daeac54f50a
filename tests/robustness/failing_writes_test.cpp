// Writes that fail: a file size limit (RLIMIT_FSIZE, with SIGXFSZ at its default, which
// would end a process that does not ignore it), a full disk (a 1 MiB tmpfs), a read-only
// folder (a read-only tmpfs or bind mount; chmod where the tests do not run as root), a
// folder nobody may write (/proc/self), a failure halfway through the commit
// (SHADEKIT_TEST_FAIL_AT) and a folder in the way of a file: each gives exit 1 and one error
// line naming the file or folder with the reason; the output folder stays byte for byte as
// it was and no staging folder or temporary file is left.
#include <gtest/gtest.h>

#include <sched.h>
#include <sys/mount.h>
#include <sys/statvfs.h>

#include <cstring>

#include "robustness_util.h"

namespace {

namespace fs = std::filesystem;

class FailingWrites : public ::testing::Test {
 protected:
  void SetUp() override { use(t.path()); }

  // The output folder at root/out, with its old state.
  void use(const fs::path& root) {
    parent = root;
    out = root / "out";
    args = rb::build_args(out);
    files = rb::planned(args);
    ASSERT_GE(files.size(), 80u);
    rb::make_old_output(out, files);
    old = rb::snapshot(out);
  }

  // Exit 1, one error line with `what` in it, the folder as it was, nothing beside it.
  void expect_refused(const rb::Outcome& o, const std::string& what) {
    EXPECT_TRUE(o.exited(1)) << o.describe();
    EXPECT_EQ(rb::error_lines(o.output), 1) << o.output;
    EXPECT_NE(o.output.find(what), std::string::npos) << "no '" << what << "' in:\n" << o.output;
    EXPECT_NE(o.output.find("nothing written"), std::string::npos) << o.output;
    EXPECT_EQ(rb::first_difference(rb::snapshot(out), old), "");
    EXPECT_EQ(rb::extra_entries(parent, {"out"}), std::vector<std::string>{});
  }

  // A private mount namespace with a tmpfs at t/mnt (root only, where the machine allows
  // one). False with *why when it cannot be had.
  bool tmpfs(const std::string& options, std::string* why) {
    if (::unshare(CLONE_NEWNS) != 0) return *why = std::string("unshare(CLONE_NEWNS): ") + std::strerror(errno), false;
    if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
      return *why = std::string("mount --make-rprivate /: ") + std::strerror(errno), false;
    mnt = t / "mnt";
    fs::create_directories(mnt);
    if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, options.c_str()) != 0)
      return *why = std::string("mount tmpfs: ") + std::strerror(errno), false;
    return true;
  }

  void TearDown() override {
    for (auto it = mounts.rbegin(); it != mounts.rend(); ++it) ::umount2(it->c_str(), MNT_DETACH);
    if (!mnt.empty()) ::umount2(mnt.c_str(), MNT_DETACH);
    if (!chmodded.empty()) {
      std::error_code ec;
      for (const auto& p : chmodded) fs::permissions(p, fs::perms::owner_all, fs::perm_options::add, ec);
    }
  }

  ft::TempDir t;
  fs::path parent, out, mnt;
  std::vector<std::string> args;
  std::vector<fs::path> files, mounts, chmodded;
  rb::Snapshot old;
};

TEST_F(FailingWrites, FileSizeLimit) {
  for (rlim_t limit : {rlim_t{0}, rlim_t{64 << 10}}) {
    SCOPED_TRACE("RLIMIT_FSIZE " + std::to_string(limit));
    rb::Spawn s{args};
    s.file_size_limit = limit;
    rb::Outcome o = rb::run(s);
    expect_refused(o, ": cannot write the file: File too large");
    EXPECT_NE(o.output.find("error: " + out.string() + "/"), std::string::npos) << "the file is named:\n" << o.output;
  }
  // Into a folder that does not exist: it still does not.
  std::error_code ec;
  fs::remove_all(out, ec);
  rb::Spawn s{args};
  s.file_size_limit = 64 << 10;
  rb::Outcome o = rb::run(s);
  EXPECT_TRUE(o.exited(1)) << o.describe();
  EXPECT_EQ(rb::error_lines(o.output), 1) << o.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(rb::extra_entries(parent, {}), std::vector<std::string>{});
}

TEST_F(FailingWrites, FullDisk) {
  std::string why;
  if (!tmpfs("size=1m", &why)) GTEST_SKIP() << "no small tmpfs here (" << why << "); FileSizeLimit covers a failing write";
  use(mnt);
  struct statvfs before {}, after {};
  ASSERT_EQ(::statvfs(mnt.c_str(), &before), 0);
  expect_refused(rb::run({args}), ": cannot write the file: No space left on device");
  ASSERT_EQ(::statvfs(mnt.c_str(), &after), 0);
  EXPECT_EQ(after.f_bfree, before.f_bfree) << "the staged files were not all removed";
}

TEST_F(FailingWrites, ReadOnlyFolder) {
  std::string why;
  if (tmpfs("size=16m", &why)) {
    use(mnt);
    ASSERT_EQ(::mount(nullptr, mnt.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr), 0) << std::strerror(errno);
    expect_refused(rb::run({args}), "Read-only file system");
    return;
  }
  // No mounts here: chmod, which stops writes unless this runs as root.
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.is_directory()) chmodded.push_back(e.path());
  chmodded.push_back(out);
  chmodded.push_back(parent);
  const auto write = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
  for (const auto& p : chmodded) fs::permissions(p, write, fs::perm_options::remove);
  if (::access(out.c_str(), W_OK) == 0)
    GTEST_SKIP() << "root without a mount namespace (" << why << "): nothing makes a folder read-only here; "
                 << "UnwritableFolderUnderProc and FileSizeLimit cover refused writes";
  expect_refused(rb::run({args}), "Permission denied");
}

TEST_F(FailingWrites, ReadOnlySubfolder) {
  // out/330 a read-only bind mount of itself: same file system, another mount, so its files
  // are staged beside them (a rename cannot cross mounts), and that fails before anything
  // changes anywhere in the folder.
  std::string why;
  if (!tmpfs("size=16m", &why)) GTEST_SKIP() << "no mounts here (" << why << ")";
  use(mnt);
  fs::path sub = out / "330";
  ASSERT_EQ(::mount(sub.c_str(), sub.c_str(), nullptr, MS_BIND, nullptr), 0) << std::strerror(errno);
  mounts.push_back(sub);
  ASSERT_EQ(::mount(nullptr, sub.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr), 0) << std::strerror(errno);
  rb::Outcome o = rb::run({args});
  expect_refused(o, "Read-only file system");
  EXPECT_NE(o.output.find(out.string() + "/330/"), std::string::npos) << o.output;
  // And writable again, the same build goes through (staged beside the files in out/330).
  ASSERT_EQ(::mount(nullptr, sub.c_str(), nullptr, MS_REMOUNT | MS_BIND, nullptr), 0) << std::strerror(errno);
  rb::Outcome ok = rb::run({args});
  EXPECT_TRUE(ok.exited(0)) << ok.describe();
  EXPECT_EQ(rb::snapshot(out).at("330/lambert.vert").substr(0, 9), "#version ");
  EXPECT_EQ(rb::extra_entries(parent, {"out"}), std::vector<std::string>{});
  for (const auto& [rel, bytes] : rb::snapshot(out)) EXPECT_EQ(rel.find(".shadekit-"), std::string::npos) << rel;
}

TEST_F(FailingWrites, UnwritableFolderUnderProc) {
  // /proc/self/fd exists and nobody, root included, can create anything in it; under
  // /proc/self no folder can be made.
  for (const char* dir : {"/proc/self/fd", "/proc/self/shadekit-out"}) {
    SCOPED_TRACE(dir);
    rb::Outcome o = rb::run({rb::build_args(dir)});
    EXPECT_TRUE(o.exited(1)) << o.describe();
    EXPECT_EQ(rb::error_lines(o.output), 1) << o.output;
    EXPECT_NE(o.output.find(std::string("error: ") + dir), std::string::npos) << o.output;
  }
}

TEST_F(FailingWrites, FailureHalfwayThroughTheCommitIsUndone) {
  // The files before it were already swapped in (and one made that did not exist, with
  // include/ perhaps): all put back, the made ones removed.
  for (std::size_t k : {std::size_t{1}, files.size() / 2, files.size() - 1}) {
    SCOPED_TRACE("commit:" + std::to_string(k));
    rb::Outcome o = rb::run({args, {{"SHADEKIT_TEST_FAIL_AT", "commit:" + std::to_string(k)}}});
    expect_refused(o, ": cannot replace the file: Input/output error");
  }
  // From a folder with less in it, so the commit also makes folders.
  std::error_code ec;
  fs::remove_all(out / "include", ec);
  fs::remove_all(out / "300es", ec);
  old = rb::snapshot(out);
  expect_refused(rb::run({args, {{"SHADEKIT_TEST_FAIL_AT", "commit:" + std::to_string(files.size() - 1)}}}),
                 "Input/output error");
}

TEST_F(FailingWrites, AFolderInTheWayOfAFile) {
  fs::path in_the_way = out / "330" / "toon.frag";
  std::error_code ec;
  fs::remove(in_the_way, ec);
  fs::create_directories(in_the_way / "inside");
  old = rb::snapshot(out);
  expect_refused(rb::run({args}), in_the_way.string() + ": a folder is in the way of the file");
}

}  // namespace
