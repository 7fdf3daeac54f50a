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
  if (r.cases > 0)
    s += fmt::format("  {} cases, rel max {:.3g} p99 {:.3g} mean {:.3g}, abs max {:.3g}, ulp max {:.0f}, "
                     "nan {} inf {} neg {}",
                     r.cases, r.max_rel, r.p99_rel, r.mean_rel, r.max_abs, r.max_ulp, r.nan, r.inf, r.negative);
  s += "\n";
  if (!r.message.empty()) s += "    " + r.message + "\n";
  if (r.verdict == TestOutcome::Fail) {
    for (const auto& w : r.worst)
      s += fmt::format("    worst: {} -> gpu {:.9g}, expected {:.17g} (rel {:.3g})\n", w.inputs, w.gpu, w.expected, w.rel);
    if (!r.replay_file.empty()) s += "    failing cases: " + r.replay_file + "\n";
  }
  return s;
}

std::string outcomes_json(const std::vector<TestOutcome>& rs) {
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (const auto& r : rs) {
    nlohmann::ordered_json w = nlohmann::ordered_json::array();
    for (const auto& x : r.worst) w.push_back({{"inputs", x.inputs}, {"gpu", x.gpu}, {"expected", x.expected}, {"rel", x.rel}});
    arr.push_back({{"file", r.file}, {"test", r.test}, {"target", r.target},
                   {"verdict", verdict_name(r.verdict)}, {"message", r.message}, {"cases", r.cases},
                   {"max_rel", r.max_rel}, {"p99_rel", r.p99_rel}, {"mean_rel", r.mean_rel},
                   {"max_abs", r.max_abs}, {"max_ulp", r.max_ulp}, {"nan", r.nan}, {"inf", r.inf},
                   {"negative", r.negative}, {"failures", r.failures}, {"worst", w},
                   {"replay_file", r.replay_file}, {"seconds", r.seconds}});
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
    if (r.verdict == TestOutcome::Pass) { s += "/>\n"; continue; }
    s += ">\n";
    if (r.verdict == TestOutcome::Fail) s += fmt::format("      <failure message=\"{}\"/>\n", xml_escape(r.message));
    else s += fmt::format("      <skipped message=\"{}\"/>\n", xml_escape(r.message));
    s += "    </testcase>\n";
  }
  return s + "  </testsuite>\n</testsuites>\n";
}

}  // namespace sk::cli
