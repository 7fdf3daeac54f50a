#include "validate/compiler_log.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <optional>
#include <regex>
#include <sstream>

namespace sk {

namespace {

Diagnostic located(const LineMap* map, int out_line, int col, Severity sev, std::string msg,
                   const char* origin, const std::string& fallback) {
  Diagnostic d{fallback, out_line, col, sev, std::move(msg), origin};
  if (map && out_line > 0) {
    if (auto loc = map->lookup(out_line)) {
      d.file = loc->file;
      d.line = loc->line;
    }
  }
  return d;
}

// A line or column number of a log (digits); 0, unknown, when it does not fit an int.
int log_number(const std::string& digits) {
  errno = 0;
  long v = std::strtol(digits.c_str(), nullptr, 10);
  return errno == ERANGE || v > INT_MAX ? 0 : static_cast<int>(v);
}

std::string trim(std::string s) {
  auto b = s.find_first_not_of(" \t");
  auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// What one log line says; std::nullopt when it says nothing worth keeping.
using LineParser = std::optional<Diagnostic> (*)(const std::string& line, const LineMap* map,
                                                 const std::string& fallback);

std::vector<Diagnostic> parse_lines(const std::string& log, const LineMap* map,
                                    const std::string& fallback, LineParser parse) {
  std::vector<Diagnostic> out;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    // std::regex recurses once per character: a long line (an #error with a 64 KiB message)
    // would overflow the stack. Messages are cut at 4 KiB, on a UTF-8 character boundary.
    if (line.size() > 4096) {
      std::size_t cut = 4096;
      while (cut > 0 && (static_cast<unsigned char>(line[cut]) & 0xC0) == 0x80) --cut;
      line.resize(cut);
      line += " [...]";
    }
    if (std::optional<Diagnostic> d = parse(line, map, fallback)) out.push_back(std::move(*d));
  }
  return out;
}

std::optional<Diagnostic> glslang_line(const std::string& line, const LineMap* map,
                                       const std::string& fallback) {
  static const std::regex located_re(R"(^(ERROR|WARNING|NOTE|UNIMPLEMENTED|INTERNAL ERROR): (\d+):(\d+)(?::(\d+))?: ?(.*)$)");
  static const std::regex plain_re(R"(^(ERROR|WARNING|INTERNAL ERROR): ?(.*)$)");
  std::smatch m;
  if (std::regex_match(line, m, located_re)) {
    Severity sev = m[1] == "WARNING" ? Severity::Warning
                   : m[1] == "NOTE"  ? Severity::Note
                                     : Severity::Error;
    int col = m[4].matched ? log_number(m[4]) : 0;
    return located(map, log_number(m[3]), col, sev, trim(m[5]), "glslang", fallback);
  }
  if (!std::regex_match(line, m, plain_re)) return std::nullopt;
  std::string msg = trim(m[2]);
  // Summary lines repeat what the located lines said.
  if (msg.find("compilation errors.") != std::string::npos) return std::nullopt;
  if (msg.find("No code generated") != std::string::npos) return std::nullopt;
  if (msg.empty()) return std::nullopt;
  return Diagnostic{fallback, 0, 0, m[1] == "WARNING" ? Severity::Warning : Severity::Error, msg,
                    "glslang"};
}

std::optional<Diagnostic> mesa_line(const std::string& line, const LineMap* map,
                                    const std::string& fallback) {
  static const std::regex located_re(R"(^(\d+):(\d+)\((\d+)\): (error|warning|preprocessor error|preprocessor warning): ?(.*)$)");
  static const std::regex plain_re(R"(^(error|warning): ?(.*)$)");
  std::smatch m;
  if (std::regex_match(line, m, located_re)) {
    Severity sev = m[4].str().find("warning") != std::string::npos ? Severity::Warning : Severity::Error;
    return located(map, log_number(m[2]), log_number(m[3]), sev, trim(m[5]), "mesa", fallback);
  }
  if (std::regex_match(line, m, plain_re))
    return Diagnostic{fallback, 0, 0, m[1] == "warning" ? Severity::Warning : Severity::Error,
                      trim(m[2]), "mesa"};
  if (trim(line).empty()) return std::nullopt;
  return Diagnostic{fallback, 0, 0, Severity::Note, trim(line), "mesa"};  // status decides
}

}  // namespace

std::vector<Diagnostic> parse_glslang_log(const std::string& log, const LineMap* map,
                                          const std::string& fallback) {
  return parse_lines(log, map, fallback, &glslang_line);
}

std::vector<Diagnostic> parse_mesa_log(const std::string& log, const LineMap* map,
                                       const std::string& fallback) {
  return parse_lines(log, map, fallback, &mesa_line);
}

}  // namespace sk
