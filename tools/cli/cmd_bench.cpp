// shadekit bench toolchain: in-process build+validation against glslangValidator processes.
#include <fmt/format.h>
#include <unistd.h>

#include <iostream>
#include <memory>

#include "bench/runner_bench.h"
#include "bench/toolchain_bench.h"
#include "cli/commands.h"

namespace sk::cli {

namespace fs = std::filesystem;

void add_bench(CLI::App& app, Common&, int* exit_code) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks");
  bench->require_subcommand(1);
  struct Args {
    std::string manifest = "manifest.toml";
    int repeat = 10;
  };
  auto a = std::make_shared<Args>();
  CLI::App* tc = bench->add_subcommand("toolchain", "Build+validate the package in process vs one glslangValidator process per variant");
  tc->add_option("--manifest", a->manifest, "Package manifest")->capture_default_str();
  tc->add_option("--repeat", a->repeat, "Timed repetitions")->capture_default_str()->check(CLI::Range(1, 1000));
  tc->callback([a, exit_code] {
    Manifest m = load_manifest(a->manifest);
    ToolchainBenchOptions o;
    o.repeat = a->repeat;
    o.work_dir = fs::temp_directory_path() / fmt::format("shadekit-bench-{}", static_cast<long>(::getpid()));
    ToolchainBenchResult r = bench_toolchain(m, o);
    std::error_code ec;
    fs::remove_all(o.work_dir, ec);
    std::cout << r.report();
    *exit_code = r.process_ran ? 0 : 1;
  });

  struct RunnerArgs {
    int cases = 1000000, repeat = 3;
    std::string target = "450", backend = "osmesa";
  };
  auto ra = std::make_shared<RunnerArgs>();
  CLI::App* rn = bench->add_subcommand("runner", "Checked evaluations per second of the function-test runner");
  rn->add_option("--cases", ra->cases, "Cases in the test")->capture_default_str()->check(CLI::Range(1, 16 << 20));
  rn->add_option("--repeat", ra->repeat, "Timed runs")->capture_default_str()->check(CLI::Range(1, 100));
  rn->add_option("--target", ra->target, "Target")->capture_default_str();
  rn->add_option("--backend", ra->backend, "osmesa or egl")->capture_default_str();
  rn->callback([ra, exit_code] {
    RunOptions o;
    o.backend = parse_backend(ra->backend);
    o.include_dirs = module_include_dirs({});
    o.failures_dir = fs::temp_directory_path() / "shadekit-runner-bench-failures";
    RunnerBenchResult r = bench_runner(ra->cases, ra->repeat, ra->target, o);
    std::cout << r.report();
    *exit_code = r.median_seconds > 0 ? 0 : 1;
  });
}

}  // namespace sk::cli
