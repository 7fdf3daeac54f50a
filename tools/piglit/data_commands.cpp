// [test] commands that set data: "uniform" (shader_runner's set_uniform: types by prefix),
// "texture rgbw|miptree|checkerboard|shadow2D|shadow1D" and "texparameter" (piglit_display,
// handle_texparameter), read with shader_runner's own patterns.
#include <fmt/format.h>

#include <cstdio>
#include <map>

#include "piglit/scan.h"
#include "piglit/shader_test.h"

namespace sk::piglit::detail {

using namespace scan;

bool parse_texture(const char* line, Command* c) {
  int u = 0, w = 0, h = 0, level = 0, n = 0;
  char fmt_name[32] = {0};
  float col[8];
  c->kind = CmdKind::Texture;
  if (std::sscanf(line, "texture rgbw %d ( %d", &u, &w) == 2) {
    n = std::sscanf(line, "texture rgbw %d ( %d , %d ) %31s", &u, &w, &h, fmt_name);
    if (n < 3) return false;
    if (n == 4) return false;  // an internal format: outside the subset (caller skips)
    c->tex = TexKind::Rgbw;
    c->i = {u, w, h};
    return true;
  }
  if (std::sscanf(line, "texture rgbw 1D %d", &u) == 1) {
    c->tex = TexKind::Rgbw1D;
    c->i = {u, 4, 1};
    return true;
  }
  if (std::sscanf(line, "texture rgbw 3D %d", &u) == 1) {
    c->tex = TexKind::Rgbw3D;
    c->i = {u, 2, 2};
    return true;
  }
  if (std::sscanf(line, "texture miptree %d", &u) == 1) {
    c->tex = TexKind::Miptree;
    c->i = {u, 8, 8};
    return true;
  }
  if (std::sscanf(line, "texture checkerboard %d %d ( %d , %d ) ( %f , %f , %f , %f ) ( %f , %f , %f , %f )",
                  &u, &level, &w, &h, col + 0, col + 1, col + 2, col + 3, col + 4, col + 5, col + 6,
                  col + 7) == 12) {
    c->tex = TexKind::Checkerboard;
    c->i = {u, w, h, level};
    c->f.assign(col, col + 8);
    return true;
  }
  if (std::sscanf(line, "texture shadow2D %d ( %d , %d )", &u, &w, &h) == 3) {
    c->tex = TexKind::Shadow2D;
    c->i = {u, w, h};
    return true;
  }
  if (std::sscanf(line, "texture shadow1D %d ( %d )", &u, &w) == 2) {
    c->tex = TexKind::Shadow1D;
    c->i = {u, w, 1};
    return true;
  }
  return false;
}

// "texparameter TARGET NAME VALUE" for the 2D and 1D targets (shader_runner's tables).
bool parse_texparameter(const char* rest, Command* c, std::string* error) {
  static const std::map<std::string, GLenum> targets = {
      {"1D", 0x0DE0}, {"2D", GL_TEXTURE_2D}, {"3D", 0x806F}};
  static const std::map<std::string, std::pair<GLenum, std::map<std::string, GLint>>> params = {
      {"compare_func", {0x884D, {{"greater", GL_GREATER}, {"gequal", GL_GEQUAL}, {"less", GL_LESS},
                                 {"lequal", GL_LEQUAL}, {"equal", GL_EQUAL}, {"notequal", GL_NOTEQUAL},
                                 {"never", GL_NEVER}, {"always", GL_ALWAYS}}}},
      {"depth_mode", {0x884B, {{"intensity", 0x8049}, {"luminance", 0x1909}, {"alpha", GL_ALPHA}, {"red", 0x1903}}}},
      {"min", {GL_TEXTURE_MIN_FILTER, {{"nearest_mipmap_nearest", GL_NEAREST_MIPMAP_NEAREST},
                                       {"linear_mipmap_nearest", GL_LINEAR_MIPMAP_NEAREST},
                                       {"nearest_mipmap_linear", GL_NEAREST_MIPMAP_LINEAR},
                                       {"linear_mipmap_linear", GL_LINEAR_MIPMAP_LINEAR},
                                       {"nearest", GL_NEAREST}, {"linear", GL_LINEAR}}}},
      {"mag", {GL_TEXTURE_MAG_FILTER, {{"nearest", GL_NEAREST}, {"linear", GL_LINEAR}}}},
      {"wrap_s", {GL_TEXTURE_WRAP_S, {{"repeat", GL_REPEAT}, {"clamp_to_edge", GL_CLAMP_TO_EDGE}, {"clamp_to_border", 0x812D}}}},
      {"wrap_t", {GL_TEXTURE_WRAP_T, {{"repeat", GL_REPEAT}, {"clamp_to_edge", GL_CLAMP_TO_EDGE}, {"clamp_to_border", 0x812D}}}}};
  c->kind = CmdKind::TexParameter;
  std::string t = word(rest, &rest), p = word(rest, &rest);
  auto ti = targets.find(t);
  if (ti == targets.end()) return false;  // caller: a skip
  c->target = ti->second;
  // Numeric ones: lod_bias (strtod, glTexParameterf), max_level and base_level (strtol).
  if (p == "lod_bias" || p == "max_level" || p == "base_level") {
    c->pname = p == "lod_bias" ? 0x8501 : p == "max_level" ? 0x813D : 0x813C;
    c->f = {static_cast<float>(std::strtod(rest, nullptr))};
    c->i = {std::strtol(rest, nullptr, 10)};
    return true;
  }
  std::string v = word(rest, &rest);
  auto pi = params.find(p);
  if (pi == params.end()) return false;
  auto vi = pi->second.second.find(v);
  if (vi == pi->second.second.end()) {
    *error = fmt::format("Bad {} at: {}", p, v);
    return false;
  }
  c->pname = pi->second.first;
  c->i = {vi->second};
  return true;
}

// "uniform TYPE NAME VALUES": shader_runner's set_uniform, types by prefix.
bool parse_uniform(const char* rest, Command* c, std::string* unsupported) {
  c->kind = CmdKind::Uniform;
  c->type = word(rest, &rest);
  c->name = word(rest, &rest);
  const std::string& t = c->type;
  auto starts = [&](const char* p) { return t.rfind(p, 0) == 0; };
  auto digit = [&](std::size_t k) { return k < t.size() && t[k] >= '2' && t[k] <= '4' ? t[k] - '0' : 0; };
  if (starts("float")) { floats(rest, 1, &c->f); return true; }
  if (starts("int64_t") || starts("uint64_t") || starts("double") || starts("dvec") || starts("i64vec") ||
      starts("u64vec") || starts("dmat")) {
    *unsupported = "unsupported uniform type '" + t + "'";
    return true;
  }
  if (starts("int")) { ints(rest, 1, false, &c->i); return true; }
  if (starts("uint")) { ints(rest, 1, true, &c->i); return true; }
  if (starts("vec") && digit(3)) { floats(rest, static_cast<std::size_t>(digit(3)), &c->f); return true; }
  if (starts("ivec") && digit(4)) { ints(rest, static_cast<std::size_t>(digit(4)), false, &c->i); return true; }
  if (starts("uvec") && digit(4)) { ints(rest, static_cast<std::size_t>(digit(4)), true, &c->i); return true; }
  if (starts("mat") && digit(3)) {
    int cols = digit(3), rows = t.size() > 4 && t[4] == 'x' ? digit(5) : cols;
    if (rows) {
      c->type = fmt::format("mat{}x{}", cols, rows);
      floats(rest, static_cast<std::size_t>(cols * rows), &c->f);
      return true;
    }
  }
  // shader_runner's set_uniform falls out of its switch without setting anything.
  *unsupported = "unsupported uniform type '" + t + "'";
  return true;
}

}  // namespace sk::piglit::detail
