// Helpers for the piglit runner tests: .shader_test files written to a temp folder.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace piglit_test {

inline std::filesystem::path write_test(const std::string& name, const std::string& text) {
  auto dir = std::filesystem::temp_directory_path() / ("sk-piglit-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  auto p = dir / (name + ".shader_test");
  std::ofstream(p) << text;
  return p;
}

inline std::filesystem::path fixture(const std::string& name) {
  return std::filesystem::path(PIGLIT_FIXTURES) / name;
}

// A GLSL 1.10 file drawing a full-window rect with the given fragment body, then `test`.
inline std::string solid(const std::string& frag_decls, const std::string& frag_body,
                         const std::string& test, const std::string& require = "GLSL >= 1.10\n") {
  return "[require]\n" + require +
         "\n[vertex shader]\nvoid main() { gl_Position = gl_Vertex; }\n"
         "\n[fragment shader]\n" + frag_decls + "\nvoid main() {\n" + frag_body + "\n}\n"
         "\n[test]\n" + test;
}

}  // namespace piglit_test
