// shadekit bench toolchain: in-process build+validation against glslangValidator processes.
#include <fmt/format.h>
#include <unistd.h>

#include <sys/utsname.h>
#include <sys/wait.h>

#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>

#include "bench/bench_report.h"
#include "bench/callgrind_bench.h"
#include "bench/model_bench.h"
#include "bench/naive_twins.h"
#include "bench/peers.h"
#include "bench/runner_bench.h"
#include "bench/uber_bench.h"
#include "bench/toolchain_bench.h"
#include "bench/watch_bench.h"
#include "cli/commands.h"

namespace sk::cli {

namespace fs = std::filesystem;

namespace {

struct ModelsArgs {
  std::vector<std::string> targets, only, callgrind_functions;
  std::string backend = "osmesa", format = "text", out, peer_cache = "build/.cache/peers", callgrind_child;
  int device = -1, size = 1024, frames = 10, warmup = 2, evals = 8, callgrind_size = 64;
  bool callgrind = false, no_peers = false, no_uber = false, no_naive = false, guards = false;
};

// Whether an ES 3 context can be made here (probed in a child: never disturbs this process).
bool es_available(int device) {
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid == 0) {
    gl::ContextRequest rq;
    rq.backend = gl::Backend::EGL;
    rq.profile = gl::Profile::ES;
    rq.major = 3;
    rq.minor = 0;
    rq.device = device;
    std::string err;
    _exit(gl::create_context(rq, &err) ? 0 : 1);
  }
  int st = 0;
  if (pid < 0 || waitpid(pid, &st, 0) != pid) return false;
  return WIFEXITED(st) && WEXITSTATUS(st) == 0;
}

std::string machine_line() {
  std::string cpu;
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  int n = 0;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      if (cpu.empty()) cpu = line.substr(line.find(':') + 2);
      ++n;
    }
  utsname u{};
  uname(&u);
  return fmt::format("{} {} {}, {} x {}", u.sysname, u.release, u.machine, n, cpu);
}

int run_models(const ModelsArgs& a) {
  ModelBenchOptions o;
  o.backend = parse_backend(a.backend);
  o.device = a.device;
  o.size = a.size;
  o.frames = a.frames;
  o.warmup = a.warmup;
  o.evals = a.evals;
  o.include_dirs = module_include_dirs({});
  o.only = a.only;
  if (fs::exists("manifest.toml")) o.defines = load_manifest("manifest.toml").defines;
  std::vector<std::string> tnames = a.targets;
  if (tnames.empty()) {
    tnames = {"120", "450"};
    if (a.callgrind_child.empty() && (o.backend == gl::Backend::EGL || es_available(a.device))) tnames.push_back("300es");
  }
  o.targets = parse_targets(tnames);
  std::vector<Diagnostic> diags;
  PeerSetup peers;
  if (!a.no_peers) {
    peers = ensure_peers(a.peer_cache, a.callgrind_child.empty());
    if (peers.available) {
      o.include_dirs.push_back(peers.adapters);
      o.include_dirs.push_back(peers.node_modules);
    }
  } else {
    peers.status = "not benchmarked (--no-peers)";
  }
  if (!a.no_naive) o.include_dirs.push_back(kNaiveDir);
  if (a.guards) o.include_dirs.push_back(kGuardsDir);
  std::vector<BenchImpl> impls = discover_shadekit(o, &diags);
  if (!a.no_naive) {
    std::vector<BenchImpl> n = make_naive_impls(impls, o, &diags);
    impls.insert(impls.end(), std::make_move_iterator(n.begin()), std::make_move_iterator(n.end()));
  }
  if (a.guards) {
    std::vector<BenchImpl> g = make_guard_impls(impls, o, &diags);
    impls.insert(impls.end(), std::make_move_iterator(g.begin()), std::make_move_iterator(g.end()));
  }
  if (peers.available) {
    std::vector<BenchImpl> p = make_peer_impls(peers, o, &diags);
    impls.insert(impls.end(), std::make_move_iterator(p.begin()), std::make_move_iterator(p.end()));
  }
  std::vector<BenchImpl> chosen;
  for (auto& b : impls)
    if (selected(b, o.only) || (b.fn.name == "sk_lambert" && a.callgrind_child.empty())) chosen.push_back(b);
  if (!a.callgrind_child.empty()) {  // under valgrind: one instrumented draw
    if (chosen.empty()) return 2;
    return callgrind_child(chosen.front(), o.targets.front(), o, a.callgrind_child == "empty");
  }
  if (!a.no_peers) std::cerr << "bench: " << peers.status << "\n";
  ModelBenchRun run = run_model_bench(chosen, o);
  std::vector<UberRow> uber;
  std::string uber_renderer;
  if (!a.no_uber) uber = run_uber_bench(o, "glsl/programs", &run.diags, &uber_renderer);
  if (a.callgrind) {
    if (!callgrind_available()) {
      std::cerr << "bench: built without valgrind/callgrind.h: --callgrind skipped\n";
    } else {
      std::vector<std::string> fns = a.callgrind_functions;
      if (fns.empty()) {  // Lambert, and every default function with a naive twin (or ablations) and those
        fns = {"sk_lambert"};
        for (const auto& b : chosen) {
          if (b.family == "naive") fns.insert(fns.end(), {b.fn.name, twin_sibling(b.fn.name)});
          if (b.family == "guard") fns.insert(fns.end(), {b.fn.name, ablation_sibling(b.fn.name)});
          // the peers of the models whose goal is the fastest peer's cost (Lambert, Phong, Blinn-Phong)
          if ((b.family == "stackgl" || b.family == "lygia") &&
              (b.ours_name == "sk_lambert" || b.ours_name == "sk_phong" || b.ours_name == "sk_blinn_phong"))
            fns.push_back(b.label);
        }
      }
      fs::path dir = fs::temp_directory_path() / fmt::format("shadekit-callgrind-{}", static_cast<long>(::getpid()));
      fs::create_directories(dir);
      std::string cg_target;  // 450 when benchmarked, else the first desktop target
      for (const auto& t : o.targets)
        if (!t.es && (cg_target.empty() || t.name() == "450")) cg_target = t.name();
      for (auto& row : run.rows) {
        if (!row.ok || row.target.name() != cg_target) continue;
        bool want = false;
        for (const auto& f : fns) want |= f == row.impl->label || f == row.impl->fn.name;
        if (!want) continue;
        std::vector<std::string> args = {"bench", "models", "--only", row.impl->label, "--target", row.target.name(),
                                         "--size", std::to_string(a.callgrind_size), "--evals", std::to_string(a.evals),
                                         "--backend", a.backend, "--device", std::to_string(a.device), "--peer-cache", a.peer_cache};
        if (a.no_peers || (row.impl->family != "stackgl" && row.impl->family != "lygia")) args.push_back("--no-peers");
        if (row.impl->family != "naive") args.push_back("--no-naive");
        if (row.impl->family == "guard") args.push_back("--guards");
        double ir_fn = 0, ir_empty = 0;
        std::string err;
        std::string stem = (dir / row.impl->fn.name).string();
        std::cerr << "bench: callgrind " << row.impl->label << " on " << row.target.name() << "\n";
        if (callgrind_run(fs::read_symlink("/proc/self/exe").string(), args, false, stem + ".fn.out", &ir_fn, &err) &&
            callgrind_run(fs::read_symlink("/proc/self/exe").string(), args, true, stem + ".empty.out", &ir_empty, &err)) {
          double px = static_cast<double>(a.callgrind_size) * a.callgrind_size;
          row.ir_per_eval = (ir_fn - ir_empty) / (a.evals * px);
          row.ir_gross = ir_fn / px;
        } else {
          std::cerr << "bench: " << err << "\n";
        }
      }
    }
  }
  print_diagnostics(run.diags, Format::Text);
  BenchReport r;
  r.models = &run;
  r.uber = &uber;
  r.uber_renderer = uber_renderer;
  r.peer_status = peers.status;
  r.peer_packages = peers.packages;
  r.backend = a.backend + (a.device >= 0 ? fmt::format(" device {}", a.device) : "");
  r.machine = machine_line();
  r.size = a.size;
  r.frames = a.frames;
  r.warmup = a.warmup;
  r.evals = a.evals;
  r.callgrind_size = a.callgrind ? a.callgrind_size : 0;
  r.command = fmt::format("shadekit bench models --backend {}{} --size {} --frames {} --warmup {} --evals {}", a.backend,
                          a.device >= 0 ? fmt::format(" --device {}", a.device) : "", a.size, a.frames, a.warmup, a.evals);
  for (const auto& t : a.targets) r.command += " --target " + t;
  for (const auto& t : a.only) r.command += " --only " + t;
  if (a.callgrind) r.command += fmt::format(" --callgrind --callgrind-size {}", a.callgrind_size);
  if (a.no_peers) r.command += " --no-peers";
  if (a.no_uber) r.command += " --no-uber";
  if (a.no_naive) r.command += " --no-naive";
  if (a.guards) r.command += " --guards";
  if (!a.out.empty()) r.command += " --out " + a.out;
  std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  r.date = buf;
  if (a.format == "json") std::cout << report_json(r);
  else if (a.format == "csv") std::cout << report_csv(r);
  else std::cout << report_markdown(r, false);
  if (!a.out.empty()) {
    fs::create_directories(a.out);
    std::ofstream(fs::path(a.out) / "README.md") << report_markdown(r, true);
    std::ofstream(fs::path(a.out) / "speed-vs-error.svg") << report_svg(r);
  }
  bool any = false;
  for (const auto& x : run.rows) any |= x.ok;
  return any ? 0 : 1;
}

}  // namespace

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

  auto ma = std::make_shared<ModelsArgs>();
  CLI::App* md = bench->add_subcommand("models", "ns per pixel of every model, variant and peer against its error; uber vs specialized");
  md->add_option("--target", ma->targets, "Targets (default 120, 450, and 300es where EGL has ES)");
  md->add_option("--backend", ma->backend, "osmesa or egl")->capture_default_str();
  md->add_option("--device", ma->device, "EGL device (-1: Mesa surfaceless)")->capture_default_str();
  md->add_option("--size", ma->size, "Framebuffer side")->capture_default_str()->check(CLI::Range(4, 4096));
  md->add_option("--frames", ma->frames, "Timed frames")->capture_default_str()->check(CLI::Range(1, 512));
  md->add_option("--warmup", ma->warmup, "Warm-up frames")->capture_default_str()->check(CLI::Range(0, 100));
  md->add_option("--evals", ma->evals, "K: evaluations per pixel (perturbed inputs)")->capture_default_str()->check(CLI::Range(1, 256));
  md->add_option("--format", ma->format, "text, json or csv")->capture_default_str()->check(CLI::IsMember({"text", "json", "csv"}));
  md->add_option("--out", ma->out, "Write DIR/README.md and DIR/speed-vs-error.svg");
  md->add_option("--only", ma->only, "Only these implementations (label, function or family); sk_lambert always runs");
  md->add_flag("--callgrind", ma->callgrind, "Also Ir per evaluation under callgrind (LP_NUM_THREADS=0; slow)");
  md->add_option("--callgrind-size", ma->callgrind_size, "Framebuffer side under callgrind")->capture_default_str();
  md->add_option("--callgrind-function", ma->callgrind_functions, "Functions measured with --callgrind (default: 7)");
  md->add_flag("--no-peers", ma->no_peers, "Benchmark shadekit only");
  md->add_flag("--no-uber", ma->no_uber, "Skip the uber vs specialized table");
  md->add_flag("--no-naive", ma->no_naive, "Skip the naive twins (tests/bench/naive)");
  md->add_flag("--guards", ma->guards, "Also bench the guard ledger's ablations (tests/bench/guards): each default function without one guard");
  md->add_option("--peer-cache", ma->peer_cache, "npm --prefix for the peers (git-ignored)")->capture_default_str();
  md->add_option("--callgrind-child", ma->callgrind_child, "internal")->group("");
  md->callback([ma, exit_code] { *exit_code = run_models(*ma); });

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

  auto wa = std::make_shared<WatchBenchOptions>();
  CLI::App* wt = bench->add_subcommand("watch", "File save to rebuilt sources through the watcher (shadekit::Watcher)");
  wt->add_option("--manifest", wa->manifest, "Package copied to a temporary folder (with its glsl/)")->capture_default_str();
  wt->add_option("--saves", wa->saves, "Timed saves per module")->capture_default_str()->check(CLI::Range(1, 1000));
  wt->add_option("--module", wa->modules, "Modules saved, under glsl/ (default: shadekit/lambert.glsl shadekit/common.glsl)");
  wt->add_option("--target", wa->targets, "Targets rebuilt (default: each program's)");
  wt->add_flag("--no-reflection", [wa](std::int64_t) { wa->reflection = false; }, "Rebuild without reflecting");
  wt->callback([wa, exit_code] {
    WatchBenchResult r = bench_watch(*wa);
    std::cout << r.report();
    *exit_code = r.error.empty() ? 0 : 1;
  });
}

}  // namespace sk::cli
