// shadekit errmap: maps of the input-rounding-aware error E of a module function over the
// slice view (theta_h, theta_d) of BRDF Explorer, on the GPU against the double reference
// (docs/errmap.md).
#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <set>

#include "cli/commands.h"
#include "common/source_file.h"
#include "errmap/errmap.h"
#include "errmap/report.h"
#include "run/function_eval.h"

namespace sk::cli {

namespace {

[[noreturn]] void bad(const std::string& message) {
  throw InputError{{"", 0, 0, Severity::Error, message, "errmap"}};
}

double parse_number(const std::string& text, const std::string& what) {
  const char* b = text.c_str();
  char* e = nullptr;
  errno = 0;
  const double v = std::strtod(b, &e);
  if (text.empty() || e == b || *e != '\0' || errno == ERANGE || !std::isfinite(v))
    bad(fmt::format("{}: '{}' is not a finite number", what, text));
  return v;
}

// --param NAME=V1,V2,... into req->param_values (signature order); every parameter is needed.
void assign_params(const std::vector<std::string>& args, errmap::Request* req) {
  std::vector<std::vector<double>> values(req->param_names.size());
  std::vector<bool> given(req->param_names.size(), false);
  std::string known;
  for (const auto& n : req->param_names) known += (known.empty() ? "" : ", ") + n;
  for (const auto& a : args) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) bad(fmt::format("--param {}: expected NAME=V1,V2,...", a));
    const std::string name = a.substr(0, eq);
    std::size_t i = 0;
    while (i < req->param_names.size() && req->param_names[i] != name) ++i;
    if (i == req->param_names.size())
      bad(fmt::format("--param {}: {} has no float parameter '{}' (its parameters: {})", a, req->fn.name, name,
                      known.empty() ? "none besides N, L, V" : known));
    if (given[i]) bad(fmt::format("--param {}: '{}' given twice", a, name));
    given[i] = true;
    std::set<double> seen;
    std::string rest = a.substr(eq + 1);
    for (std::size_t start = 0;;) {
      const std::size_t comma = rest.find(',', start);
      const double v = parse_number(rest.substr(start, comma == std::string::npos ? comma : comma - start), "--param " + a);
      if (!seen.insert(v).second) bad(fmt::format("--param {}: the value {} is listed twice", a, errmap::num(v, 9)));
      values[i].push_back(v);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!given[i]) bad(fmt::format("{} needs --param {}=V1,V2,... (its parameters: {})", req->fn.name, req->param_names[i], known));
  req->param_values = std::move(values);
}

}  // namespace

void add_errmap(CLI::App& app, Common& common, int* exit_code) {
  struct Args {
    std::string module, function, reference, target = "450", backend = "osmesa", out;
    std::vector<std::string> params, includes, defines;
    int size = 90, device = -1;
    double phi_d = 90, phi_h = 0, timeout = 120;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("errmap", "Maps of the error E over (theta_h, theta_d): GPU against the double reference");
  cmd->add_option("--module", a->module, "Module, as included: shadekit/cook_torrance.glsl")->required();
  cmd->add_option("--function", a->function, "Function name")->required();
  cmd->add_option("--param", a->params, "NAME=V1,V2,... for every float parameter (repeatable; each combination is a map)")
      ->allow_extra_args(false);
  cmd->add_option("--reference", a->reference, "Registry reference to compare with (default: the function's own)");
  cmd->add_option("--size", a->size, "Cells per axis (2..360): 90 / SIZE degrees each")->capture_default_str();
  cmd->add_option("--phi-d", a->phi_d, "The slice's difference azimuth phi_d in degrees (0..360)")->capture_default_str();
  cmd->add_option("--phi-h", a->phi_h, "The half vector's azimuth phi_h in degrees (0..360; anisotropic functions)")
      ->capture_default_str();
  cmd->add_option("--target", a->target, "Target")->capture_default_str();
  cmd->add_option("--backend", a->backend, "osmesa or egl")->capture_default_str();
  cmd->add_option("--device", a->device, "EGL device index (-1: Mesa surfaceless)")->capture_default_str();
  cmd->add_option("--timeout", a->timeout, "Seconds before the GPU job is killed")->capture_default_str();
  cmd->add_option("--out", a->out, "Output folder: <stem>.csv, .E.png, .value.png, .svg per map")->required();
  cmd->add_option("-I", a->includes, "Include folder (repeatable)")->allow_extra_args(false);
  cmd->add_option("-D", a->defines, "Define NAME[=VALUE] (repeatable)")->allow_extra_args(false);
  cmd->callback([a, &common, exit_code] {
    std::vector<Diagnostic> diags;
    auto error = [&](const std::string& file, const std::string& message, int code) {
      diags.push_back({file, 0, 0, Severity::Error, message, "errmap"});
      if (common.format == Format::Json) std::cout << format_json(diags) << "\n";
      print_diagnostics(diags, common.format);
      *exit_code = code;
    };
    errmap::Request req;
    req.module = a->module;
    req.target = parse_targets({a->target}).front();
    req.include_dirs = module_include_dirs(a->includes);
    req.defines = parse_defines(a->defines);
    const gl::Backend backend = parse_backend(a->backend);
    if (a->size < 2 || a->size > 360) bad(fmt::format("--size {}: expected 2..360 cells per axis", a->size));
    if (!(a->phi_d >= 0 && a->phi_d <= 360)) bad(fmt::format("--phi-d {}: expected 0..360 degrees", a->phi_d));
    if (!(a->phi_h >= 0 && a->phi_h <= 360)) bad(fmt::format("--phi-h {}: expected 0..360 degrees", a->phi_h));
    if (!(a->timeout > 0)) bad("--timeout: expected a positive number of seconds");
    req.size = a->size;
    req.phi_d = a->phi_d;
    req.phi_h = a->phi_h;
    auto sigs = read_signatures(a->module, req.include_dirs, &diags);
    if (has_errors(diags)) {
      if (common.format == Format::Json) std::cout << format_json(diags) << "\n";
      print_diagnostics(diags, common.format);
      *exit_code = 2;
      return;
    }
    diags.clear();
    const FunctionSig* fn = nullptr;
    for (const auto& f : sigs)
      if (f.name == a->function) fn = &f;
    if (!fn) return error(a->module, fmt::format("no function '{}' in {} (or its includes)", a->function, a->module), 2);
    req.fn = *fn;
    req.reference = a->reference.empty() ? fn->name : a->reference;
    std::string why;
    if (!errmap::check_signature(&req, &why)) return error(a->module, why, 2);
    assign_params(a->params, &req);
    if (errmap::combinations(req).size() > 64)
      bad(fmt::format("{} parameter combinations: at most 64 maps per run", errmap::combinations(req).size()));
    errmap::Prepared prep;
    if (!errmap::prepare(req, &prep, &why))
      return error("", why + (a->reference.empty() ? " (name the exact function with --reference)" : ""), 2);

    std::vector<GpuJob> jobs;
    if (!errmap::make_jobs(prep, &jobs, &diags)) {
      print_diagnostics(diags, common.format);
      *exit_code = 1;
      return;
    }
    GpuOptions go;
    go.context = context_for(req.target, backend, a->device);
    go.timeout_seconds = a->timeout;
    GpuRunResult rr = run_gpu_jobs(jobs, go);
    if (!rr.context_ok)
      return error("", fmt::format("no GL context ({}): {}", gl::describe(go.context), rr.context_error), 2);
    std::vector<errmap::Map> maps;
    if (!errmap::collect(prep, jobs, &maps, &why)) return error(a->module, why, 1);

    // Every file in memory first: a failure above leaves the folder untouched.
    errmap::Context ctx{&req, &prep, rr.renderer};
    std::vector<std::pair<std::string, std::string>> files;  // name, bytes
    std::string summary;
    for (const auto& m : maps) {
      const std::string stem = errmap::stem(req, m.params);
      const std::string e = errmap::e_png(ctx, m), v = errmap::value_png(ctx, m);
      files.emplace_back(stem + ".csv", errmap::csv_text(ctx, m));
      files.emplace_back(stem + ".E.png", e);
      files.emplace_back(stem + ".value.png", v);
      files.emplace_back(stem + ".svg", errmap::svg_text(ctx, m, e, v));
      summary += errmap::summary_line(ctx, m);
    }
    const std::filesystem::path dir(a->out);
    for (const auto& [name, bytes] : files)
      if (!write_file_atomic(dir / name, bytes, &why)) return error((dir / name).string(), why, 2);
    std::cout << summary;
    *exit_code = 0;
  });
}

}  // namespace sk::cli
