// The header's string literals hold any byte sequence: every byte value 1-255, quotes,
// backslashes, trigraph-like "??=", a raw-string terminator ")\"", and octal-looking digits
// after an escape. A program compiled with g++ from cpp_string_literal's output writes the
// bytes back, and they must equal the input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "../foundation/test_util.h"
#include "header/cpp_literals.h"

namespace sk {
namespace {

TEST(engineHeader, StringLiteralsRoundTripEveryByte) {
  std::string text;
  for (int c = 1; c < 256; ++c) text += static_cast<char>(c);
  text += "\n\"\\??=??/)\"\n\x01" "777\n\x7f" "0\n";
  text += "tail without newline";
  ft::TempDir t;
  std::string src = "#include <cstdio>\ninline constexpr char kText[] =\n" + cpp_string_literal(text, "    ") +
                    ";\nint main() { std::fwrite(kText, 1, sizeof(kText) - 1, stdout); }\n";
  t.write("lit.cpp", src);
  std::string cmd = "cd " + ft::shell_quote(t.path().string()) +
                    " && g++ -std=c++17 -Wall -Wextra -Wpedantic -Werror lit.cpp -o lit 2> err.txt && ./lit > out.bin";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ft::read_file(t / "err.txt");
  EXPECT_EQ(ft::read_file(t / "out.bin"), text);
}

TEST(engineHeader, WordListsAreEightToALine) {
  std::vector<std::uint32_t> w = {0x07230203u, 1, 2, 3, 4, 5, 6, 7, 0xffffffffu};
  EXPECT_EQ(cpp_word_list(w, "  "),
            "  0x07230203u, 0x00000001u, 0x00000002u, 0x00000003u, 0x00000004u, 0x00000005u, 0x00000006u, "
            "0x00000007u,\n  0xffffffffu,");
}

}  // namespace
}  // namespace sk
