// Reading sources and writing outputs: size, encoding and line-length checks on the way in,
// atomic replacement on the way out.
#pragma once
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "common/diagnostic.h"

namespace sk {

inline constexpr std::size_t kMaxSourceBytes = 16u << 20;  // 16 MiB: far above any real shader
inline constexpr std::size_t kMaxLineBytes = 64u << 10;    // 64 KiB on one line

struct SourceFile {
  std::filesystem::path path;  // as opened (absolute, normalized)
  std::string display;         // what diagnostics print
  std::string text;            // LF line endings, checked for NUL and UTF-8
};

// A path as diagnostics show it: relative to the working directory when below it, with
// bytes that are not UTF-8 written as \xNN so messages stay printable.
std::string display_path(const std::filesystem::path& p);

// True when s is well-formed UTF-8.
bool is_utf8(std::string_view s);

// Reads and checks one source file. On failure returns nullopt and fills *err with a
// diagnostic naming the file (and the line, for content errors). CRLF and lone CR become LF.
std::optional<SourceFile> read_source(const std::filesystem::path& path, Diagnostic* err);

// Checks text already in memory the same way (used by read_source and for stdin/tests).
bool check_source_text(std::string& text, const std::string& display, Diagnostic* err);

// Creates path (which must not exist: O_EXCL) with content, mode 0666 less the umask. Returns 0,
// or the errno of the failure (ENOSPC, EFBIG, EROFS...) with nothing left at path.
int write_new_file(const std::filesystem::path& path, std::string_view content);

// Writes content to path through a temporary file in the same folder and a rename, so a
// reader never sees a partial file. Creates parent folders. Returns false with *err set
// ("PATH: cannot write the file: REASON"). For a set of files that must change together
// (shadekit build's output folder) see build/output_folder.h.
bool write_file_atomic(const std::filesystem::path& path, std::string_view content,
                       std::string* err);

}  // namespace sk
