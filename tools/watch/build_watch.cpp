#include "watch/build_watch.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <iostream>

#include "common/diagnostic.h"
#include "shadekit/watch.h"

namespace sk {

namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_stop_signal(int) { g_stop = 1; }

}  // namespace

void install_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: the watcher's poll() returns at once on a signal
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() { return g_stop != 0; }

int run_build_watch(const Manifest& m, const BuildOptions& o, const BuildWatchOptions& w) {
  shadekit::Package package = shadekit::Package::from_manifest(w.manifest.string());
  shadekit::WatchOptions wo;
  wo.rebuild = false;  // the build below writes the outputs; the watcher only says what changed
  wo.build.uniform_blocks = o.outputs.uniform_blocks;
  wo.build.defines = o.defines;
  for (const auto& d : o.include_dirs) wo.build.include_dirs.push_back(d.string());
  for (const auto& t : o.targets) wo.targets.push_back(t.name());
  shadekit::Watcher watcher(package, wo);
  if (!package.ok() || !watcher.ok()) {
    for (const auto& d : package.diagnostics()) std::cerr << shadekit::format_diagnostic(d) << "\n";
    if (!watcher.error().empty()) std::cerr << "shadekit: --watch: " << watcher.error() << "\n";
    return 2;
  }
  // With --format json stdout carries only the JSON objects; the summary lines go to stderr.
  std::ostream& info = w.json ? std::cerr : std::cout;
  info << fmt::format("watching {} files for {} programs (Ctrl-C stops)\n", watcher.watched_files().size(),
                      m.programs.size())
       << std::flush;
  while (!stop_requested()) {
    auto u = watcher.wait(250);
    if (!u || stop_requested()) continue;
    auto start = std::chrono::steady_clock::now();
    Manifest sub = m;
    sub.programs.clear();
    for (const auto& p : m.programs)
      if (std::find(u->programs.begin(), u->programs.end(), p.name) != u->programs.end()) sub.programs.push_back(p);
    PackageBuild b = build_package(sub, o);
    std::string err;
    bool wrote = b.ok() && write_package(b, w.out, w.depfile, &err);
    if (b.ok() && !wrote) b.diags.push_back({"", 0, 0, Severity::Error, err, "output"});
    if (w.json) {
      std::cout << format_json(b.diags) << "\n" << std::flush;
    } else {
      for (const auto& d : b.diags) std::cerr << format_gcc(d) << "\n";
    }
    std::string names;
    for (const auto& p : u->programs) names += (names.empty() ? "" : " ") + p;
    std::size_t failed = 0;
    for (const auto& pb : b.programs) failed += pb.glslang != Check::Pass || pb.mesa == Check::Fail;
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cerr << std::flush;
    info << fmt::format("rebuilt {} ({} program x target, {} failed, {:.0f} ms): {}\n", names, b.programs.size(),
                        failed, ms, wrote ? fmt::format("wrote {}/", w.out.string()) : std::string("nothing written"))
         << std::flush;
  }
  info << "stopped\n" << std::flush;
  return 0;
}

}  // namespace sk
