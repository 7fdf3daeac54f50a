#include "fuzz_support.h"

#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

namespace skfuzz {
namespace fs = std::filesystem;

namespace {

fs::path* g_dir = nullptr;

void remove_temp_dir() {
  if (!g_dir) return;
  std::error_code ec;
  fs::remove_all(*g_dir, ec);
}

}  // namespace

const fs::path& temp_dir() {
  if (!g_dir) {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/skfuzz-XXXXXX";
    if (!::mkdtemp(pattern.data())) {
      std::perror("skfuzz: mkdtemp");
      std::abort();
    }
    g_dir = new fs::path(fs::path(pattern).lexically_normal());
    std::atexit(remove_temp_dir);
  }
  return *g_dir;
}

fs::path write_temp(const std::string& name, std::string_view bytes) {
  fs::path p = temp_dir() / name;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "skfuzz: cannot write %s\n", p.c_str());
    std::abort();
  }
  return p;
}

void touch_temp(const std::string& name) { write_temp(name, {}); }

void violated(const char* condition, const std::string& detail, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: fuzz property failed: %s\n  %s\n", file, line, condition,
               detail.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace skfuzz
