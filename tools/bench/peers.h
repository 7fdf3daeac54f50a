// Peer implementations benchmarked in the same run and harness: lygia and the stackgl
// glsl-* modules, installed with `npm install --prefix <cache>` into an ignored cache folder,
// each function behind a small adapter module (GLSL) that calls it with our argument order and
// defines it as sk_peer_<name>. stackgl files use glslify pragmas: the adapter's copy strips
// `export(...)` and inlines `NAME = require(PATH)` (renaming the export to NAME) as glslify
// does; lygia is included with its own relative #include paths (node_modules is an -I folder).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "bench/model_bench.h"

namespace sk {

struct PeerSetup {
  bool available = false;
  std::string status;                  // one line: installed, cached, or why not
  std::filesystem::path cache;         // --prefix of npm install
  std::filesystem::path node_modules;  // cache/node_modules (an include folder)
  std::filesystem::path adapters;      // cache/adapters (sk_peer/*.glsl), an include folder
  std::vector<std::string> packages;   // "lygia 1.4.1", ...
};

// The npm packages the bench installs.
const std::vector<std::string>& peer_packages();

// Uses the cache when every package is there, else runs npm install (when `install`).
PeerSetup ensure_peers(const std::filesystem::path& cache, bool install);

// Writes the adapter modules and returns one BenchImpl per peer function (inputs and our
// reference from the same-named shadekit model's tests). Include dirs: add s.adapters and
// s.node_modules to the bench's include folders.
std::vector<BenchImpl> make_peer_impls(const PeerSetup& s, const ModelBenchOptions& o, std::vector<Diagnostic>* diags);

// glslify's require/export for one file, as text (exposed for the tests). `rename`: the name
// the importer gives the file's export ("" keeps it).
std::string glslify_inline(const std::filesystem::path& file, const std::filesystem::path& node_modules,
                           const std::string& rename, std::string* error, int depth = 0);

}  // namespace sk
