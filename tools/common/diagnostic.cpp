#include "common/diagnostic.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace sk {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

std::string format_gcc(const Diagnostic& d) {
  std::string where;
  if (!d.file.empty()) {
    where = d.file;
    if (d.line > 0) where += fmt::format(":{}", d.line);
    if (d.line > 0 && d.column > 0) where += fmt::format(":{}", d.column);
    where += ": ";
  }
  return fmt::format("{}{}: {}", where, severity_name(d.severity), d.message);
}

std::string format_json(const std::vector<Diagnostic>& ds) {
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (const auto& d : ds) {
    nlohmann::ordered_json o;
    o["file"] = d.file;
    o["line"] = d.line;
    o["column"] = d.column;
    o["severity"] = severity_name(d.severity);
    o["message"] = d.message;
    o["origin"] = d.origin;
    arr.push_back(std::move(o));
  }
  nlohmann::ordered_json root;
  root["diagnostics"] = std::move(arr);
  // Invalid UTF-8 in a message (a file name, say) is replaced, never thrown on.
  return root.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

bool has_errors(const std::vector<Diagnostic>& ds) {
  for (const auto& d : ds)
    if (d.severity == Severity::Error) return true;
  return false;
}

}  // namespace sk
