// .shader_test parser: sections, [require], [vertex data]; [test] lines go to commands.cpp.
#include <fmt/format.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "piglit/shader_test.h"

namespace sk::piglit {

bool compare(Compare op, double a, double b) {
  switch (op) {
    case Compare::GE: return a >= b;
    case Compare::GT: return a > b;
    case Compare::LE: return a <= b;
    case Compare::LT: return a < b;
    case Compare::EQ: return a == b;
    case Compare::NE: return a != b;
  }
  return false;
}

const char* compare_name(Compare op) {
  switch (op) {
    case Compare::GE: return ">=";
    case Compare::GT: return ">";
    case Compare::LE: return "<=";
    case Compare::LT: return "<";
    case Compare::EQ: return "=";
    case Compare::NE: return "!=";
  }
  return "?";
}

namespace {

enum class Section { None, Require, Shader, VertexData, Test, Ignored };

bool parse_compare(const std::string& s, Compare* op) {
  if (s == ">=") *op = Compare::GE;
  else if (s == ">") *op = Compare::GT;
  else if (s == "<=") *op = Compare::LE;
  else if (s == "<") *op = Compare::LT;
  else if (s == "=" || s == "==") *op = Compare::EQ;
  else if (s == "!=") *op = Compare::NE;
  else return false;
  return true;
}

// "1.10" -> 110 (GLSL, minor_digits 2) or "3.0" -> 30 (GL, minor_digits 1).
bool parse_version(const std::string& s, bool glsl, int* num) {
  auto dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 >= s.size()) return false;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (k != dot && !std::isdigit(static_cast<unsigned char>(s[k]))) return false;
  // Versions are "1.10", "4.60", "3.2": a part of more than 3 digits is not one (and its
  // atoi would overflow).
  if (dot > 3 || s.size() - dot - 1 > 3) return false;
  int major = std::atoi(s.substr(0, dot).c_str());
  std::string minor_s = s.substr(dot + 1);
  int minor = std::atoi(minor_s.c_str());
  if (glsl) {
    if (minor_s.size() == 1) minor *= 10;
    *num = major * 100 + minor;
  } else {
    if (minor_s.size() > 1) minor /= 10;
    *num = major * 10 + minor;
  }
  return true;
}

// Shader sections piglit knows that we do not run: a skip, not an error.
bool is_known_unsupported_section(const std::string& name) {
  static const char* const prefixes[] = {
      "vertex shader", "fragment shader", "geometry shader", "geometry layout",
      "tessellation control shader", "tessellation evaluation shader", "compute shader",
      "vertex program", "fragment program"};
  for (const char* p : prefixes)
    if (name.rfind(p, 0) == 0) return true;
  return false;
}

class Parser {
 public:
  Parser(const std::string& path) { r_.test.path = path; }

  ParseResult run(const std::string& text) {
    text_ = &text;
    std::size_t pos = 0;
    int n = 0;
    while (pos < text.size()) {
      std::size_t eol = text.find('\n', pos);
      std::string raw = text.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
      next_line_ = eol == std::string::npos ? text.size() : eol + 1;
      pos = next_line_;
      ++n;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      if (!line(raw, n)) return std::move(r_);
    }
    if (!seen_any_shader_) return fail(n > 0 ? n : 1, "no shader section");
    r_.ok = true;
    return std::move(r_);
  }

 private:
  ParseResult fail(int line, const std::string& what) {
    r_.ok = false;
    r_.error = fmt::format("{}:{}: error: {}", r_.test.path, line, what);
    return ParseResult{false, {}, r_.error};
  }
  bool error(int line, const std::string& what) {
    r_.error = fmt::format("{}:{}: error: {}", r_.test.path, line, what);
    return false;
  }
  void skip(int line, const std::string& why) {
    if (r_.test.skip_reason.empty()) {
      r_.test.skip_reason = why;
      r_.test.skip_line = line;
    }
  }

  bool line(const std::string& raw, int n) {
    if (!raw.empty() && raw[0] == '[') return header(raw, n);
    if (section_ == Section::Shader) {
      r_.test.shaders.back().text += raw;
      r_.test.shaders.back().text += '\n';
      return true;
    }
    std::string t = detail::trim(raw);
    if (t.empty() || t[0] == '#') return true;
    switch (section_) {
      case Section::None: return true;  // shader_runner ignores text before the first section
      case Section::Require: return require(t, n);
      case Section::VertexData: return vertex_data(t, n);
      case Section::Test: return command(t, n);
      default: return true;
    }
  }

  bool header(const std::string& raw, int n) {
    std::string t = detail::trim(raw);
    if (t.size() < 3 || t.back() != ']') return error(n, "malformed section header '" + t + "'");
    std::string name = t.substr(1, t.size() - 2);
    ShaderTest& st = r_.test;
    if (name == "require") {
      section_ = Section::Require;
    } else if (name == "vertex shader" || name == "fragment shader" ||
               name == "vertex shader passthrough") {
      ShaderSection s;
      s.stage = name[0] == 'v' ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER;
      s.passthrough = name == "vertex shader passthrough";
      s.line = n;
      // shader_runner adds "#version" from [require] unless strstr finds "#version " in the
      // text from this section on (to the end of the file, later sections included).
      s.version_follows = text_->find("#version ", next_line_) != std::string::npos;
      st.shaders.push_back(s);
      seen_any_shader_ = true;
      section_ = s.passthrough ? Section::Ignored : Section::Shader;
    } else if (name == "vertex data") {
      section_ = Section::VertexData;
      st.vertex_data_line = n;
    } else if (name == "test") {
      section_ = Section::Test;
    } else if (is_known_unsupported_section(name)) {
      skip(n, "unsupported section [" + name + "]");
      seen_any_shader_ = true;
      section_ = Section::Ignored;
    } else {
      return error(n, "unknown section [" + name + "]");
    }
    return true;
  }

  bool require(const std::string& t, int n) {
    auto tok = detail::split_ws(t);
    ShaderTest& st = r_.test;
    if (tok[0] == "GLSL" || tok[0] == "GL") {
      bool glsl = tok[0] == "GLSL";
      VersionReq v;
      v.line = n;
      bool core = false, compat = false, have_op = false, have_num = false;
      for (std::size_t k = 1; k < tok.size(); ++k) {
        if (tok[k] == "ES") v.es = true;
        else if (tok[k] == "CORE") core = true;
        else if (tok[k] == "COMPAT") compat = true;
        else if (!have_op && parse_compare(tok[k], &v.op)) have_op = true;
        else if (have_op && !have_num && parse_version(tok[k], glsl, &v.num)) have_num = true;
        else return error(n, fmt::format("bad {} requirement '{}'", tok[0], t));
      }
      if (!have_op || !have_num) return error(n, fmt::format("bad {} requirement '{}'", tok[0], t));
      v.present = true;
      (glsl ? st.glsl : st.gl) = v;
      if (v.es) st.api = Api::ES;
      else if (core) st.api = Api::Core;
      else if (compat) st.api = Api::Compat;
      return true;
    }
    if (tok[0] == "SIZE") {
      std::int64_t w = 0, h = 0;
      if (tok.size() != 3 || !detail::parse_int(tok[1], &w) || !detail::parse_int(tok[2], &h) ||
          w <= 0 || h <= 0 || w > 8192 || h > 8192)
        return error(n, "bad SIZE requirement '" + t + "' (want SIZE W H)");
      st.width = static_cast<int>(w);
      st.height = static_cast<int>(h);
      return true;
    }
    bool neg = tok[0][0] == '!';
    std::string name = neg ? tok[0].substr(1) : tok[0];
    if (name.rfind("GL_", 0) == 0 || name.rfind("GL_OES_", 0) == 0) {
      if (tok.size() == 1) {
        st.extensions.push_back({name, neg, n});
        return true;
      }
      LimitReq l;
      l.name = name;
      l.line = n;
      std::int64_t v = 0;
      if (neg || tok.size() != 3 || !parse_compare(tok[1], &l.op) || !detail::parse_int(tok[2], &v))
        return error(n, "bad requirement '" + t + "'");
      l.value = static_cast<long>(v);
      st.limits.push_back(l);
      return true;
    }
    if (tok[0] == "rlimit") {  // shader_runner's piglit_set_rlimit: RLIMIT_AS, in bytes
      std::int64_t v = 0;
      if (tok.size() != 2 || !detail::parse_int(tok[1], &v) || v <= 0)
        return error(n, "Invalid rlimit argument at: " + t);
      st.rlimit_bytes = v;
      return true;
    }
    if (tok[0] == "depthbuffer") return true;  // our framebuffer always has depth
    static const char* const unsupported[] = {"INT", "SSO", "SEPARABLE", "PROGRAM", "fbsize"};
    for (const char* u : unsupported)
      if (tok[0] == u) skip(n, "unsupported requirement '" + t + "'");
    return true;  // any other line: shader_runner's process_requirement ignores it
  }

  bool vertex_data(const std::string& t, int n) {
    ShaderTest& st = r_.test;
    auto tok = detail::split_ws(t);
    if (st.vertex_columns.empty() && st.vertex_rows.empty()) {
      for (const auto& col : tok) {
        std::vector<std::string> parts;
        std::stringstream ss(col);
        for (std::string p; std::getline(ss, p, '/');) parts.push_back(p);
        if (parts.size() < 2 || parts.size() > 3 || parts[0].empty())
          return error(n, "bad vertex data column '" + col + "' (want name/type/dims)");
        VertexColumn c;
        c.name = parts[0];
        std::string type = parts[1], dims = parts.size() == 3 ? parts[2] : parts[1];
        if (parts.size() == 2) type = "float";
        if (type == "float") c.type = GL_FLOAT;
        else if (type == "int") c.type = GL_INT;
        else if (type == "uint") c.type = GL_UNSIGNED_INT;
        else if (type == "double" || type == "byte" || type == "ubyte" || type == "short" ||
                 type == "ushort" || type == "half") {
          skip(n, "unsupported vertex data type '" + type + "'");
          c.type = GL_FLOAT;
        } else {
          return error(n, "bad vertex data type in '" + col + "'");
        }
        std::string d = dims;
        if (d == "float" || d == "int" || d == "uint") d = "1";
        else if (d.size() == 4 && d.rfind("vec", 0) == 0) d = d.substr(3);
        else if (d.size() == 5 && (d[0] == 'i' || d[0] == 'u') && d.substr(1, 3) == "vec")
          d = d.substr(4);
        if (d.size() != 1 || d[0] < '1' || d[0] > '4')
          return error(n, "bad vertex data dimensions in '" + col + "'");
        c.components = d[0] - '0';
        st.vertex_columns.push_back(c);
      }
      return true;
    }
    std::size_t want = 0;
    for (const auto& c : st.vertex_columns) want += static_cast<std::size_t>(c.components);
    if (tok.size() != want)
      return error(n, fmt::format("vertex data row has {} values, the header wants {}",
                                  tok.size(), want));
    std::vector<double> row;
    for (const auto& s : tok) {
      char* end = nullptr;
      double v = std::strtod(s.c_str(), &end);
      if (end == s.c_str() || *end) {
        std::int64_t iv = 0;
        if (!detail::parse_int(s, &iv)) return error(n, "bad number '" + s + "' in vertex data");
        v = static_cast<double>(iv);
      }
      row.push_back(v);
    }
    st.vertex_rows.push_back(std::move(row));
    return true;
  }

  bool command(const std::string& t, int n) {
    Command c;
    std::string unsupported, err;
    if (!detail::parse_command(t, n, &c, &unsupported, &err)) return error(n, err);
    if (!unsupported.empty()) {
      skip(n, unsupported);
      return true;
    }
    r_.test.commands.push_back(std::move(c));
    return true;
  }

  ParseResult r_;
  const std::string* text_ = nullptr;
  std::size_t next_line_ = 0;  // offset of the line after the current one
  Section section_ = Section::None;
  bool seen_any_shader_ = false;
};

}  // namespace

ParseResult parse_shader_test_text(const std::string& text, const std::string& path) {
  return Parser(path).run(text);
}

ParseResult parse_shader_test_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return ParseResult{false, {}, path + ":0: error: cannot read the file"};
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_shader_test_text(ss.str(), path);
}

}  // namespace sk::piglit
