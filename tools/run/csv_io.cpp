#include "run/csv_io.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "run/function_eval.h"

namespace sk {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(line);
  while (std::getline(in, cur, ',')) {
    auto b = cur.find_first_not_of(" \t");
    auto e = cur.find_last_not_of(" \t");
    out.push_back(b == std::string::npos ? "" : cur.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

bool parse_value(const std::string& s, float* v) {
  if (s == "nan" || s == "NaN") { *v = NAN; return true; }
  if (s == "inf" || s == "+inf") { *v = INFINITY; return true; }
  if (s == "-inf") { *v = -INFINITY; return true; }
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  double d = std::strtod(s.c_str(), &end);
  if (*end != '\0') return false;
  *v = static_cast<float>(d);
  return true;
}

}  // namespace

std::string format_float(float v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.9g}", v);
}

bool read_eval_csv(const std::string& text, const std::string& display, const FunctionSig& fn,
                   std::vector<float>* inputs, int* cases, Diagnostic* err) {
  auto fail = [&](int line, std::string msg) {
    *err = {display, line, 0, Severity::Error, std::move(msg), "eval"};
    return false;
  };
  // Column name -> index into one case's components.
  std::map<std::string, int> slot;
  int k = 0;
  std::string expected;
  for (const auto& p : fn.params) {
    if (p.out) continue;
    for (int c = 0; c < p.type.components; ++c, ++k) {
      std::string n = p.type.components == 1 ? p.name : p.name + "." + "xyzw"[c];
      slot[n] = k;
      expected += (expected.empty() ? "" : ",") + n;
    }
  }
  const int comps = k;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  std::vector<int> columns;  // column -> slot
  bool have_header = false;
  *cases = 0;
  inputs->clear();
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    auto cells = split(line);
    if (!have_header) {
      std::vector<bool> seen(static_cast<std::size_t>(comps), false);
      for (const auto& c : cells) {
        auto it = slot.find(c);
        if (it == slot.end())
          return fail(lineno, fmt::format("column '{}' is not a parameter of {} (expected {})", c, fn.name, expected));
        if (seen[static_cast<std::size_t>(it->second)]) return fail(lineno, fmt::format("column '{}' appears twice", c));
        seen[static_cast<std::size_t>(it->second)] = true;
        columns.push_back(it->second);
      }
      for (const auto& [n, s] : slot)
        if (!seen[static_cast<std::size_t>(s)]) return fail(lineno, fmt::format("missing column '{}' (expected {})", n, expected));
      have_header = true;
      continue;
    }
    if (cells.size() != columns.size())
      return fail(lineno, fmt::format("row has {} values, the header names {}", cells.size(), columns.size()));
    std::size_t base = inputs->size();
    inputs->resize(base + static_cast<std::size_t>(comps));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      float v;
      if (!parse_value(cells[i], &v)) return fail(lineno, fmt::format("'{}' is not a number", cells[i]));
      (*inputs)[base + static_cast<std::size_t>(columns[i])] = v;
    }
    ++*cases;
  }
  if (!have_header) return fail(lineno, "no header line");
  return true;
}

std::string write_eval_csv(const FunctionSig& fn, const std::vector<float>& results, int cases) {
  int rc = result_components(fn);
  std::string out;
  std::vector<std::string> names;
  if (!fn.void_result) {
    for (int c = 0; c < fn.result.components; ++c)
      names.push_back(fn.result.components == 1 ? "result" : fmt::format("result.{}", "xyzw"[c]));
  }
  for (const auto& p : fn.params)
    if (p.out)
      for (int c = 0; c < p.type.components; ++c)
        names.push_back(p.type.components == 1 ? p.name : fmt::format("{}.{}", p.name, "xyzw"[c]));
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? "," : "") + names[i];
  out += "\n";
  for (int r = 0; r < cases; ++r) {
    for (int c = 0; c < rc; ++c)
      out += (c ? "," : "") + format_float(results[static_cast<std::size_t>(r) * rc + c]);
    out += "\n";
  }
  return out;
}

}  // namespace sk
