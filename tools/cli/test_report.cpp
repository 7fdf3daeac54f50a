#include "cli/test_report.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "common/xml_escape.h"

namespace sk::cli {

namespace {

const char* verdict_name(TestOutcome::Verdict v) {
  return v == TestOutcome::Pass ? "PASS" : v == TestOutcome::Fail ? "FAIL" : "SKIP";
}


}  // namespace

std::string format_outcome_text(const TestOutcome& r) {
  std::string s = fmt::format("{} {} :: {} [{}]", verdict_name(r.verdict), r.file, r.test, r.target);
  if (r.cases > 0) {
    s += fmt::format("  {} cases, rel max {:.3g} p99 {:.3g} mean {:.3g}, abs max {:.3g}, ulp max {:.0f}, ",
                     r.cases, r.max_rel, r.p99_rel, r.mean_rel, r.max_abs, r.max_ulp);
    s += r.has_E ? fmt::format("E max {:.3g} p99 {:.3g}, ", r.max_E, r.p99_E) : std::string("E n/a, ");
    if (r.wc_cases > 0) s += fmt::format("wc rel max {:.3g} p99 {:.3g}, ", r.wc_max_rel, r.wc_p99_rel);
    s += fmt::format("nan {} inf {} neg {}", r.nan, r.inf, r.negative);
  }
  s += "\n";
  if (!r.message.empty()) s += "    " + r.message + "\n";
  if (r.verdict == TestOutcome::Fail) {
    for (const auto& w : r.worst) {
      s += fmt::format("    {}: {} -> gpu {:.9g}, expected {:.17g} (rel {:.3g}", w.fails ? "failing" : "worst", w.inputs,
                       w.gpu, w.expected, w.rel);
      s += r.has_E ? fmt::format(", E {:.3g}, S {:.3g})\n", w.E, w.S) : std::string(")\n");
    }
    if (r.has_E)
      s += fmt::format("    worst E: {} -> gpu {:.9g}, reference {:.17g} (E {:.3g}, S {:.3g})\n", r.worst_E.inputs,
                       r.worst_E.gpu, r.worst_E.expected, r.worst_E.E, r.worst_E.S);
    if (!r.replay_file.empty()) s += "    failing cases: " + r.replay_file + "\n";
  }
  return s;
}

std::string outcomes_json(const std::vector<TestOutcome>& rs) {
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (const auto& r : rs) {
    nlohmann::ordered_json w = nlohmann::ordered_json::array();
    for (const auto& x : r.worst) {
      w.push_back({{"inputs", x.inputs}, {"gpu", x.gpu}, {"expected", x.expected}, {"rel", x.rel}, {"fails", x.fails}});
      if (r.has_E) w.back()["S"] = x.S, w.back()["E"] = x.E;
    }
    nlohmann::ordered_json j = {{"file", r.file}, {"test", r.test}, {"target", r.target},
                                {"verdict", verdict_name(r.verdict)}, {"message", r.message}, {"cases", r.cases},
                                {"max_rel", r.max_rel}, {"p99_rel", r.p99_rel}, {"mean_rel", r.mean_rel},
                                {"max_abs", r.max_abs}, {"max_ulp", r.max_ulp}};
    // E: null where the test has no double reference (infinite values also print as null).
    j["max_E"] = r.has_E ? nlohmann::ordered_json(r.max_E) : nlohmann::ordered_json();
    j["p99_E"] = r.has_E ? nlohmann::ordered_json(r.p99_E) : nlohmann::ordered_json();
    j["worst_E"] = r.has_E ? nlohmann::ordered_json{{"inputs", r.worst_E.inputs}, {"gpu", r.worst_E.gpu},
                                                    {"reference", r.worst_E.expected}, {"S", r.worst_E.S},
                                                    {"E", r.worst_E.E}}
                           : nlohmann::ordered_json();
    j["wc_values"] = r.wc_cases;
    j["wc_max_rel"] = r.wc_max_rel;
    j["wc_p99_rel"] = r.wc_p99_rel;
    j["nan"] = r.nan;
    j["inf"] = r.inf;
    j["negative"] = r.negative;
    j["failures"] = r.failures;
    j["worst"] = w;
    j["replay_file"] = r.replay_file;
    j["seconds"] = r.seconds;
    arr.push_back(std::move(j));
  }
  return nlohmann::ordered_json{{"results", arr}}.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string outcomes_junit(const std::vector<TestOutcome>& rs) {
  int fails = 0, skips = 0;
  for (const auto& r : rs) {
    fails += r.verdict == TestOutcome::Fail;
    skips += r.verdict == TestOutcome::Skip;
  }
  std::string s = fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites tests=\"{}\" failures=\"{}\" skipped=\"{}\">\n"
                              "  <testsuite name=\"shadekit\" tests=\"{}\" failures=\"{}\" skipped=\"{}\">\n",
                              rs.size(), fails, skips, rs.size(), fails, skips);
  for (const auto& r : rs) {
    s += fmt::format("    <testcase classname=\"{}\" name=\"{} [{}]\" time=\"{:.3f}\"", xml_escape(r.file), xml_escape(r.test), xml_escape(r.target), r.seconds);
    if (r.cases == 0 && r.verdict == TestOutcome::Pass) { s += "/>\n"; continue; }
    s += ">\n";
    if (r.cases > 0) {
      s += "      <properties>\n";
      auto prop = [&](const char* name, const std::string& value) {
        s += fmt::format("        <property name=\"{}\" value=\"{}\"/>\n", name, value);
      };
      prop("cases", fmt::format("{}", r.cases));
      prop("max_rel", fmt::format("{:.6g}", r.max_rel));
      prop("p99_rel", fmt::format("{:.6g}", r.p99_rel));
      prop("max_abs", fmt::format("{:.6g}", r.max_abs));
      prop("max_ulp", fmt::format("{:.0f}", r.max_ulp));
      prop("max_E", r.has_E ? fmt::format("{:.6g}", r.max_E) : "n/a");
      prop("p99_E", r.has_E ? fmt::format("{:.6g}", r.p99_E) : "n/a");
      s += "      </properties>\n";
    }
    if (r.verdict == TestOutcome::Fail) s += fmt::format("      <failure message=\"{}\"/>\n", xml_escape(r.message));
    else if (r.verdict == TestOutcome::Skip) s += fmt::format("      <skipped message=\"{}\"/>\n", xml_escape(r.message));
    s += "    </testcase>\n";
  }
  return s + "  </testsuite>\n</testsuites>\n";
}

}  // namespace sk::cli
