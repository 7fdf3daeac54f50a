// Helpers for the lint tests: write a shader into a temp folder and lint it.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "lint/lint.h"

namespace sk::lint::test {

inline std::filesystem::path temp_dir() {
  auto d = std::filesystem::temp_directory_path() / ("shadekit-lint-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

inline std::filesystem::path write(const std::string& name, const std::string& text) {
  auto p = temp_dir() / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p;
}

inline std::vector<Target> targets(std::initializer_list<const char*> names) {
  std::vector<Target> t;
  for (const char* n : names) t.push_back(*parse_target(n));
  return t;
}

inline LintReport lint_text(const std::string& name, const std::string& text,
                            std::initializer_list<const char*> ts = {"120", "330", "100es"}) {
  auto p = write(name, text);
  std::vector<std::filesystem::path> inc = {std::filesystem::path(SHADEKIT_SOURCE_DIR) / "glsl"};
  return lint_files({p}, targets(ts), inc, LintOptions{});
}

inline int count(const LintReport& r, const std::string& rule) {
  int n = 0;
  for (const auto& f : r.findings) n += f.rule == rule;
  return n;
}

inline std::string dump(const LintReport& r) { return format_text(r); }

}  // namespace sk::lint::test
