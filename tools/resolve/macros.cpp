#include "resolve/macros.h"

#include <cctype>
#include <set>
#include <stdexcept>
#include <algorithm>
#include <functional>
#include <vector>

namespace sk {

void MacroTable::define(std::string name, std::string value, bool function_like) {
  macros_[std::move(name)] = Macro{std::move(value), function_like};
}

void MacroTable::undefine(const std::string& name) { macros_.erase(name); }

std::vector<std::pair<std::string, std::string>> MacroTable::object_like() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [name, m] : macros_)
    if (!m.function_like) out.emplace_back(name, m.value);
  return out;
}

const std::string* MacroTable::value(const std::string& name) const {
  auto it = macros_.find(name);
  if (it == macros_.end() || it->second.function_like) return nullptr;
  return &it->second.value;
}

bool split_directive(std::string_view code, std::string_view* name, std::string_view* rest) {
  std::size_t i = 0;
  auto ws = [&] { while (i < code.size() && (code[i] == ' ' || code[i] == '\t')) ++i; };
  ws();
  if (i >= code.size() || code[i] != '#') return false;
  ++i;
  ws();
  std::size_t b = i;
  while (i < code.size() && (std::isalnum(static_cast<unsigned char>(code[i])) || code[i] == '_')) ++i;
  *name = code.substr(b, i - b);
  ws();
  std::size_t e = code.size();
  while (e > i && (code[e - 1] == ' ' || code[e - 1] == '\t')) --e;
  *rest = code.substr(i, e - i);
  return true;
}

namespace {

struct Token {
  enum Kind { Num, Ident, Op, End } kind;
  std::string text;
  std::int64_t value = 0;
};

bool tokenize(std::string_view s, std::vector<Token>* out, std::string* error) {
  std::size_t i = 0;
  while (i < s.size()) {
    char c = s[i];
    if (c == ' ' || c == '\t') { ++i; continue; }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t b = i;
      while (i < s.size() && std::isalnum(static_cast<unsigned char>(s[i]))) ++i;
      std::string lit(s.substr(b, i - b));
      while (!lit.empty() && (lit.back() == 'u' || lit.back() == 'U')) lit.pop_back();
      try {
        std::size_t used = 0;
        long long v = std::stoll(lit, &used, 0);
        if (used != lit.size()) throw std::invalid_argument(lit);
        out->push_back({Token::Num, lit, v});
      } catch (...) {
        *error = "'" + std::string(s.substr(b, i - b)) + "' is not an integer";
        return false;
      }
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t b = i;
      while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')) ++i;
      out->push_back({Token::Ident, std::string(s.substr(b, i - b))});
      continue;
    }
    static const char* two[] = {"&&", "||", "==", "!=", "<=", ">=", "<<", ">>"};
    bool matched = false;
    for (const char* t : two) {
      if (s.substr(i, 2) == t) {
        out->push_back({Token::Op, t});
        i += 2;
        matched = true;
        break;
      }
    }
    if (matched) continue;
    if (std::string_view("()!~+-*/%<>&^|?:").find(c) != std::string_view::npos) {
      out->push_back({Token::Op, std::string(1, c)});
      ++i;
      continue;
    }
    *error = std::string("unexpected character '") + c + "' in #if expression";
    return false;
  }
  return true;
}

// Recursive-descent evaluation with C precedence; identifiers are already expanded.
class Parser {
 public:
  Parser(const std::vector<Token>& t, std::string* e) : t_(t), error_(e) {}
  std::optional<std::int64_t> parse() {
    auto v = ternary();
    if (v && peek().kind != Token::End) return fail("unexpected '" + peek().text + "'");
    return v;
  }

 private:
  const Token& peek() const {
    static const Token end{Token::End, "end of line"};
    return pos_ < t_.size() ? t_[pos_] : end;
  }
  bool accept(const char* op) {
    if (peek().kind == Token::Op && peek().text == op) { ++pos_; return true; }
    return false;
  }
  std::optional<std::int64_t> fail(std::string msg) {
    if (error_->empty()) *error_ = std::move(msg);
    return std::nullopt;
  }
  std::optional<std::int64_t> ternary() {
    auto c = binary(0);
    if (!c) return c;
    if (!accept("?")) return c;
    auto a = ternary();
    if (!a || !accept(":")) return fail("expected ':' in #if expression");
    auto b = ternary();
    if (!b) return b;
    return *c ? a : b;
  }
  // Binary levels from loosest to tightest.
  std::optional<std::int64_t> binary(int level) {
    static const std::vector<std::vector<std::string>> levels = {
        {"||"}, {"&&"}, {"|"}, {"^"}, {"&"}, {"==", "!="}, {"<", ">", "<=", ">="},
        {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"}};
    if (level == static_cast<int>(levels.size())) return unary();
    auto lhs = binary(level + 1);
    while (lhs) {
      const Token& t = peek();
      if (t.kind != Token::Op) break;
      const auto& ops = levels[static_cast<std::size_t>(level)];
      if (std::find(ops.begin(), ops.end(), t.text) == ops.end()) break;
      std::string op = t.text;
      ++pos_;
      auto rhs = binary(level + 1);
      if (!rhs) return rhs;
      std::int64_t a = *lhs, b = *rhs;
      if ((op == "/" || op == "%") && b == 0) return fail("division by zero in #if expression");
      if (op == "||") lhs = (a || b);
      else if (op == "&&") lhs = (a && b);
      else if (op == "|") lhs = a | b;
      else if (op == "^") lhs = a ^ b;
      else if (op == "&") lhs = a & b;
      else if (op == "==") lhs = a == b;
      else if (op == "!=") lhs = a != b;
      else if (op == "<") lhs = a < b;
      else if (op == ">") lhs = a > b;
      else if (op == "<=") lhs = a <= b;
      else if (op == ">=") lhs = a >= b;
      else if (op == "<<") lhs = (b < 0 || b > 62) ? 0 : a << b;
      else if (op == ">>") lhs = (b < 0 || b > 62) ? 0 : a >> b;
      else if (op == "+" || op == "-" || op == "*") {
        std::int64_t r = 0;
        bool over = op == "+" ? __builtin_add_overflow(a, b, &r)
                    : op == "-" ? __builtin_sub_overflow(a, b, &r)
                                : __builtin_mul_overflow(a, b, &r);
        if (over) return fail("integer overflow in #if expression");
        lhs = r;
      } else if (a == INT64_MIN && b == -1) return fail("integer overflow in #if expression");
      else if (op == "/") lhs = a / b;
      else lhs = a % b;
    }
    return lhs;
  }
  std::optional<std::int64_t> unary() {
    // Each level is a dozen frames of recursion: a bound keeps a long line off the stack's end
    // (C asks for 63 levels of parentheses).
    if (depth_ >= 64) return fail("#if expression nested too deeply");
    struct Level {
      int& d;
      explicit Level(int& x) : d(++x) {}
      ~Level() { --d; }
    } level(depth_);
    if (accept("!")) { auto v = unary(); return v ? std::optional<std::int64_t>(!*v) : v; }
    if (accept("~")) { auto v = unary(); return v ? std::optional<std::int64_t>(~*v) : v; }
    if (accept("-")) {
      auto v = unary();
      if (v && *v == INT64_MIN) return fail("integer overflow in #if expression");
      return v ? std::optional<std::int64_t>(-*v) : v;
    }
    if (accept("+")) return unary();
    if (accept("(")) {
      auto v = ternary();
      if (!v) return v;
      if (!accept(")")) return fail("missing ')' in #if expression");
      return v;
    }
    const Token& t = peek();
    if (t.kind == Token::Num) { ++pos_; return t.value; }
    if (t.kind == Token::Ident) { ++pos_; return 0; }  // undefined identifier: 0, as in C
    return fail("expected a value, found '" + t.text + "'");
  }

  const std::vector<Token>& t_;
  std::string* error_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

std::optional<std::int64_t> MacroTable::evaluate(std::string_view expr, std::string* error) const {
  std::vector<Token> raw;
  if (!tokenize(expr, &raw, error)) return std::nullopt;
  // Resolve `defined` first, then expand object-like macros (each at most once per chain).
  std::vector<Token> expanded;
  std::function<bool(const std::vector<Token>&, std::set<std::string>&, int)> expand;
  expand = [&](const std::vector<Token>& in, std::set<std::string>& active, int depth) -> bool {
    if (depth > 64) { *error = "macro expansion too deep in #if expression"; return false; }
    for (std::size_t i = 0; i < in.size(); ++i) {
      // Macros that each name the next twice double at every level: bound the tokens made.
      if (expanded.size() > 4096) { *error = "macro expansion too long in #if expression (over 4096 tokens)"; return false; }
      const Token& t = in[i];
      if (t.kind == Token::Ident && t.text == "defined") {
        std::size_t j = i + 1;
        bool paren = j < in.size() && in[j].kind == Token::Op && in[j].text == "(";
        if (paren) ++j;
        if (j >= in.size() || in[j].kind != Token::Ident) {
          *error = "'defined' needs a macro name";
          return false;
        }
        bool d = defined(in[j].text);
        if (paren) {
          if (j + 1 >= in.size() || in[j + 1].text != ")") { *error = "missing ')' after defined("; return false; }
          ++j;
        }
        expanded.push_back({Token::Num, d ? "1" : "0", d ? 1 : 0});
        i = j;
        continue;
      }
      if (t.kind == Token::Ident && !active.count(t.text)) {
        if (const std::string* v = value(t.text)) {
          std::vector<Token> sub;
          if (!tokenize(*v, &sub, error)) return false;
          active.insert(t.text);
          if (!expand(sub, active, depth + 1)) return false;
          active.erase(t.text);
          continue;
        }
      }
      expanded.push_back(t);
    }
    return true;
  };
  std::set<std::string> active;
  if (!expand(raw, active, 0)) return std::nullopt;
  if (expanded.empty()) { *error = "empty #if expression"; return std::nullopt; }
  Parser p(expanded, error);
  return p.parse();
}

}  // namespace sk
