// The ctest replay of the fuzz targets (docs/fuzzing.md): every file named, or found under a
// folder named, is fed to the target's entry point in a child process of its own, so one
// crashing input is counted and the others still run. Built with the normal compiler (g++
// here, the sanitized tree included), every target in one binary: each harness is compiled
// with LLVMFuzzerTestOneInput renamed to skfuzz_NAME. The libFuzzer binaries do not use it.
//   fuzz_replay TARGET FILE|DIR...   one line per failing input, then "N passed, N failed"
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

#include "fuzz_support.h"

#define X(name) extern "C" int skfuzz_##name(const std::uint8_t* data, std::size_t size);
#include "targets.def"
#undef X

namespace fs = std::filesystem;

namespace {

using Entry = int (*)(const std::uint8_t*, std::size_t);

struct Target {
  const char* name;
  Entry entry;
};

const Target kTargets[] = {
#define X(name) {#name, &skfuzz_##name},
#include "targets.def"
#undef X
};

std::vector<fs::path> inputs_of(int argc, char** argv) {
  std::vector<fs::path> out;
  for (int i = 2; i < argc; ++i) {
    fs::path p = argv[i];
    if (fs::is_directory(p)) {
      std::vector<fs::path> in_dir;
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file() && e.path().filename().string()[0] != '.') in_dir.push_back(e.path());
      std::sort(in_dir.begin(), in_dir.end());
      out.insert(out.end(), in_dir.begin(), in_dir.end());
    } else {
      out.push_back(p);
    }
  }
  return out;
}

// 0 when the input ran to the end; otherwise a description of how the child ended.
std::string run_one(Entry entry, const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "cannot read the file";
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::fflush(nullptr);
  pid_t pid = ::fork();
  if (pid < 0) return std::string("fork: ") + std::strerror(errno);
  if (pid == 0) {
    entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    std::fflush(nullptr);
    std::exit(0);  // runs the sanitizers' leak check and the temporary folder's removal
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "exit status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

int main(int argc, char** argv) {
  Entry entry = nullptr;
  for (const Target& t : kTargets)
    if (argc >= 2 && std::strcmp(argv[1], t.name) == 0) entry = t.entry;
  if (argc < 3 || !entry) {
    std::fprintf(stderr, "usage: %s TARGET FILE|DIR...\n  targets:", argv[0]);
    for (const Target& t : kTargets) std::fprintf(stderr, " %s", t.name);
    std::fprintf(stderr, "\n");
    return 2;
  }
  std::vector<fs::path> files = inputs_of(argc, argv);
  // The children's temporary folders go below one of this run's, removed at the end, so an
  // input that crashes (and skips its child's clean-up) leaves nothing behind.
  const char* base = std::getenv("TMPDIR");
  std::string scratch = std::string(base && *base ? base : "/tmp") + "/skfuzz-replay-XXXXXX";
  if (!::mkdtemp(scratch.data())) {
    std::perror("fuzz_replay: mkdtemp");
    return 2;
  }
  ::setenv("TMPDIR", scratch.c_str(), 1);
  int passed = 0, failed = 0;
  for (const auto& f : files) {
    std::string why = run_one(entry, f);
    if (why.empty()) {
      ++passed;
    } else {
      ++failed;
      std::printf("FAIL %s: %s\n", f.c_str(), why.c_str());
    }
  }
  if (files.empty()) {
    std::printf("no inputs found\n");
    ++failed;
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed ? 1 : 0;
}
