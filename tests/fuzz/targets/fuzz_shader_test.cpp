// piglit .shader_test files (piglit/shader_test.h), through the parser's public entry point,
// in memory. A malformed file must be rejected with "FILE:LINE: error: ..."; a parsed one must
// hold at least the numbers each command's execution reads.
#include <string>

#include "fuzz_support.h"
#include "piglit/shader_test.h"

namespace {

using sk::piglit::CmdKind;

// What the executor reads for a uniform: matCxR with C x R floats, float and vecN with 1 to 4
// floats, the integer types with 1 to 4 integers. (A name may be empty: the uniform is then
// not found, a failure of the test, not of the parser.)
void check_uniform(const sk::piglit::Command& c, const std::string& where) {
  const std::string& t = c.type;
  SKFUZZ_CHECK(!t.empty(), where);
  if (t.rfind("mat", 0) == 0) {
    SKFUZZ_CHECK(t.size() == 6 && t[3] >= '2' && t[3] <= '4' && t[4] == 'x' && t[5] >= '2' && t[5] <= '4', where);
    SKFUZZ_CHECK(c.f.size() == static_cast<std::size_t>((t[3] - '0') * (t[5] - '0')), where);
  } else if (t.rfind("float", 0) == 0 || t.rfind("vec", 0) == 0) {
    SKFUZZ_CHECK(!c.f.empty() && c.f.size() <= 4, where);
  } else {
    SKFUZZ_CHECK(!c.i.empty() && c.i.size() <= 4, where);
  }
}

void check_command(const sk::piglit::Command& c) {
  const std::string where = std::to_string(c.line) + ": " + c.text;
  SKFUZZ_CHECK(c.line >= 1, where);
  switch (c.kind) {
    case CmdKind::ClearColor:
    case CmdKind::DrawRect: SKFUZZ_CHECK(c.f.size() >= 4, where); break;
    case CmdKind::Ortho: SKFUZZ_CHECK(c.f.empty() || c.f.size() >= 4, where); break;
    case CmdKind::Tolerance:
      SKFUZZ_CHECK(c.count >= 0 && c.count <= 4 && c.f.size() >= static_cast<std::size_t>(c.count), where);
      break;
    case CmdKind::DrawArrays: SKFUZZ_CHECK(c.i.size() >= 2, where); break;  // GL checks the values
    case CmdKind::Probe: {
      std::size_t want = (c.rgba ? 4 : 3) + (c.all ? 0 : c.rect ? 4 : 2);
      SKFUZZ_CHECK(c.f.size() >= want, where);
      break;
    }
    case CmdKind::Uniform: check_uniform(c, where); break;
    default: break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (256u << 10)) return 0;
  std::string text(skfuzz::as_text(data, size));
  sk::piglit::ParseResult r = sk::piglit::parse_shader_test_text(text, "fuzz.shader_test");
  if (!r.ok) {
    SKFUZZ_CHECK(r.error.rfind("fuzz.shader_test:", 0) == 0 &&
                     r.error.find(": error: ") != std::string::npos,
                 "rejection without FILE:LINE: error: '" + r.error + "'");
    return 0;
  }
  const sk::piglit::ShaderTest& t = r.test;
  SKFUZZ_CHECK(!t.shaders.empty() || !t.skip_reason.empty(), "parsed without a shader or a skip");
  SKFUZZ_CHECK(t.width >= 1 && t.width <= 8192 && t.height >= 1 && t.height <= 8192, "SIZE");
  for (const auto& s : t.shaders) SKFUZZ_CHECK(s.line >= 1 && s.stage != 0, "shader section");
  std::size_t columns = 0;
  for (const auto& c : t.vertex_columns) {
    SKFUZZ_CHECK(c.components >= 1 && c.components <= 4 && !c.name.empty(), "vertex column");
    columns += static_cast<std::size_t>(c.components);
  }
  for (const auto& row : t.vertex_rows) SKFUZZ_CHECK(row.size() == columns, "vertex data row");
  for (const auto& c : t.commands) check_command(c);
  return 0;
}
