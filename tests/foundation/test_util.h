// Helpers for the foundation tests: temporary folders, files, running the CLI.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ft {

namespace fs = std::filesystem;

// A fresh folder under the system temp dir, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> n{0};
    path_ = fs::temp_directory_path() /
            ("sk-ft-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& rel) const { return path_ / rel; }
  // Writes (creating parent folders) and returns the absolute path.
  fs::path write(const std::string& rel, const std::string& content) const {
    fs::path p = path_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << content;
    return p;
  }

 private:
  fs::path path_;
};

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) {
    if (c == '\'') o += "'\\''";
    else o += c;
  }
  return o + "'";
}

struct CliResult {
  int code = -1;
  std::string out, err;
};

inline const char* cli_path() { return SHADEKIT_BINARY_DIR "/tools/cli/shadekit"; }

// Runs `shadekit ARGS` (args already shell-quoted where needed) in folder cwd.
inline CliResult run_cli(const std::string& args, const fs::path& cwd) {
  static std::atomic<int> n{0};
  fs::path base = fs::temp_directory_path() /
                  ("sk-ft-cli-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
  std::string cmd = "cd " + shell_quote(cwd.string()) + " && " + shell_quote(cli_path()) + " " +
                    args + " >" + shell_quote(base.string() + ".out") + " 2>" +
                    shell_quote(base.string() + ".err");
  int st = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
  r.out = read_file(base.string() + ".out");
  r.err = read_file(base.string() + ".err");
  std::error_code ec;
  fs::remove(base.string() + ".out", ec);
  fs::remove(base.string() + ".err", ec);
  return r;
}

// Every regular file below root, relative path -> content.
inline std::vector<std::pair<std::string, std::string>> tree(const fs::path& root) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file())
      out.emplace_back(fs::relative(e.path(), root).generic_string(), read_file(e.path()));
  std::sort(out.begin(), out.end());
  return out;
}

inline std::string source_dir() {
  const char* e = std::getenv("SHADEKIT_SOURCE_DIR");
  return e ? e : SHADEKIT_SOURCE_DIR;
}

}  // namespace ft
