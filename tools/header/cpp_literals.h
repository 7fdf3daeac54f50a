// C++ literals for arbitrary bytes and SPIR-V words.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sk {

// `text` as adjacent string literals, one per source line, each on its own line indented by
// `indent`. Safe for any bytes: '"', '\\' and '?' (trigraphs, diagnosed by -Wtrigraphs) are
// escaped, control characters and bytes >= 0x7f become three-digit octal escapes (which,
// unlike \x, can never swallow the next character).
std::string cpp_string_literal(const std::string& text, const std::string& indent);

// Words as 0x%08x literals, eight per line.
std::string cpp_word_list(const std::vector<std::uint32_t>& words, const std::string& indent);

}  // namespace sk
