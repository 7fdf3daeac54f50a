// Helpers for the run-time API tests: a copy of the bundled package to edit, and saves the
// way editors make them.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>

#include "../foundation/test_util.h"

namespace apitest {

namespace fs = std::filesystem;

// manifest.toml and glsl/ of the source tree, copied into dir (manifest replaced when given).
inline fs::path copy_package(const ft::TempDir& dir, const std::string& manifest = "") {
  fs::path src = ft::source_dir();
  fs::copy(src / "glsl", dir / "glsl", fs::copy_options::recursive);
  if (manifest.empty()) fs::copy_file(src / "manifest.toml", dir / "manifest.toml");
  else dir.write("manifest.toml", manifest);
  return dir / "manifest.toml";
}

// An editor's save: a temporary file beside the target, renamed over it.
inline void save_by_rename(const fs::path& file, const std::string& text) {
  fs::path tmp = file.parent_path() / ("." + file.filename().string() + ".swp");
  std::ofstream(tmp, std::ios::binary | std::ios::trunc) << text;
  fs::rename(tmp, file);
}

// A save in place (truncate and write the same inode).
inline void save_in_place(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

}  // namespace apitest
