// shadekit bench toolchain: in-process build+validation against glslangValidator processes.
#include <fmt/format.h>
#include <unistd.h>

#include <iostream>
#include <memory>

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
}

}  // namespace sk::cli
