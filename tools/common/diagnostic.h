// Diagnostics: one record type shared by every stage, printed GCC-style or as JSON.
#pragma once
#include <string>
#include <vector>

namespace sk {

enum class Severity { Note, Warning, Error };

struct Diagnostic {
  std::string file;     // display path; empty when the message has no file
  int line = 0;         // 1-based; 0 when unknown
  int column = 0;       // 1-based; 0 when unknown
  Severity severity = Severity::Error;
  std::string message;
  std::string origin;   // which stage said it: resolve, manifest, glslang, mesa, ...
};

const char* severity_name(Severity s);

// "file:line:col: error: message" (line/col omitted when unknown).
std::string format_gcc(const Diagnostic& d);
// {"diagnostics":[...]} with one object per diagnostic.
std::string format_json(const std::vector<Diagnostic>& ds);

bool has_errors(const std::vector<Diagnostic>& ds);

// Thrown for input that stops a command (unreadable file, broken manifest): exit code 2.
struct InputError {
  Diagnostic diag;
};

}  // namespace sk
