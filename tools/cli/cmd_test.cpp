// shadekit test: function test files (.toml) and piglit .shader_test files; one line per
// test and target, then "N passed, N failed, N skipped".
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/test_report.h"
#include "run/function_test.h"

namespace sk::cli {

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> expand(const std::vector<std::string>& paths) {
  std::vector<fs::path> out;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::recursive_directory_iterator(p, ec))
        if (e.is_regular_file() && (e.path().extension() == ".toml" || e.path().extension() == ".shader_test"))
          found.push_back(e.path());
      std::sort(found.begin(), found.end());
      out.insert(out.end(), found.begin(), found.end());
    } else if (fs::exists(p, ec)) {
      out.emplace_back(p);
    } else {
      throw InputError{{p, 0, 0, Severity::Error, "no such file or folder", "test"}};
    }
  }
  return out;
}

}  // namespace

void add_test(CLI::App& app, Common&, int* exit_code) {
  struct Args {
    std::vector<std::string> paths{"tests/functions"};
    std::string format = "text", backend = "osmesa", failures = "test-failures";
    int device = -1;
    double timeout = 60;
    int max_cases = 0;
    std::vector<std::string> includes, targets;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("test", "Run function tests (.toml) and piglit .shader_test files");
  cmd->add_option("PATH", a->paths, "Files or folders")->capture_default_str();
  cmd->add_option("--format", a->format, "text, json or junit")->check(CLI::IsMember({"text", "json", "junit"}))->capture_default_str();
  cmd->add_option("--backend", a->backend, "osmesa, egl or browser (WebGL in headless Chromium; 100es and 300es)")->capture_default_str();
  cmd->add_option("--device", a->device, "EGL device index (-1: Mesa surfaceless)")->capture_default_str();
  cmd->add_option("--timeout", a->timeout, "Seconds before a GPU job is killed")->capture_default_str();
  cmd->add_option("--failures-dir", a->failures, "Where failing cases are written (CSV for shadekit eval)")->capture_default_str();
  cmd->add_option("--max-cases", a->max_cases, "Cap each random sweep at N cases (0: as the file says)")
      ->check(CLI::Range(0, 1 << 30))->capture_default_str();
  cmd->add_option("--target", a->targets, "Run every function test on this target instead of its file's (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("-I", a->includes, "Include folder (repeatable)")->allow_extra_args(false);
  cmd->callback([a, exit_code] {
    RunOptions o;
    o.backend = parse_backend(a->backend, true);
    o.device = a->device;
    o.timeout_seconds = a->timeout;
    o.include_dirs = module_include_dirs(a->includes);
    o.failures_dir = a->failures;
    o.max_cases = a->max_cases;
    if (!a->targets.empty()) o.targets = parse_targets(a->targets);
    std::vector<TestOutcome> all;
    std::vector<fs::path> shader_tests;
    auto show = [&](const std::vector<TestOutcome>& rs) {
      if (a->format == "text")
        for (const auto& r : rs) std::cout << format_outcome_text(r) << std::flush;
      all.insert(all.end(), rs.begin(), rs.end());
    };
    for (const auto& f : expand(a->paths)) {
      if (f.extension() == ".shader_test") shader_tests.push_back(f);  // one child for all
      else show(run_function_test_file(f, o));
    }
    if (!shader_tests.empty() && o.backend == gl::Backend::Browser) {
      // shader_runner's GL state (fixed function, desktop GL) has no WebGL counterpart here.
      std::vector<TestOutcome> skipped;
      for (const auto& f : shader_tests)
        skipped.push_back(TestOutcome::make(f.string(), "shader_test", "piglit", TestOutcome::Skip,
                                            "piglit .shader_test files run on --backend osmesa or egl, not in the browser"));
      show(skipped);
    } else if (!shader_tests.empty()) {
      show(run_piglit_files(shader_tests, o));
    }
    if (a->format == "json") std::cout << outcomes_json(all) << "\n";
    if (a->format == "junit") std::cout << outcomes_junit(all);
    int pass = 0, fail = 0, skip = 0;
    for (const auto& r : all)
      (r.verdict == TestOutcome::Pass ? pass : r.verdict == TestOutcome::Fail ? fail : skip)++;
    // The closing line, also after json/junit (on stderr there, so stdout stays parseable).
    std::string summary = fmt::format("{} passed, {} failed, {} skipped\n", pass, fail, skip);
    if (a->format == "text") std::cout << summary;
    else std::cerr << summary;
    *exit_code = fail ? 1 : 0;
  });
}

}  // namespace sk::cli
