// piglit .shader_test files: the parsed model (sections, [require], [test] commands) and the
// parser. Only a subset of piglit's shader_runner is supported; anything outside it is
// recorded as a skip reason (not an error), while a malformed file is rejected with
// "FILE:LINE: error: ...".
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "gl/gl_api.h"

namespace sk::piglit {

enum class Api { Compat, Core, ES };

enum class Compare { GE, GT, LE, LT, EQ, NE };
bool compare(Compare op, double lhs, double rhs);
const char* compare_name(Compare op);

struct VersionReq {
  bool present = false;
  Compare op = Compare::GE;
  int num = 0;      // 110 for GLSL 1.10, 30 for GL 3.0
  bool es = false;
  int line = 0;
};

struct ExtensionReq {
  std::string name;
  bool negate = false;  // "!GL_ARB_foo": must NOT be supported
  int line = 0;
};

struct LimitReq {         // "GL_MAX_VARYING_COMPONENTS >= 60"
  std::string name;
  Compare op = Compare::GE;
  long value = 0;
  int line = 0;
};

struct ShaderSection {
  GLenum stage = 0;       // GL_VERTEX_SHADER / GL_FRAGMENT_SHADER
  std::string text;       // as in the file (no #version added yet)
  int line = 0;           // line of the section header
  bool passthrough = false;
  bool version_follows = false;  // "#version " somewhere from here to the end of the file
};

enum class CmdKind {
  ClearColor, ClearDepth, Clear, DrawRect, DrawArrays, Ortho, Frustum, Uniform, Probe, Tolerance,
  LinkError, LinkSuccess, Enable, Disable, ClipPlane, ShadeModel, Hint, Color, Texture,
  TexParameter
};

// `texture ...` commands (piglit's generated textures).
enum class TexKind { Rgbw, Rgbw1D, Rgbw3D, Shadow2D, Shadow1D, Checkerboard, Miptree };

struct Command {
  CmdKind kind = CmdKind::Clear;
  int line = 0;
  std::string text;               // the line as written (for messages)
  // Numbers as shader_runner reads them: always as many as the command takes (a value the
  // line does not give is 0; shader_runner leaves it undefined).
  std::vector<float> f;           // colors, rects, ortho/frustum planes, float uniforms, tolerance
  std::vector<std::int64_t> i;    // int/uint uniform values; texture unit, size, level
  std::vector<double> d;          // ClipPlane: the plane equation
  // DrawRect: ortho = window coordinates. Ortho: f empty = (0, W, 0, H).
  bool ortho = false;
  // Probe: rgba (4 channels) or rgb; rect / all / relative; f = coords then color.
  bool rgba = false, rect = false, all = false, relative = false, warn = false;
  // Tolerance: how many of the four channels the line sets (the rest keep their value).
  int count = 0;
  // Enable/Disable: the capability; ClipPlane: i = {plane}; ShadeModel, Hint: enums in i.
  GLenum cap = 0;
  // Texture: what to make (i = {unit, width, height[, level]}; Checkerboard: f = two colors).
  TexKind tex = TexKind::Rgbw;
  // TexParameter: target, parameter and value (i[0]; f[0] for lod_bias, set as a float).
  GLenum target = 0, pname = 0;
  // DrawArrays: mode; f unused, i = {first, count}.
  GLenum mode = 0;
  // Uniform: GLSL type and name (a name that starts with a digit is a location).
  std::string type, name;
  // DrawRect "draw rect tex": f = x y w h, then the texture rectangle tx ty tw th.
  bool texcoords = false;
};

struct VertexColumn {
  std::string name;
  GLenum type = GL_FLOAT;   // GL_FLOAT, GL_INT, GL_UNSIGNED_INT
  int components = 4;
};

struct ShaderTest {
  std::string path;
  VersionReq glsl, gl;
  Api api = Api::Compat;
  std::vector<ExtensionReq> extensions;
  std::vector<LimitReq> limits;
  int width = 250, height = 250;
  std::int64_t rlimit_bytes = 0;  // "rlimit N": the address-space limit the test runs under
  std::vector<ShaderSection> shaders;
  std::vector<VertexColumn> vertex_columns;
  std::vector<std::vector<double>> vertex_rows;  // one per vertex, all columns flattened
  int vertex_data_line = 0;
  std::vector<Command> commands;
  // Set when the file uses something outside the supported subset: the test is a skip.
  std::string skip_reason;
  int skip_line = 0;
};

struct ParseResult {
  bool ok = false;
  ShaderTest test;
  std::string error;  // "FILE:LINE: error: ..." when !ok
};

ParseResult parse_shader_test_text(const std::string& text, const std::string& path);
ParseResult parse_shader_test_file(const std::string& path);

namespace detail {
// Parses one [test] line (comments and blanks already dropped). Returns false with *error
// for a malformed line; an unsupported command sets *unsupported instead and returns true.
bool parse_command(const std::string& line, int line_no, Command* out, std::string* unsupported,
                   std::string* error);
// piglit's number syntax: decimal or 0x hex (for floats: the IEEE bits).
bool parse_float(const std::string& tok, float* out);
bool parse_int(const std::string& tok, std::int64_t* out);
std::vector<std::string> split_ws(const std::string& s);
std::string trim(const std::string& s);
}  // namespace detail

}  // namespace sk::piglit
