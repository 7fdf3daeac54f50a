// [test] command lines -> Command (piglit's syntax); number helpers shared by the parser.
#include <fmt/format.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <map>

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
    *out = neg ? -static_cast<std::int64_t>(u) : static_cast<std::int64_t>(u);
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

namespace {

// Everything after the keyword words, with piglit's "(x, y)" punctuation (and a stray
// trailing ";", which shader_runner ignores) turned into spaces.
std::vector<std::string> numbers_after(const std::string& line, std::size_t words) {
  auto tok = split_ws(line);
  std::string rest;
  for (std::size_t k = words; k < tok.size(); ++k) rest += tok[k] + " ";
  for (char& ch : rest)
    if (ch == '(' || ch == ')' || ch == ',' || ch == ';') ch = ' ';
  return split_ws(rest);
}

bool floats(const std::vector<std::string>& toks, std::size_t want, std::vector<float>* out,
            const std::string& line, std::string* error) {
  if (toks.size() != want) {
    *error = fmt::format("'{}': expected {} numbers, got {}", line, want, toks.size());
    return false;
  }
  for (const auto& t : toks) {
    float v = 0;
    if (!parse_float(t, &v)) {
      *error = fmt::format("bad number '{}' in '{}'", t, line);
      return false;
    }
    out->push_back(v);
  }
  return true;
}

const std::map<std::string, GLenum>& draw_modes() {
  static const std::map<std::string, GLenum> m = {
      {"GL_POINTS", GL_POINTS}, {"GL_LINES", GL_LINES}, {"GL_LINE_STRIP", GL_LINE_STRIP},
      {"GL_LINE_LOOP", GL_LINE_LOOP}, {"GL_TRIANGLES", GL_TRIANGLES},
      {"GL_TRIANGLE_STRIP", GL_TRIANGLE_STRIP}, {"GL_TRIANGLE_FAN", GL_TRIANGLE_FAN},
      {"GL_QUADS", 0x0007}, {"GL_QUAD_STRIP", 0x0008}, {"GL_POLYGON", 0x0009}};
  return m;
}

// Number of values a uniform type takes; 0 = unsupported, negative = integer type.
int uniform_arity(const std::string& t, bool* integer) {
  *integer = false;
  if (t == "float") return 1;
  if (t == "int" || t == "uint" || t == "bool") { *integer = true; return 1; }
  if (t.size() == 4 && t.rfind("vec", 0) == 0 && t[3] >= '2' && t[3] <= '4') return t[3] - '0';
  if (t.size() == 5 && (t[0] == 'i' || t[0] == 'u' || t[0] == 'b') && t.substr(1, 3) == "vec" &&
      t[4] >= '2' && t[4] <= '4') {
    *integer = true;
    return t[4] - '0';
  }
  if (t.rfind("mat", 0) == 0) {
    if (t.size() == 4 && t[3] >= '2' && t[3] <= '4') return (t[3] - '0') * (t[3] - '0');
    if (t.size() == 6 && t[4] == 'x' && t[3] >= '2' && t[3] <= '4' && t[5] >= '2' && t[5] <= '4')
      return (t[3] - '0') * (t[5] - '0');
  }
  return 0;
}

}  // namespace

bool parse_command(const std::string& line, int line_no, Command* c, std::string* unsupported,
                   std::string* error) {
  c->line = line_no;
  c->text = line;
  auto tok = split_ws(line);
  const std::string& w0 = tok[0];
  auto w = [&](std::size_t k) { return k < tok.size() ? tok[k] : std::string(); };
  auto unsup = [&]() {
    *unsupported = "unsupported command '" + line + "'";
    return true;
  };
  if (w0 == "clear" && tok.size() == 1) {
    c->kind = CmdKind::Clear;
    return true;
  }
  if (w0 == "clear" && w(1) == "color") {
    c->kind = CmdKind::ClearColor;
    return floats(numbers_after(line, 2), 4, &c->f, line, error);
  }
  if (w0 == "draw" && w(1) == "rect") {
    c->kind = CmdKind::DrawRect;
    std::size_t skip = 2;
    if (w(2) == "ortho") { c->ortho = true; skip = 3; }
    else if (!w(2).empty() && std::isalpha(static_cast<unsigned char>(w(2)[0]))) return unsup();
    return floats(numbers_after(line, skip), 4, &c->f, line, error);
  }
  if (w0 == "draw" && w(1) == "arrays") {
    auto it = draw_modes().find(w(2));
    if (it == draw_modes().end()) {
      if (w(2).rfind("GL_", 0) == 0 || w(2) == "instanced") return unsup();
      *error = "bad draw mode '" + w(2) + "' in '" + line + "'";
      return false;
    }
    c->kind = CmdKind::DrawArrays;
    c->mode = it->second;
    std::int64_t first = 0, count = 0;
    if (tok.size() != 5 || !parse_int(tok[3], &first) || !parse_int(tok[4], &count) ||
        first < 0 || count < 0) {
      *error = "'" + line + "': want draw arrays MODE FIRST COUNT";
      return false;
    }
    c->i = {first, count};
    return true;
  }
  if (w0 == "ortho") {
    c->kind = CmdKind::Ortho;
    auto nums = numbers_after(line, 1);
    if (nums.empty()) return true;
    return floats(nums, 4, &c->f, line, error);
  }
  if (w0 == "uniform") {
    c->kind = CmdKind::Uniform;
    c->type = w(1);
    c->name = w(2);
    bool integer = false;
    int n = uniform_arity(c->type, &integer);
    if (n == 0) {
      if (tok.size() < 3) { *error = "'" + line + "': want uniform TYPE NAME VALUES"; return false; }
      return unsup();
    }
    if (tok.size() != static_cast<std::size_t>(3 + n)) {
      *error = fmt::format("'{}': uniform {} takes {} values, got {}", line, c->type, n,
                           tok.size() < 3 ? 0 : tok.size() - 3);
      return false;
    }
    for (std::size_t k = 3; k < tok.size(); ++k) {
      if (integer) {
        std::int64_t v = 0;
        if (!parse_int(tok[k], &v)) {
          if (c->type[0] == 'b' && (tok[k] == "true" || tok[k] == "false")) v = tok[k] == "true";
          else { *error = "bad integer '" + tok[k] + "' in '" + line + "'"; return false; }
        }
        c->i.push_back(v);
      } else {
        float v = 0;
        if (!parse_float(tok[k], &v)) { *error = "bad number '" + tok[k] + "' in '" + line + "'"; return false; }
        c->f.push_back(v);
      }
    }
    return true;
  }
  if (w0 == "tolerance") {
    c->kind = CmdKind::Tolerance;
    auto nums = numbers_after(line, 1);
    return floats(nums, nums.size() == 1 ? 1 : 4, &c->f, line, error);
  }
  if (w0 == "link" && tok.size() == 2 && (w(1) == "error" || w(1) == "success")) {
    c->kind = w(1) == "error" ? CmdKind::LinkError : CmdKind::LinkSuccess;
    return true;
  }
  // probe [all|rect] rgb|rgba ..., relative probe [rect] rgb|rgba ...
  std::size_t k = 0;
  if (w0 == "relative") { c->relative = true; k = 1; }
  if (w(k) == "probe") {
    ++k;
    if (w(k) == "all" && !c->relative) { c->all = true; ++k; }
    else if (w(k) == "rect") { c->rect = true; ++k; }
    if (w(k) != "rgb" && w(k) != "rgba") return unsup();
    c->kind = CmdKind::Probe;
    c->rgba = w(k) == "rgba";
    std::size_t channels = c->rgba ? 4 : 3;
    std::size_t coords = c->all ? 0 : c->rect ? 4 : 2;
    return floats(numbers_after(line, k + 1), coords + channels, &c->f, line, error);
  }
  return unsup();
}

}  // namespace sk::piglit::detail
