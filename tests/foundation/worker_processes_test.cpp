// Worker processes of the parallel build (build/worker_processes.h): records come back whole and
// in order, a worker that dies is reported by how it died, a record cut short is not read.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <string>
#include <string_view>
#include <vector>

#include "build/worker_processes.h"

namespace {

std::vector<std::string> records(const std::string& bytes) {
  std::vector<std::string> r;
  std::size_t at = 0;
  for (std::string_view rec; sk::next_record(bytes, &at, &rec);) r.emplace_back(rec);
  return r;
}

TEST(foundationWorkerProcesses, EveryWorkerSendsItsRecordsInOrder) {
  // A record bigger than a pipe's buffer (64 KiB) makes the parent read while the worker writes.
  const std::string big(300000, 'x');
  auto exits = sk::run_worker_processes(3, [&](std::size_t w, int fd) {
    sk::write_record(fd, "worker " + std::to_string(w));
    sk::write_record(fd, big);
    sk::write_record(fd, "");
    _exit(0);
  });
  ASSERT_EQ(exits.size(), 3u);
  for (std::size_t w = 0; w < exits.size(); ++w) {
    EXPECT_EQ(exits[w].how(), "") << w;
    auto r = records(exits[w].bytes);
    ASSERT_EQ(r.size(), 3u) << w;
    EXPECT_EQ(r[0], "worker " + std::to_string(w));
    EXPECT_EQ(r[1], big);
    EXPECT_EQ(r[2], "");
    EXPECT_GT(exits[w].pid, 0);
  }
}

TEST(foundationWorkerProcesses, AWorkerThatDiesIsReportedByHowItDied) {
  auto exits = sk::run_worker_processes(3, [&](std::size_t w, int fd) {
    sk::write_record(fd, "started");
    if (w == 1) raise(SIGKILL);
    if (w == 2) _exit(3);
    _exit(0);
  });
  ASSERT_EQ(exits.size(), 3u);
  EXPECT_EQ(exits[0].how(), "");
  EXPECT_EQ(exits[1].how(), "was killed by signal 9 (Killed)");
  EXPECT_EQ(exits[2].how(), "exited with status 3");
  for (const auto& e : exits) EXPECT_EQ(records(e.bytes), std::vector<std::string>{"started"});
}

TEST(foundationWorkerProcesses, ARecordCutShortIsNotRead) {
  auto exits = sk::run_worker_processes(1, [&](std::size_t, int fd) {
    sk::write_record(fd, "whole");
    const unsigned char head[4] = {100, 0, 0, 0};  // says 100 bytes follow; 5 do
    (void)!write(fd, head, 4);
    (void)!write(fd, "short", 5);
    _exit(0);
  });
  ASSERT_EQ(exits.size(), 1u);
  EXPECT_EQ(records(exits[0].bytes), std::vector<std::string>{"whole"});
}

}  // namespace
