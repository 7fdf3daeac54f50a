#include "common/source_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <system_error>

namespace sk {
namespace fs = std::filesystem;

bool is_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    unsigned c = static_cast<unsigned char>(s[i]);
    std::size_t n;  // continuation bytes
    if (c < 0x80) n = 0;
    else if (c >= 0xC2 && c <= 0xDF) n = 1;
    else if (c >= 0xE0 && c <= 0xEF) n = 2;
    else if (c >= 0xF0 && c <= 0xF4) n = 3;
    else return false;
    if (i + n >= s.size() && n > 0) return false;
    for (std::size_t k = 1; k <= n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
    if (n >= 2) {  // overlong forms, surrogates, code points above U+10FFFF
      unsigned c1 = static_cast<unsigned char>(s[i + 1]);
      if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 >= 0xA0) || (c == 0xF0 && c1 < 0x90) ||
          (c == 0xF4 && c1 >= 0x90))
        return false;
    }
    i += n + 1;
  }
  return true;
}

std::string display_path(const fs::path& p) {
  std::error_code ec;
  fs::path shown = p;
  fs::path cwd = fs::current_path(ec);
  if (!ec && p.is_absolute()) {
    fs::path rel = p.lexically_relative(cwd);
    if (!rel.empty() && *rel.begin() != "..") shown = rel;
  }
  std::string raw = shown.generic_string();
  if (is_utf8(raw)) return raw;
  std::string out;
  for (unsigned char c : raw) {
    if (c < 0x80) out += static_cast<char>(c);
    else out += fmt::format("\\x{:02X}", c);
  }
  return out;
}

bool check_source_text(std::string& text, const std::string& display, Diagnostic* err) {
  auto fail = [&](int line, int col, std::string msg) {
    *err = Diagnostic{display, line, col, Severity::Error, std::move(msg), "input"};
    return false;
  };
  if (text.size() > kMaxSourceBytes)
    return fail(0, 0, fmt::format("file is too large ({} bytes; the limit is {} bytes)",
                                  text.size(), kMaxSourceBytes));
  // Normalize CRLF and lone CR to LF first, so every later line number is the editor's.
  if (text.find('\r') != std::string::npos) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\r') {
        out += '\n';
        if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
      } else {
        out += text[i];
      }
    }
    text.swap(out);
  }
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == '\n') {
      std::string_view l(text.data() + line_start, i - line_start);
      if (l.size() > kMaxLineBytes)
        return fail(line, 0, fmt::format("line is too long ({} bytes; the limit is {} bytes)",
                                         l.size(), kMaxLineBytes));
      if (!is_utf8(l)) {
        std::size_t col = 0;
        while (col < l.size() && static_cast<unsigned char>(l[col]) < 0x80) ++col;
        return fail(line, static_cast<int>(col + 1), "invalid UTF-8: shader sources are text");
      }
      ++line;
      line_start = i + 1;
    } else if (text[i] == '\0') {
      return fail(line, static_cast<int>(i - line_start + 1),
                  "NUL byte: this looks like a binary file, not a shader source");
    }
  }
  return true;
}

std::optional<SourceFile> read_source(const fs::path& path, Diagnostic* err) {
  SourceFile f;
  std::error_code ec;
  f.path = fs::absolute(path, ec).lexically_normal();
  f.display = display_path(f.path);
  auto fail = [&](std::string msg) {
    *err = Diagnostic{f.display, 0, 0, Severity::Error, std::move(msg), "input"};
    return std::nullopt;
  };
  if (!fs::exists(f.path, ec)) return fail("no such file");
  if (fs::is_directory(f.path, ec)) return fail("is a folder, not a file");
  auto size = fs::file_size(f.path, ec);
  if (ec) return fail("cannot read the file's size: " + ec.message());
  if (size > kMaxSourceBytes)
    return fail(fmt::format("file is too large ({} bytes; the limit is {} bytes)", size,
                            kMaxSourceBytes));
  std::ifstream in(f.path, std::ios::binary);
  if (!in) return fail("cannot open the file for reading");
  f.text.resize(size);
  if (size && !in.read(f.text.data(), static_cast<std::streamsize>(size)))
    return fail("cannot read the file");
  if (!check_source_text(f.text, f.display, err)) return std::nullopt;
  return f;
}

int write_new_file(const fs::path& path, std::string_view content) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return errno;
  int e = 0;
  for (std::size_t done = 0; done < content.size() && !e;) {
    ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n > 0) done += static_cast<std::size_t>(n);
    else if (n < 0 && errno != EINTR) e = errno;
    else if (n == 0) e = EIO;
  }
  if (::close(fd) != 0 && !e && errno != EINTR) e = errno;
  if (e) ::unlink(path.c_str());
  return e;
}

bool write_file_atomic(const fs::path& path, std::string_view content, std::string* err) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec) {
    *err = fmt::format("{}: cannot create the folder: {}", display_path(path), ec.message());
    return false;
  }
  static std::atomic<unsigned> serial{0};
  fs::path tmp;
  int e = EEXIST;
  for (int attempt = 0; attempt < 16 && e == EEXIST; ++attempt) {  // a leftover of a killed process
    tmp = path;
    tmp += fmt::format(".tmp{}-{}", static_cast<long>(::getpid()), serial++);
    e = write_new_file(tmp, content);
  }
  if (e) {
    *err = fmt::format("{}: cannot write the file: {}", display_path(path), std::generic_category().message(e));
    return false;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    *err = fmt::format("{}: cannot replace the file: {}", display_path(path), ec.message());
    return false;
  }
  return true;
}

}  // namespace sk
