// Lint reports as GCC-style text, JSON, or SARIF 2.1.0.
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <set>

#include "lint/lint.h"

namespace sk::lint {

using json = nlohmann::ordered_json;

int LintReport::errors() const {
  int n = 0;
  for (const auto& f : findings) n += f.level == Level::Error;
  return n;
}

int LintReport::warnings() const {
  int n = 0;
  for (const auto& f : findings) n += f.level == Level::Warning;
  return n;
}

std::string format_text(const LintReport& r) {
  std::string out;
  for (const auto& d : r.input_errors) out += format_gcc(d) + "\n";
  for (const auto& f : r.findings)
    out += fmt::format("{}:{}:{}: {}: {} [{}]\n", f.file, f.line, f.column, level_name(f.level),
                       f.message, f.rule);
  return out;
}

std::string format_json(const LintReport& r) {
  json j;
  auto fs = json::array();
  for (const auto& f : r.findings) {
    const RuleInfo* ri = find_rule(f.rule);
    fs.push_back({{"rule", f.rule}, {"level", level_name(f.level)}, {"file", f.file},
                  {"line", f.line}, {"column", f.column}, {"message", f.message},
                  {"hint", ri ? ri->hint : ""}});
  }
  j["findings"] = std::move(fs);
  j["errors"] = r.errors();
  j["warnings"] = r.warnings();
  j["input_errors"] = json::parse(sk::format_json(r.input_errors))["diagnostics"];
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string format_sarif(const LintReport& r) {
  auto rules_j = json::array();
  std::map<std::string, int> index;
  for (const auto& ri : rules()) {
    index[ri.id] = static_cast<int>(rules_j.size());
    rules_j.push_back({{"id", ri.id},
                       {"shortDescription", {{"text", ri.summary}}},
                       {"help", {{"text", ri.hint}}},
                       {"helpUri", std::string("docs/lint.md#") + ri.id},
                       {"defaultConfiguration", {{"level", ri.level == Level::Error ? "error" : "warning"}}},
                       {"properties", {{"group", ri.group}}}});
  }
  auto results = json::array();
  for (const auto& f : r.findings) {
    json region = {{"startLine", std::max(1, f.line)}};
    if (f.column > 0) region["startColumn"] = f.column;
    results.push_back(
        {{"ruleId", f.rule},
         {"ruleIndex", index.count(f.rule) ? index[f.rule] : 0},
         {"level", f.level == Level::Error ? "error" : "warning"},
         {"message", {{"text", f.message}}},
         {"locations", json::array({{{"physicalLocation",
                                      {{"artifactLocation", {{"uri", f.file}}}, {"region", region}}}}})}});
  }
  json run = {{"tool", {{"driver", {{"name", "shadekit lint"},
                                    {"informationUri", "docs/lint.md"},
                                    {"version", "0.1.0"},
                                    {"rules", std::move(rules_j)}}}}},
              {"results", std::move(results)}};
  json j = {{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
            {"version", "2.1.0"},
            {"runs", json::array({std::move(run)})}};
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace sk::lint
