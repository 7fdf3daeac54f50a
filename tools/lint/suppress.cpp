// Suppressions: "// shadekit-lint: ignore RULE REASON" in source (the same or the next line)
// and [lint] suppress = [{ rule, file, reason }] in manifest.toml. Unused ones are reported.
#include <algorithm>
#include <set>
#include <sstream>

#include "lint/internal.h"

namespace sk::lint {

std::vector<Suppression> source_suppressions(const std::vector<ActiveLine>& lines,
                                             std::vector<Finding>* bad) {
  static const std::string kMark = "shadekit-lint:";
  std::vector<Suppression> out;
  for (const auto& l : lines) {
    auto c = l.text.find("//");
    if (c == std::string::npos) continue;
    auto m = l.text.find(kMark, c);
    if (m == std::string::npos) continue;
    std::istringstream in(l.text.substr(m + kMark.size()));
    std::string verb, rule, reason, word;
    in >> verb >> rule;
    while (in >> word) reason += (reason.empty() ? "" : " ") + word;
    int col = static_cast<int>(m) + 1;
    if (verb != "ignore" || rule.empty()) {
      bad->push_back({"bad-suppression", Level::Error, l.file, l.line, col,
                      "malformed suppression: write '// shadekit-lint: ignore RULE REASON'"});
    } else if (!find_rule(rule)) {
      bad->push_back({"bad-suppression", Level::Error, l.file, l.line, col,
                      "suppression names the unknown rule '" + rule + "'"});
    } else if (reason.empty()) {
      bad->push_back({"bad-suppression", Level::Error, l.file, l.line, col,
                      "suppression of '" + rule + "' without a reason: nothing is suppressed"});
    } else {
      out.push_back({rule, l.file, reason, l.file, l.line, false});
    }
  }
  return out;
}

void apply_suppressions(std::vector<Finding>* findings, const std::vector<Suppression>& sups) {
  std::vector<bool> used(sups.size(), false);
  std::vector<Finding> kept;
  for (auto& f : *findings) {
    bool drop = false;
    if (f.rule != "bad-suppression" && f.rule != "unused-suppression") {
      for (std::size_t i = 0; i < sups.size(); ++i) {
        const Suppression& s = sups[i];
        if (s.rule != f.rule || s.file != f.file) continue;
        if (!s.from_manifest && f.line != s.where_line && f.line != s.where_line + 1) continue;
        used[i] = true;
        drop = true;
      }
    }
    if (!drop) kept.push_back(std::move(f));
  }
  for (std::size_t i = 0; i < sups.size(); ++i)
    if (!used[i])
      kept.push_back({"unused-suppression", Level::Warning, sups[i].where_file, sups[i].where_line, 1,
                      "suppression of '" + sups[i].rule + "'" +
                          (sups[i].from_manifest ? " for " + sups[i].file : std::string()) +
                          " suppresses nothing"});
  *findings = std::move(kept);
}

}  // namespace sk::lint
