// Forked worker processes that send records back through a pipe each, for the parallel build
// on processes (build/process_build.h); nothing here knows what the records say.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include <vector>

namespace sk {

struct WorkerExit {
  int pid = -1;
  std::string bytes;   // everything the worker wrote
  int status = 0;      // waitpid's
  double user_ms = 0, system_ms = 0;
  // "" when it exited with status 0, else "was killed by signal 9 (Killed)" or "exited with
  // status 3".
  std::string how() const;
};

// Forks `count` workers, one after the other, from this (single-threaded) process. Worker w
// runs body(w, fd): it writes its records to fd (write_record) and never returns (_exit);
// it has none of the other workers' pipes, and dies with this process (PR_SET_PDEATHSIG).
// Returns once every worker has exited and all it wrote has been read: a worker's pipe counts
// as read when the worker is gone and the pipe empty (a child of the worker may hold it
// open). If this throws (no pipe, no fork), the workers forked so far are killed and waited
// for: none is left behind, none a zombie.
std::vector<WorkerExit> run_worker_processes(std::size_t count, const std::function<void(std::size_t, int)>& body);

// A record: its length (u32), then the bytes. In a worker; exits the worker with status 4
// when the parent is gone.
void write_record(int fd, const std::string& bytes);
// The record at *at of a worker's bytes (advancing *at); false at the end or at a record cut
// short (the worker stopped while writing it).
bool next_record(const std::string& bytes, std::size_t* at, std::string_view* record);

}  // namespace sk
