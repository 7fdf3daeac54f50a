// The lines of user code a variant really compiles: the variant's text with #if/#ifdef
// evaluated (prelude macros, __VERSION__, GL_ES, -D defines), mapped back through the line map.
#include <cctype>
#include <sstream>

#include "lint/internal.h"
#include "resolve/macros.h"

namespace sk::lint {

namespace {

std::string strip_line_comment(const std::string& s) {
  auto p = s.find("//");
  return p == std::string::npos ? s : s.substr(0, p);
}

void apply_define(MacroTable* t, std::string_view rest) {
  std::size_t i = 0;
  while (i < rest.size() && (std::isalnum(static_cast<unsigned char>(rest[i])) || rest[i] == '_')) ++i;
  if (i == 0) return;
  std::string name(rest.substr(0, i));
  bool fn = i < rest.size() && rest[i] == '(';
  std::string value;
  if (fn) {
    auto close = rest.find(')', i);
    value = close == std::string_view::npos ? "" : std::string(rest.substr(close + 1));
  } else {
    value = std::string(rest.substr(i));
  }
  auto b = value.find_first_not_of(" \t");
  value = b == std::string::npos ? "" : value.substr(b);
  t->define(name, value, fn);
}

}  // namespace

std::vector<ActiveLine> active_lines(const Variant& v) {
  MacroTable macros;
  macros.define("__VERSION__", std::to_string(v.target.version));
  if (v.target.es) {
    macros.define("GL_ES", "1");
    if (v.stage == Stage::Fragment) macros.define("GL_FRAGMENT_PRECISION_HIGH", "1");
  }
  struct Cond {
    bool parent, taken, active;
  };
  std::vector<Cond> stack;
  auto active = [&] { return stack.empty() || stack.back().active; };
  std::vector<ActiveLine> out;
  std::istringstream in(v.text_plain);
  std::string text;
  int n = 0;
  while (std::getline(in, text)) {
    ++n;
    std::string_view name, rest;
    std::string code = strip_line_comment(text);
    if (split_directive(code, &name, &rest)) {
      std::string err;
      if (name == "ifdef" || name == "ifndef" || name == "if") {
        bool cond = false;
        if (active()) {
          std::string id(rest.substr(0, rest.find_first_of(" \t")));
          if (name == "ifdef") cond = macros.defined(id);
          else if (name == "ifndef") cond = !macros.defined(id);
          else cond = macros.evaluate(rest, &err).value_or(0) != 0;
        }
        bool p = active();
        stack.push_back({p, p && cond, p && cond});
      } else if (name == "elif" && !stack.empty()) {
        Cond& c = stack.back();
        c.active = c.parent && !c.taken && macros.evaluate(rest, &err).value_or(0) != 0;
        c.taken = c.taken || c.active;
      } else if (name == "else" && !stack.empty()) {
        Cond& c = stack.back();
        c.active = c.parent && !c.taken;
        c.taken = true;
      } else if (name == "endif" && !stack.empty()) {
        stack.pop_back();
        if (auto loc = v.map.lookup(n); loc && loc->file.rfind("<shadekit prelude", 0) != 0)
          out.push_back({n, loc->file, loc->line, text});
        continue;
      } else if (active() && name == "define") {
        apply_define(&macros, rest);
      } else if (active() && name == "undef") {
        macros.undefine(std::string(rest.substr(0, rest.find_first_of(" \t"))));
      }
    }
    if (!active() && !(split_directive(code, &name, &rest) &&
                       (name == "ifdef" || name == "ifndef" || name == "if")))
      continue;
    auto loc = v.map.lookup(n);
    if (!loc || loc->file.rfind("<shadekit prelude", 0) == 0) continue;
    out.push_back({n, loc->file, loc->line, text});
  }
  return out;
}

std::vector<std::pair<int, std::string>> identifiers(const std::string& s, bool* in_comment) {
  std::vector<std::pair<int, std::string>> ids;
  std::size_t i = 0;
  auto word = [&](std::size_t k) {
    return k < s.size() && (std::isalnum(static_cast<unsigned char>(s[k])) || s[k] == '_');
  };
  while (i < s.size()) {
    if (*in_comment) {
      auto e = s.find("*/", i);
      if (e == std::string::npos) return ids;
      *in_comment = false;
      i = e + 2;
      continue;
    }
    char c = s[i];
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') break;
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      *in_comment = true;
      i += 2;
      continue;
    }
    if (c == '"') {
      auto e = s.find('"', i + 1);
      i = e == std::string::npos ? s.size() : e + 1;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      while (i < s.size() && (word(i) || s[i] == '.')) ++i;
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t b = i;
      while (word(i)) ++i;
      ids.emplace_back(static_cast<int>(b) + 1, s.substr(b, i - b));
      continue;
    }
    ++i;
  }
  return ids;
}

}  // namespace sk::lint
