// Shared by every fuzz target (docs/fuzzing.md): a private temporary folder for the loaders
// that read files, and the check that stops a run when a property of the parser's result
// does not hold. Plain C++17: the same harness sources build as libFuzzer targets (clang)
// and as the ctest replay of the regression cases (any compiler, replay_main.cpp).
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace skfuzz {

// This process's folder under $TMPDIR (or /tmp), made on first use and removed at exit.
// Nothing a harness writes goes anywhere else.
const std::filesystem::path& temp_dir();

// Writes bytes to temp_dir()/name (creating folders) and returns the absolute path.
std::filesystem::path write_temp(const std::string& name, std::string_view bytes);

// An empty file (and its folders) under temp_dir(), for loaders that check that a file exists.
void touch_temp(const std::string& name);

// Prints what did not hold and aborts: libFuzzer reports it as a crash and keeps the input.
[[noreturn]] void violated(const char* condition, const std::string& detail, const char* file,
                           int line);

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace skfuzz

#define SKFUZZ_CHECK(cond, detail)                                         \
  do {                                                                     \
    if (!(cond)) ::skfuzz::violated(#cond, (detail), __FILE__, __LINE__); \
  } while (0)

// Every target defines this (libFuzzer's entry point; replay_main.cpp calls it too).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
