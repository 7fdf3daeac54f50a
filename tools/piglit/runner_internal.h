// Internal: pieces shared by the session (contexts, requirements) and the executor.
#pragma once
#include <string>

#include "gl/context.h"
#include "piglit/piglit.h"
#include "piglit/shader_test.h"

namespace sk::piglit::detail {

// Runs a parsed test whose requirements are met on `ctx` (current). Fills verdict,
// message and line of `out` (not path / seconds).
void execute_shader_test(const ShaderTest& test, gl::Context& ctx, ShaderTestResult* out);

// Entry points outside sk::gl::Functions (integer vertex attributes), through the
// backend's GetProcAddress; nullptr when absent.
void* get_proc(gl::Backend backend, const char* name);

}  // namespace sk::piglit::detail
