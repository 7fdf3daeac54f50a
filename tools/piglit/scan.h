// Number and word scanning as piglit's shader_runner does it (parser_utils.c: parse_str,
// parse_floats, parse_ints, parse_word; strtof_hex): shared by the [test] command readers.
#pragma once
#include <cerrno>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace sk::piglit::detail::scan {

// shader_runner's parse_str: blanks, then the literal; on a match *rest is what follows.
inline bool lit(const char* s, const char* literal, const char** rest = nullptr) {
  while (*s == ' ' || *s == '\t') ++s;
  std::size_t n = std::strlen(literal);
  if (std::strncmp(s, literal, n) != 0) return false;
  if (rest) *rest = s + n;
  return true;
}

// strtof_hex: "0x..." is the IEEE bit pattern, anything else strtod (inf, nan, hex floats).
inline bool one_float(const char** s, float* out) {
  const char* p = *s;
  while (*p == ' ' || *p == '\t') ++p;
  char* end = nullptr;
  if (p[0] == '0' && p[1] == 'x') {
    auto u = static_cast<std::uint32_t>(std::strtoul(p, &end, 16));
    std::memcpy(out, &u, sizeof u);
  } else {
    *out = static_cast<float>(std::strtod(p, &end));
  }
  if (end == p) return false;
  *s = end;
  return true;
}

// parse_floats / parse_ints / parse_uints: up to n values, the rest 0.
inline void floats(const char* s, std::size_t n, std::vector<float>* out) {
  std::size_t k = 0;
  for (float v = 0; k < n && one_float(&s, &v); ++k) out->push_back(v);
  out->resize(out->size() + (n - k), 0.0f);
}
inline void ints(const char* s, std::size_t n, bool is_unsigned, std::vector<std::int64_t>* out) {
  std::size_t k = 0;
  for (; k < n; ++k) {
    char* end = nullptr;
    errno = 0;
    std::int64_t v = is_unsigned ? static_cast<std::int64_t>(static_cast<std::uint32_t>(std::strtoul(s, &end, 0)))
                                 : static_cast<std::int64_t>(static_cast<std::int32_t>(std::strtoll(s, &end, 0)));
    if (end == s) break;
    out->push_back(v);
    s = end;
  }
  out->resize(out->size() + (n - k), 0);
}

// parse_word: the next blank-separated word.
inline std::string word(const char* s, const char** rest) {
  while (*s == ' ' || *s == '\t') ++s;
  const char* e = s;
  while (*e && !std::isspace(static_cast<unsigned char>(*e))) ++e;
  *rest = e;
  return std::string(s, e);
}

}  // namespace sk::piglit::detail::scan
