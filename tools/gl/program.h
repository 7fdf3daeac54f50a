// Compiling and linking GLSL programs with their info logs (build_program).
#pragma once
#include <string>
#include <vector>

#include "gl/functions.h"

namespace sk::gl {

struct ShaderStageSource {
  GLenum type;       // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_GEOMETRY_SHADER, ...
  std::string text;
};

struct BuildResult {
  bool ok = false;
  GLuint program = 0;                     // 0 unless ok && keep
  std::vector<std::string> compile_logs;  // one per stage, in input order (may be empty)
  std::string link_log;                   // empty when linking was not reached
  int failed_stage = -1;                  // index of the first stage that failed to compile
  // Where it failed: "compile (stage N)", "link", or "" when ok.
  std::string failure() const;
};

// Compiles every stage (all logs collected even after a failure), links if all compiled,
// and keeps the program only when `keep` and the build succeeded (deleted otherwise).
// Shader objects are always deleted. Attribute/frag-data locations must come from
// layout() qualifiers, or call build_program with keep and relink yourself.
BuildResult build_program(const Functions& gl, const std::vector<ShaderStageSource>& stages,
                          bool keep);

// "vertex", "fragment", "geometry", "tess_control", "tess_evaluation", "compute".
const char* stage_name(GLenum type);

}  // namespace sk::gl
