// shadekit bench models: cost (ns per pixel) of every model function, fast variant and peer
// implementation next to its error against a double reference, on the same pixels.
//
// Method: each pixel of a size x size full-screen quad fetches its inputs (RGBA32F textures,
// the inputs of the function's "regular domain" test in tests/functions, size^2 cases) and
// evaluates the function K times on inputs perturbed by k * 1e-7 (so no evaluation can be
// hoisted or merged), summing the results into an RGBA32F target. An "empty" shader with the
// same fetches, perturbations and write (the inputs summed instead of the call) is timed too;
// cost per evaluation = (t_function - t_empty) / (K * pixels). Errors: one unperturbed draw of
// the same inputs through run/function_eval, compared with the double reference on the float
// inputs the GPU saw; relative statistics over |reference| > the test's abs tolerance.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bench/bench_error.h"
#include "bench/timing_child.h"
#include "common/diagnostic.h"
#include "common/target.h"
#include "manifest/manifest.h"
#include "run/signature.h"
#include "run/test_file.h"

namespace sk {

// One implementation to bench: a shadekit function or a peer's adapter.
struct BenchImpl {
  std::string family;      // "shadekit", "stackgl", "lygia"
  std::string label;       // row label: "sk_oren_nayar_fast", "stackgl glsl-diffuse-oren-nayar"
  std::string module;      // as included: "shadekit/oren_nayar.glsl"
  FunctionSig fn;
  std::string oracle;      // what `ref` is: "reference", "reference of sk_oren_nayar", ...
  RefEval ref;             // the formula this implementation claims (or actually implements)
  bool pole = false;       // ref has no limit at the backscatter horizon (registry flag; S infinite)
  std::string ours_name;   // peers: our model of the same name ("" when none)
  RefEval ours;            // peers: our reference of that model
  FunctionTest regular, hard;  // input generators (count overridden), from tests/functions
  double abs_floor = 1e-7;     // values below are excluded from the relative statistics
  std::string notes;       // where the formula differs from ours
};

struct ImplResult {
  const BenchImpl* impl = nullptr;
  Target target;
  bool ok = false;
  std::string error;
  Spread net_ns;          // per evaluation and pixel, empty shader subtracted, / K
  Spread gross_ns;        // whole frame of the function shader / pixels
  Spread empty_ns;        // whole frame of the empty shader / pixels
  double ratio = 0;       // gross median / sk_lambert's gross median (same target, same run)
  ErrorStats err;         // against `ref` on the regular inputs (E, well-conditioned relative error)
  ErrorStats err_ours;    // peers: against our reference of the same named model
  ErrorStats hard;        // hard-case set: counts and E against `ref`
  double ir_per_eval = -1;  // --callgrind: (Ir(fn) - Ir(empty)) / (K * pixels); < 0: not measured
  double ir_gross = -1;     // Ir(fn) / pixels
};

struct ModelBenchOptions {
  std::vector<Target> targets;
  gl::Backend backend = gl::Backend::OSMesa;
  int device = -1;
  int size = 1024, frames = 10, warmup = 2, evals = 8;
  std::vector<std::filesystem::path> include_dirs;
  std::filesystem::path tests_dir = "tests/functions";
  std::filesystem::path module_dir = "glsl/shadekit";
  Defines defines;
  std::vector<std::string> only;  // labels or function names; empty: all
  double timeout_seconds = 300;
  TimingClock clock = TimingClock::Auto;
};

// The variant table: fast variants without a reference of their own -> the exact sibling
// whose reference is their oracle.
const std::vector<std::pair<std::string, std::string>>& variant_oracles();

// Every model function and variant of the modules in opts.module_dir (read_signatures), with
// its inputs from tests_dir/<module>.toml.
std::vector<BenchImpl> discover_shadekit(const ModelBenchOptions& opts, std::vector<Diagnostic>* diags);

// Loads a test file's regular-domain and hard-case tests of `function` into *impl.
bool load_impl_tests(const std::filesystem::path& test_file, const std::string& function, BenchImpl* impl,
                     std::string* error);

// The fragment shader (version-neutral) that evaluates fn `k` times per pixel, or the empty one.
std::string timing_fragment_source(const std::string& module, const FunctionSig& fn, int k, bool empty);

// Complete shader texts for `target`. False with diagnostics.
bool make_timing_draw(const BenchImpl& impl, const Target& t, const ModelBenchOptions& o, bool empty,
                      const std::vector<float>& inputs, TimedDraw* out, std::vector<Diagnostic>* diags);

// Makes the size^2 regular inputs (or the hard-case set) of an implementation.
bool make_impl_inputs(const BenchImpl& impl, bool hard, int cases, std::vector<float>* inputs, int* n,
                      std::string* error);

struct ModelBenchRun {
  std::vector<ImplResult> rows;
  std::string renderer, gl_version, clock, context_error;
  std::vector<Diagnostic> diags;
};

// Times and checks every implementation on every target.
ModelBenchRun run_model_bench(const std::vector<BenchImpl>& impls, const ModelBenchOptions& o);

// One stage of a bench shader through the variant generator (text_plain). `source` names the
// file for relative includes (default: a pseudo-file in the working directory).
bool generate_stage(const std::string& display, Stage stage, const std::string& text, const Target& t,
                    const std::vector<std::filesystem::path>& include_dirs, const Defines& defines,
                    std::string* out, std::vector<Diagnostic>* diags, const std::filesystem::path& source = {});

bool selected(const BenchImpl& impl, const std::vector<std::string>& only);

}  // namespace sk
