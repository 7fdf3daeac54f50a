// [test] command lines -> Command, read the way piglit's shader_runner reads them
// (tests/shaders/shader_runner.c, piglit_display; piglit 0~git20220119):
// - a command is a literal prefix after leading blanks ("clear" matches "clear" and "clearx");
//   the commands are tried in shader_runner's order, so "clear color " wins over "clear";
// - numbers are read as strtod/strtoll read them, as many as the command takes, stopping at
//   the first thing that is not one: extra numbers, a trailing comma or "# comment" are
//   ignored; a missing value is 0 (shader_runner leaves it undefined);
// - "( x , y )" forms are matched with sscanf and shader_runner's own patterns: a line that
//   does not match falls through to the next command, as there.
// A command shader_runner knows but we do not run is a skip; one it does not know at all is
// an error (shader_runner fails the test with "unknown command").
#include <fmt/format.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>

#include "piglit/scan.h"
#include "piglit/shader_test.h"

namespace sk::piglit::detail {

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> split_ws(const std::string& s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    std::size_t b = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

bool parse_int(const std::string& tok, std::int64_t* out) {
  if (tok.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const char* s = tok.c_str();
  bool neg = s[0] == '-';
  if ((neg ? s[1] == '0' && (s[2] == 'x' || s[2] == 'X') : s[0] == '0' && (s[1] == 'x' || s[1] == 'X'))) {
    unsigned long long u = std::strtoull(neg ? s + 1 : s, &end, 16);
    if (*end || errno) return false;
    // The bit pattern of a 64-bit value; negated, only magnitudes up to 2^63 exist.
    constexpr unsigned long long kMin = 1ull << 63;
    if (neg && u > kMin) return false;
    *out = !neg ? static_cast<std::int64_t>(u) : u == kMin ? INT64_MIN : -static_cast<std::int64_t>(u);
    return true;
  }
  long long v = std::strtoll(s, &end, 10);
  if (end == s || *end || errno) return false;
  *out = v;
  return true;
}

bool parse_float(const std::string& tok, float* out) {
  if (tok.size() > 2 && tok[0] == '0' && (tok[1] == 'x' || tok[1] == 'X')) {
    std::int64_t bits = 0;
    if (!parse_int(tok, &bits)) return false;
    auto u = static_cast<std::uint32_t>(bits);
    std::memcpy(out, &u, sizeof u);
    return true;
  }
  char* end = nullptr;
  errno = 0;
  float v = std::strtof(tok.c_str(), &end);
  if (end == tok.c_str() || *end) return false;
  *out = v;
  return true;
}

// data_commands.cpp
bool parse_texture(const char* line, Command* c);
bool parse_texparameter(const char* rest, Command* c, std::string* error);
bool parse_uniform(const char* rest, Command* c, std::string* unsupported);

namespace {

using namespace scan;

const std::map<std::string, GLenum>& draw_modes() {
  static const std::map<std::string, GLenum> m = {
      {"GL_POINTS", GL_POINTS}, {"GL_LINES", GL_LINES}, {"GL_LINE_STRIP", GL_LINE_STRIP},
      {"GL_LINE_LOOP", GL_LINE_LOOP}, {"GL_TRIANGLES", GL_TRIANGLES},
      {"GL_TRIANGLE_STRIP", GL_TRIANGLE_STRIP}, {"GL_TRIANGLE_FAN", GL_TRIANGLE_FAN},
      {"GL_QUADS", 0x0007}, {"GL_QUAD_STRIP", 0x0008}, {"GL_POLYGON", 0x0009},
      {"GL_LINES_ADJACENCY", 0x000A}, {"GL_LINE_STRIP_ADJACENCY", 0x000B},
      {"GL_TRIANGLES_ADJACENCY", 0x000C}, {"GL_TRIANGLE_STRIP_ADJACENCY", 0x000D},
      {"GL_PATCHES", 0x000E}};
  return m;
}

// shader_runner's enable_table.
bool enable_cap(const std::string& w, GLenum* cap) {
  static const std::map<std::string, GLenum> m = {
      {"GL_CLIP_PLANE0", 0x3000}, {"GL_CLIP_PLANE1", 0x3001}, {"GL_CLIP_PLANE2", 0x3002},
      {"GL_CLIP_PLANE3", 0x3003}, {"GL_CLIP_PLANE4", 0x3004}, {"GL_CLIP_PLANE5", 0x3005},
      {"GL_CLIP_PLANE6", 0x3006}, {"GL_CLIP_PLANE7", 0x3007},
      {"GL_VERTEX_PROGRAM_TWO_SIDE", 0x8643}, {"GL_PROGRAM_POINT_SIZE", 0x8642},
      {"GL_DEPTH_TEST", GL_DEPTH_TEST}, {"GL_DEPTH_CLAMP", 0x864F}};
  auto it = m.find(w);
  if (it == m.end()) return false;
  *cap = it->second;
  return true;
}

// Commands shader_runner knows that we do not run: a skip (prefixes, in its spelling).
bool known_unsupported(const char* s) {
  static const char* const prefixes[] = {
      "active shader program", "atomic counter", "compute", "draw rect patch", "draw rect ortho patch",
      "draw instanced rect", "draw arrays instanced", "depthfunc", "fb ", "blit ", "image texture",
      "memory barrier", "blend barrier", "fbfetch barrier", "viewport", "probe depth", "probe ssbo",
      "probe atomic counter", "probe xfb", "relative probe rect rgba int", "polygon mode", "ssbo",
      "xfb ", "texture ", "resident ", "texcoord", "subuniform", "parameter ", "patch parameter",
      "program binary", "provoking vertex", "ubo array index", "block ", "active uniform",
      "verify ", "vertex attrib", "newlist", "endlist", "calllist", "deletelist", "light "};
  for (const char* p : prefixes)
    if (lit(s, p)) return true;
  return false;
}

}  // namespace

bool parse_command(const std::string& text, int line_no, Command* c, std::string* unsupported,
                   std::string* error) {
  c->line = line_no;
  c->text = text;
  const char* line = text.c_str();
  const char* rest = nullptr;
  float v[8];
  int x = 0, y = 0, w = 0, h = 0;
  double d[4];
  char s[32] = {0};
  auto unsup = [&]() {
    *unsupported = "unsupported command '" + text + "'";
    return true;
  };
  auto probe = [&](bool rgba, bool rect, bool all, bool relative, const float* vals, std::size_t n) {
    c->kind = CmdKind::Probe;
    c->rgba = rgba;
    c->rect = rect;
    c->all = all;
    c->relative = relative;
    c->f.assign(vals, vals + n);
    return true;
  };
  // A command of `kind` whose numbers follow: n floats read from `rest`.
  auto with_floats = [&](CmdKind kind, std::size_t n) {
    c->kind = kind;
    floats(rest, n, &c->f);
    return true;
  };
  if (lit(line, "clear color ", &rest)) return with_floats(CmdKind::ClearColor, 4);
  if (lit(line, "clear depth ", &rest)) return with_floats(CmdKind::ClearDepth, 1);
  if (lit(line, "clear")) {
    c->kind = CmdKind::Clear;
    return true;
  }
  if (std::sscanf(line, "clip plane %d %lf %lf %lf %lf", &x, d + 0, d + 1, d + 2, d + 3) == 5) {
    c->kind = CmdKind::ClipPlane;
    c->i = {x};
    c->d.assign(d, d + 4);
    return true;
  }
  if (lit(line, "color ", &rest)) return with_floats(CmdKind::Color, 4);
  if (lit(line, "draw rect tex ", &rest)) {
    c->texcoords = true;
    return with_floats(CmdKind::DrawRect, 8);
  }
  if (lit(line, "draw rect ortho patch ") || lit(line, "draw rect patch ")) return unsup();
  if (lit(line, "draw rect ortho ", &rest) || lit(line, "draw rect ", &rest)) {
    c->ortho = lit(line, "draw rect ortho ");
    return with_floats(CmdKind::DrawRect, 4);
  }
  if (lit(line, "draw instanced rect") || std::sscanf(line, "draw arrays instanced %31s %d %d %d", s, &x, &y, &w) == 4)
    return unsup();
  if (std::sscanf(line, "draw arrays %31s %d %d", s, &x, &y) == 3) {
    auto it = draw_modes().find(s);
    if (it == draw_modes().end()) {
      *error = fmt::format("unknown drawing mode \"{}\"", s);
      return false;
    }
    c->kind = CmdKind::DrawArrays;
    c->mode = it->second;
    c->i = {x, y};
    return true;
  }
  bool dis = lit(line, "disable ", &rest);
  if (dis || lit(line, "enable ", &rest)) {
    c->kind = dis ? CmdKind::Disable : CmdKind::Enable;
    std::string cap = word(rest, &rest);
    if (!enable_cap(cap, &c->cap)) {
      *error = "Bad enable/disable enum at: " + cap;
      return false;
    }
    return true;
  }
  if (lit(line, "frustum", &rest)) return with_floats(CmdKind::Frustum, 6);
  if (lit(line, "hint", &rest)) {
    static const std::map<std::string, GLenum> targets = {
        {"GL_LINE_SMOOTH_HINT", 0x0C52}, {"GL_POLYGON_SMOOTH_HINT", 0x0C53},
        {"GL_TEXTURE_COMPRESSION_HINT", 0x84EF}, {"GL_FRAGMENT_SHADER_DERIVATIVE_HINT", 0x8B8B}};
    static const std::map<std::string, GLenum> modes = {
        {"GL_FASTEST", 0x1101}, {"GL_NICEST", 0x1102}, {"GL_DONT_CARE", 0x1100}};
    c->kind = CmdKind::Hint;
    std::string t = word(rest, &rest), m = word(rest, &rest);
    auto ti = targets.find(t);
    auto mi = modes.find(m);
    if (ti == targets.end() || mi == modes.end()) {
      *error = "Bad hint at: " + t + " " + m;
      return false;
    }
    c->i = {ti->second, mi->second};
    return true;
  }
  if (std::sscanf(line, "ortho %f %f %f %f", v + 0, v + 1, v + 2, v + 3) == 4) {
    c->kind = CmdKind::Ortho;
    c->f.assign(v, v + 4);
    return true;
  }
  if (lit(line, "ortho")) {
    c->kind = CmdKind::Ortho;
    return true;
  }
  if (lit(line, "probe rgba ", &rest)) {
    std::vector<float> f;
    floats(rest, 6, &f);
    return probe(true, false, false, false, f.data(), 6);
  }
  if (std::sscanf(line, "relative probe rgba ( %f , %f ) ( %f , %f , %f , %f )", v + 0, v + 1, v + 2,
                  v + 3, v + 4, v + 5) == 6)
    return probe(true, false, false, true, v, 6);
  if (lit(line, "probe rgb ", &rest)) {
    std::vector<float> f;
    floats(rest, 5, &f);
    return probe(false, false, false, false, f.data(), 5);
  }
  if (std::sscanf(line, "relative probe rgb ( %f , %f ) ( %f , %f , %f )", v + 0, v + 1, v + 2, v + 3,
                  v + 4) == 5)
    return probe(false, false, false, true, v, 5);
  if (std::sscanf(line, "probe rect rgba ( %d , %d , %d , %d ) ( %f , %f , %f , %f )", &x, &y, &w, &h,
                  v + 4, v + 5, v + 6, v + 7) == 8) {
    v[0] = static_cast<float>(x), v[1] = static_cast<float>(y);
    v[2] = static_cast<float>(w), v[3] = static_cast<float>(h);
    return probe(true, true, false, false, v, 8);
  }
  // Not shader_runner's (it has only the rgba form): shadekit's own, for RGB-only checks.
  if (std::sscanf(line, "probe rect rgb ( %d , %d , %d , %d ) ( %f , %f , %f )", &x, &y, &w, &h, v + 4,
                  v + 5, v + 6) == 7) {
    v[0] = static_cast<float>(x), v[1] = static_cast<float>(y);
    v[2] = static_cast<float>(w), v[3] = static_cast<float>(h);
    return probe(false, true, false, false, v, 7);
  }
  if (std::sscanf(line, "relative probe rect rgb ( %f , %f , %f , %f ) ( %f , %f , %f )", v + 0, v + 1,
                  v + 2, v + 3, v + 4, v + 5, v + 6) == 7)
    return probe(false, true, false, true, v, 7);
  if (std::sscanf(line, "relative probe rect rgba ( %f , %f , %f , %f ) ( %f , %f , %f , %f )", v + 0,
                  v + 1, v + 2, v + 3, v + 4, v + 5, v + 6, v + 7) == 8)
    return probe(true, true, false, true, v, 8);
  bool warn = lit(line, "probe warn all rgba ", &rest);
  if (warn || lit(line, "probe all rgba ", &rest)) {
    std::vector<float> f;
    floats(rest, 4, &f);
    probe(true, false, true, false, f.data(), 4);
    c->warn = warn;
    return true;
  }
  if (lit(line, "probe all rgb", &rest)) {
    std::vector<float> f;
    floats(rest, 3, &f);
    return probe(false, false, true, false, f.data(), 3);
  }
  if (lit(line, "tolerance", &rest)) {
    c->kind = CmdKind::Tolerance;
    floats(rest, 4, &c->f);
    const char* p = rest;
    float t = 0;
    while (c->count < 4 && one_float(&p, &t)) ++c->count;
    return true;
  }
  if (lit(line, "shade model smooth") || lit(line, "shade model flat")) {
    c->kind = CmdKind::ShadeModel;
    c->i = {lit(line, "shade model flat") ? 0x1D00 : 0x1D01};
    return true;
  }
  if (lit(line, "texture ")) {
    if (parse_texture(line, c)) return true;
    return unsup();
  }
  if (lit(line, "texparameter ", &rest)) {
    if (parse_texparameter(rest, c, error)) return true;
    if (!error->empty()) return false;
    return unsup();
  }
  if (lit(line, "uniform ", &rest)) return parse_uniform(rest, c, unsupported);
  if (lit(line, "link error")) {
    c->kind = CmdKind::LinkError;
    return true;
  }
  if (lit(line, "link success")) {
    c->kind = CmdKind::LinkSuccess;
    return true;
  }
  if (known_unsupported(line)) return unsup();
  *error = fmt::format("unknown command \"{}\"", text);
  return false;
}

}  // namespace sk::piglit::detail
