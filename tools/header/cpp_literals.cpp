#include "header/cpp_literals.h"

#include <fmt/format.h>

namespace sk {

std::string cpp_string_literal(const std::string& text, const std::string& indent) {
  if (text.empty()) return indent + "\"\"";
  std::string out;
  std::string line = indent + "\"";
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      line += "\\n\"";
      out += line;
      if (i + 1 < text.size()) out += "\n";
      line = indent + "\"";
      continue;
    }
    if (c == '"' || c == '\\' || c == '?') {
      line += '\\';
      line += static_cast<char>(c);
    } else if (c < 0x20 || c >= 0x7f) {
      line += fmt::format("\\{:03o}", c);
    } else {
      line += static_cast<char>(c);
    }
  }
  if (line != indent + "\"") out += (out.empty() || out.back() == '\n' ? "" : "\n") + line + "\"";
  return out;
}

std::string cpp_word_list(const std::vector<std::uint32_t>& words, const std::string& indent) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i % 8 == 0) out += (i ? "\n" : "") + indent;
    else out += ' ';
    out += fmt::format("0x{:08x}u,", words[i]);
  }
  return out;
}

}  // namespace sk
