// `shadekit build --watch`: after the first build, rebuild the programs an edit affected
// (shadekit::Watcher), print their diagnostics and write their outputs, until SIGINT or
// SIGTERM. Part of the shadekit executable only (it writes files through write_package).
#pragma once
#include <filesystem>
#include <string>

#include "build/package_build.h"

namespace sk {

// Makes SIGINT and SIGTERM set a flag instead of ending the process, so a write in
// progress finishes (write_package's temporary file is renamed, never left behind) and the
// watch loop stops at its next check. Call before the first build.
void install_stop_signals();
bool stop_requested();

struct BuildWatchOptions {
  std::filesystem::path manifest, out;
  bool depfile = false;
  bool json = false;  // diagnostics as one JSON object per rebuild instead of GCC lines
};

// Runs until a stop signal; returns the exit code (0 once stopped, 2 when nothing could be
// watched).
int run_build_watch(const Manifest& m, const BuildOptions& o, const BuildWatchOptions& w);

}  // namespace sk
