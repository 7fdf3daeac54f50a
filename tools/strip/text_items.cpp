#include "strip/text_items.h"

#include <cctype>
#include <string_view>

namespace sk::strip {

namespace {

bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Comments become one space each (so tokens on either side stay apart); a block comment
// may span lines, hence the state carried from line to line.
std::vector<std::string> strip_comments(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  bool in_block = false;
  for (const auto& l : lines) {
    std::string o;
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (in_block) {
        if (l.compare(i, 2, "*/") == 0) {
          in_block = false;
          ++i;
          o += ' ';
        }
      } else if (l.compare(i, 2, "//") == 0) {
        o += ' ';
        break;
      } else if (l.compare(i, 2, "/*") == 0) {
        in_block = true;
        ++i;
      } else {
        o += l[i];
      }
    }
    out.push_back(std::move(o));
  }
  return out;
}

struct Token {
  std::string_view text;
  std::size_t begin, end;
  int line;
  bool ident;
};

std::vector<Token> tokenize(const std::string& code) {
  static const char* const kOps[] = {"<<=", ">>=", "==", "!=", "<=", ">=", "&&", "||", "^^", "++", "--",
                                     "+=",  "-=",  "*=", "/=", "%=", "&=", "|=", "^=", "<<", ">>"};
  std::vector<Token> out;
  int line = 1;
  std::size_t i = 0;
  while (i < code.size()) {
    char c = code[i];
    if (c == '\n') { ++line; ++i; continue; }
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    std::size_t b = i;
    bool ident = false;
    if (ident_start(c)) {
      while (i < code.size() && ident_char(code[i])) ++i;
      ident = true;
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && i + 1 < code.size() && std::isdigit(static_cast<unsigned char>(code[i + 1])))) {
      // Numbers with exponents and suffixes: 1e-3, 0x1Fu, 2.5lf.
      while (i < code.size() && (ident_char(code[i]) || code[i] == '.' ||
                                 ((code[i] == '-' || code[i] == '+') && (code[i - 1] == 'e' || code[i - 1] == 'E'))))
        ++i;
    } else {
      i += 1;
      for (const char* op : kOps)
        if (code.compare(b, std::string_view(op).size(), op) == 0) {
          i = b + std::string_view(op).size();
          break;
        }
    }
    out.push_back({std::string_view(code).substr(b, i - b), b, i, line, ident});
  }
  return out;
}

bool opens(std::string_view t) { return t == "(" || t == "[" || t == "{"; }
bool closes(std::string_view t) { return t == ")" || t == "]" || t == "}"; }

// Declarators of tokens [a, b): identifiers at nesting depth 0 outside initializers that a
// ';', ',', '=' or an array size follows ("float[3] a" declares a, not float).
void declarators(const std::vector<Token>& t, std::size_t a, std::size_t b, std::vector<std::string>* out) {
  int depth = 0;
  bool init = false;
  for (std::size_t k = a; k < b; ++k) {
    std::string_view s = t[k].text;
    if (opens(s)) ++depth;
    else if (closes(s)) --depth;
    if (depth != 0) continue;
    if (s == "=") init = true;
    else if (s == "," || s == ";") init = false;
    if (init || !t[k].ident || k + 1 >= b) continue;
    std::size_t n = k + 1;
    while (n < b && t[n].text == "[") {  // skip [..][..] to what follows the array sizes
      int d = 0;
      for (; n < b; ++n) {
        if (t[n].text == "[") ++d;
        else if (t[n].text == "]" && --d == 0) break;
      }
      ++n;
    }
    std::string_view next = n < b ? t[n].text : std::string_view(";");
    if (next == ";" || next == "," || next == "=") out->emplace_back(s);
  }
}

Item classify(const std::vector<Token>& t, std::size_t a, std::size_t b, bool function_body) {
  Item it;
  it.begin = t[a].begin;
  it.end = t[b - 1].end;
  it.first_line = t[a].line;
  it.last_line = t[b - 1].line;
  for (std::size_t k = a; k < b; ++k)
    if (t[k].ident) it.identifiers.emplace(t[k].text);
  // Top-level '(' (not layout's) and '{', and whether `const` or '=' came first.
  std::size_t paren = b, brace = b;
  int depth = 0;
  bool seen_assign = false;
  for (std::size_t k = a; k < b; ++k) {
    std::string_view s = t[k].text;
    if (depth == 0) {
      if (s == "=") seen_assign = true;
      if (s == "const" && !seen_assign) it.is_const = true;
      if (s == "(" && paren == b && !seen_assign && k > a && t[k - 1].ident && t[k - 1].text != "layout") paren = k;
      if (s == "{" && brace == b) brace = k;
    }
    if (opens(s)) ++depth;
    else if (closes(s)) --depth;
  }
  if (paren != b) it.name = t[paren - 1].text;
  if (function_body) {
    it.kind = ItemKind::Function;
    return it;
  }
  if (t[a].text == "precision") {
    it.kind = ItemKind::Precision;
    return it;
  }
  if (brace == b) {
    declarators(t, a, b, &it.declared);
    return it;
  }
  // An aggregate: members between the braces, declarators after the closing one.
  std::size_t close = brace;
  for (int d = 0; close < b; ++close) {
    if (opens(t[close].text)) ++d;
    else if (closes(t[close].text) && --d == 0) break;
  }
  bool is_struct = false;
  for (std::size_t k = a; k < brace; ++k)
    if (t[k].text == "struct") {
      is_struct = true;
      if (k + 1 < brace) it.name = t[k + 1].text;
    }
  if (!is_struct && brace > a && t[brace - 1].ident) it.name = t[brace - 1].text;
  it.kind = is_struct ? ItemKind::Struct : ItemKind::Block;
  if (!is_struct) declarators(t, brace + 1, close, &it.declared);
  if (close < b) declarators(t, close + 1, b, &it.declared);
  return it;
}

// "#  define NAME(...) value": the directive's name and the identifiers after it.
Directive parse_directive(const std::string& text, int first, int last) {
  Directive d;
  d.first_line = first;
  d.last_line = last;
  std::size_t i = text.find('#') + 1;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
  std::size_t b = i;
  while (i < text.size() && ident_char(text[i])) ++i;
  d.name = text.substr(b, i - b);
  std::vector<std::string> ids;
  for (std::size_t k = i; k < text.size();) {
    if (ident_start(text[k])) {
      std::size_t s = k;
      while (k < text.size() && ident_char(text[k])) ++k;
      ids.push_back(text.substr(s, k - s));
    } else if (std::isdigit(static_cast<unsigned char>(text[k]))) {
      while (k < text.size() && (ident_char(text[k]) || text[k] == '.')) ++k;
    } else {
      ++k;
    }
  }
  std::size_t first_id = 0;
  if ((d.name == "define" || d.name == "undef") && !ids.empty()) d.macro = ids[first_id++];
  for (std::size_t k = first_id; k < ids.size(); ++k) d.identifiers.insert(ids[k]);
  return d;
}

}  // namespace

bool is_conditional(const std::string& n) {
  return n == "if" || n == "ifdef" || n == "ifndef" || n == "elif" || n == "else" || n == "endif";
}

TextModel parse_text(const std::vector<std::string>& raw) {
  TextModel m;
  m.lines = strip_comments(raw);
  m.directive_of.assign(m.lines.size(), -1);
  // Directive lines, with their '\' continuations.
  for (std::size_t i = 0; i < m.lines.size(); ++i) {
    const std::string& l = m.lines[i];
    std::size_t p = l.find_first_not_of(" \t");
    if (p == std::string::npos || l[p] != '#') continue;
    std::size_t j = i;
    std::string joined = l;
    while (j + 1 < m.lines.size() && !m.lines[j].empty() && m.lines[j].back() == '\\') {
      joined.back() = ' ';
      joined += m.lines[++j];
    }
    m.directives.push_back(parse_directive(joined, static_cast<int>(i) + 1, static_cast<int>(j) + 1));
    for (std::size_t k = i; k <= j; ++k) m.directive_of[k] = static_cast<int>(m.directives.size()) - 1;
    i = j;
  }
  for (std::size_t i = 0; i < m.lines.size(); ++i) {
    m.line_start.push_back(m.code.size());
    if (m.directive_of[i] < 0) m.code += m.lines[i];
    m.code += '\n';
  }
  // Top-level items: a ';' at depth 0 ends one; so does the '}' closing a function body
  // (a '{' at depth 0 right after ')'). A struct's or block's '}' does not: its ';' does.
  std::vector<Token> t = tokenize(m.code);
  std::size_t start = 0;
  int depth = 0;
  bool body = false;
  for (std::size_t k = 0; k < t.size(); ++k) {
    std::string_view s = t[k].text;
    if (s == "{" && depth == 0 && k > start && t[k - 1].text == ")") body = true;
    if (opens(s)) ++depth;
    else if (closes(s)) --depth;
    bool end = depth == 0 && ((s == ";" && !body) || (s == "}" && body));
    if (depth < 0) depth = 0;  // stray closer: the compiler accepted the text, so never here
    if (!end) continue;
    m.items.push_back(classify(t, start, k + 1, body));
    start = k + 1;
    body = false;
  }
  if (start < t.size()) m.items.push_back(classify(t, start, t.size(), false));
  return m;
}

}  // namespace sk::strip
