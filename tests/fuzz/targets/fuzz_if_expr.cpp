// The #if expression evaluator (resolve/macros.h): integers, defined, object-like macros
// expanded recursively, C's operators and precedence.
//
// Input: lines. "#define NAME VALUE" and "#undef NAME" change the macro table (as the
// resolver does); "#NAME ..." lines of other directives are split only; every other line is
// evaluated as a #if expression. A malformed expression must give an error message, a
// well-formed one a value that does not change when the expression is parenthesized.
#include <cctype>
#include <string>

#include "fuzz_support.h"
#include "resolve/macros.h"

namespace {

void define(sk::MacroTable& m, std::string_view rest) {
  std::size_t i = 0;
  while (i < rest.size() && (std::isalnum(static_cast<unsigned char>(rest[i])) || rest[i] == '_')) ++i;
  if (i == 0) return;
  bool fn = i < rest.size() && rest[i] == '(';
  std::string_view value = rest.substr(i);
  while (!value.empty() && (value.front() == ' ' || value.front() == '\t')) value.remove_prefix(1);
  m.define(std::string(rest.substr(0, i)), fn ? "" : std::string(value), fn);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (64u << 10)) return 0;
  std::string_view in = skfuzz::as_text(data, size);
  sk::MacroTable macros;
  macros.define("SK_GLSL_VERSION", "450");
  std::size_t pos = 0;
  int evaluated = 0;
  while (pos < in.size() && evaluated < 64) {
    std::size_t nl = in.find('\n', pos);
    if (nl == std::string_view::npos) nl = in.size();
    std::string_view line = in.substr(pos, nl - pos);
    pos = nl + 1;
    std::string_view name, rest;
    if (sk::split_directive(line, &name, &rest)) {
      SKFUZZ_CHECK(rest.size() <= line.size() && name.size() <= line.size(), "split_directive");
      if (name == "define") define(macros, rest);
      else if (name == "undef") macros.undefine(std::string(rest));
      else if (name == "if" || name == "elif") line = rest;
      else continue;
      if (name == "define" || name == "undef") continue;
    }
    ++evaluated;
    std::string error;
    auto v = macros.evaluate(line, &error);
    if (!v) {
      SKFUZZ_CHECK(!error.empty(), "no value and no error for '" + std::string(line) + "'");
      continue;
    }
    std::string wrapped = "(" + std::string(line) + ")";
    std::string error2;
    auto w = macros.evaluate(wrapped, &error2);
    if (w) SKFUZZ_CHECK(*w == *v, "'" + std::string(line) + "' changes value in parentheses");
  }
  for (const auto& [k, val] : macros.object_like())
    SKFUZZ_CHECK(macros.defined(k) && macros.value(k) && *macros.value(k) == val, "object_like()");
  return 0;
}
