// shadekit eval: evaluate one GLSL function on the GPU backend for every row of a CSV.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "browser/chromium.h"
#include "cli/commands.h"
#include "common/source_file.h"
#include "run/csv_io.h"
#include "run/function_eval.h"

namespace sk::cli {

namespace fs = std::filesystem;

std::vector<fs::path> module_include_dirs(const std::vector<std::string>& includes) {
  std::vector<fs::path> out;
  for (const auto& i : includes) out.push_back(fs::absolute(i));
  // The bundled package's modules, when run from the package root.
  std::error_code ec;
  if (fs::is_regular_file("manifest.toml", ec)) {
    try {
      Manifest m = load_manifest("manifest.toml");
      out.insert(out.end(), m.include_dirs.begin(), m.include_dirs.end());
    } catch (const InputError&) {
    }
  }
  return out;
}

gl::Backend parse_backend(const std::string& b, bool browser_ok) {
  if (b == "osmesa") return gl::Backend::OSMesa;
  if (b == "egl") return gl::Backend::EGL;
  if (b == "browser") {  // a missing browser is one message up front, not a skip per test
    if (!browser_ok)
      throw InputError{{"", 0, 0, Severity::Error, "--backend browser: only shadekit test and shadekit eval run in the browser", "cli"}};
    std::string why;
    if (browser::find_chromium(&why).empty())
      throw InputError{{"", 0, 0, Severity::Error, "--backend browser: " + why, "cli"}};
    return gl::Backend::Browser;
  }
  throw InputError{{"", 0, 0, Severity::Error, fmt::format("--backend {}: expected osmesa, egl or browser", b), "cli"}};
}

void add_eval(CLI::App& app, Common& common, int* exit_code) {
  struct Args {
    std::string module, function, inputs, out, target = "450", backend = "osmesa";
    int device = -1;
    double timeout = 60;
    std::vector<std::string> includes, defines;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("eval", "Evaluate a GLSL function on the GPU backend for each CSV row");
  cmd->add_option("--module", a->module, "Module, as included: shadekit/lambert.glsl")->required();
  cmd->add_option("--function", a->function, "Function name")->required();
  cmd->add_option("--inputs", a->inputs, "Input CSV (header: parameter names, vector.x ...)")->required();
  cmd->add_option("--out", a->out, "Output CSV (default: stdout)");
  cmd->add_option("--target", a->target, "Target")->capture_default_str();
  cmd->add_option("--backend", a->backend, "osmesa, egl or browser (WebGL in headless Chromium; 100es and 300es)")->capture_default_str();
  cmd->add_option("--device", a->device, "EGL device index (-1: Mesa surfaceless)")->capture_default_str();
  cmd->add_option("--timeout", a->timeout, "Seconds before the GPU job is killed")->capture_default_str();
  cmd->add_option("-I", a->includes, "Include folder (repeatable)")->allow_extra_args(false);
  cmd->add_option("-D", a->defines, "Define NAME[=VALUE] (repeatable)")->allow_extra_args(false);
  cmd->callback([a, &common, exit_code] {
    std::vector<Diagnostic> diags;
    auto fail = [&](int code) {
      if (common.format == Format::Json) std::cout << format_json(diags) << "\n";
      print_diagnostics(diags, common.format);
      *exit_code = code;
    };
    EvalSpec s;
    s.module = a->module;
    s.target = parse_targets({a->target}).front();
    s.include_dirs = module_include_dirs(a->includes);
    s.defines = parse_defines(a->defines);
    gl::Backend backend = parse_backend(a->backend, true);
    auto sigs = read_signatures(a->module, s.include_dirs, &diags);
    if (has_errors(diags)) return fail(1);
    const FunctionSig* fn = nullptr;
    for (const auto& f : sigs)
      if (f.name == a->function) fn = &f;
    if (!fn) {
      diags.push_back({a->module, 0, 0, Severity::Error,
                       fmt::format("no function '{}' in {} (or its includes)", a->function, a->module), "eval"});
      return fail(2);
    }
    s.fn = *fn;
    Diagnostic err;
    auto csv = read_source(a->inputs, &err);
    if (!csv) throw InputError{err};
    if (!read_eval_csv(csv->text, csv->display, s.fn, &s.inputs, &s.cases, &err)) throw InputError{err};
    std::vector<GpuJob> jobs;
    if (!make_eval_jobs(s, &jobs, &diags)) return fail(1);
    GpuOptions go;
    go.context = context_for(s.target, backend, a->device);
    go.timeout_seconds = a->timeout;
    GpuRunResult rr = run_gpu_jobs(jobs, go);
    if (!rr.context_ok) {
      diags.push_back({"", 0, 0, Severity::Error,
                       fmt::format("no GL context ({}): {}", gl::describe(go.context), rr.context_error), "eval"});
      return fail(2);
    }
    std::vector<float> results;
    std::string why;
    if (!collect_eval_results(s, jobs, 0, &results, &why)) {
      diags.push_back({a->module, 0, 0, Severity::Error, why, "eval"});
      return fail(1);
    }
    std::string text = write_eval_csv(s.fn, results, s.cases);
    if (a->out.empty()) {
      std::cout << text;
    } else if (!write_file_atomic(a->out, text, &why)) {
      diags.push_back({a->out, 0, 0, Severity::Error, why, "eval"});
      return fail(2);
    }
    *exit_code = 0;
  });
}

}  // namespace sk::cli
