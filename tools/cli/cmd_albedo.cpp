// shadekit albedo: the directional albedo rho(theta_v) of a module function, on the GPU
// (docs/albedo.md).
#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "albedo/albedo.h"
#include "albedo/reference.h"
#include "albedo/report.h"
#include "cli/commands.h"
#include "common/source_file.h"
#include "run/function_eval.h"

namespace sk::cli {

namespace {

[[noreturn]] void bad(const std::string& message) {
  throw InputError{{"", 0, 0, Severity::Error, message, "albedo"}};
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

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = s.find(sep, start);
    out.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return out;
    start = at + 1;
  }
}

std::vector<double> parse_theta(const std::string& spec) {
  const auto parts = split(spec, ':');
  const std::string what = "--theta-v " + spec;
  if (parts.size() != 3) bad(what + ": expected FROM:TO:STEPS (degrees; STEPS values, endpoints included)");
  const double from = parse_number(parts[0], what), to = parse_number(parts[1], what);
  const double steps = parse_number(parts[2], what);
  if (steps != std::floor(steps) || steps < 1 || steps > 10000) bad(what + ": STEPS must be an integer in 1..10000");
  if (from < 0 || to >= 90 || from > to)
    bad(what + ": need 0 <= FROM <= TO < 90 (degrees; at 90 the viewer is on the horizon)");
  if (steps == 1 && from != to) bad(what + ": one step needs FROM = TO");
  std::vector<double> out;
  const int n = static_cast<int>(steps);
  for (int i = 0; i < n; ++i) out.push_back(n == 1 ? from : from + (to - from) * i / (n - 1));
  return out;
}

// --param NAME=V1,V2,... into req->param_values (signature order); F0 defaults to 1.
void assign_params(const std::vector<std::string>& args, albedo::Request* req) {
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
    for (const auto& v : split(a.substr(eq + 1), ',')) values[i].push_back(parse_number(v, "--param " + a));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (given[i]) continue;
    if (req->param_names[i] == "F0") values[i] = {1.0};  // a white furnace: no Fresnel loss
    else bad(fmt::format("{} needs --param {}=V1,V2,... (its parameters: {})", req->fn.name, req->param_names[i], known));
  }
  req->param_values = std::move(values);
}

}  // namespace

void add_albedo(CLI::App& app, Common& common, int* exit_code) {
  struct Args {
    std::string module, function, theta = "0:89:90", target = "450", backend = "osmesa", csv, svg;
    std::vector<std::string> params, includes, defines;
    int nodes = 128, device = -1;
    double timeout = 120;
    bool reference = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("albedo", "Directional albedo of a module function against theta_v, on the GPU");
  cmd->add_option("--module", a->module, "Module, as included: shadekit/phong.glsl")->required();
  cmd->add_option("--function", a->function, "Function name")->required();
  cmd->add_option("--param", a->params, "NAME=V1,V2,... (repeatable; each combination is a curve; F0 defaults to 1)")
      ->allow_extra_args(false);
  cmd->add_option("--theta-v", a->theta, "FROM:TO:STEPS in degrees, STEPS values, endpoints included")->capture_default_str();
  cmd->add_option("--nodes", a->nodes, "N (even, 8..512): the result from 2N x 8N nodes, its error from N x 4N and N/2 x 2N")
      ->capture_default_str();
  cmd->add_option("--target", a->target, "Target")->capture_default_str();
  cmd->add_option("--backend", a->backend, "osmesa or egl")->capture_default_str();
  cmd->add_option("--device", a->device, "EGL device index (-1: Mesa surfaceless)")->capture_default_str();
  cmd->add_option("--timeout", a->timeout, "Seconds before a GPU job is killed")->capture_default_str();
  cmd->add_option("--csv", a->csv, "CSV output (default: stdout)");
  cmd->add_option("--svg", a->svg, "SVG plot output");
  cmd->add_flag("--reference", a->reference,
                "Also integrate the double reference (same rule, and 4x finer) on the CPU: extra CSV columns");
  cmd->add_option("-I", a->includes, "Include folder (repeatable)")->allow_extra_args(false);
  cmd->add_option("-D", a->defines, "Define NAME[=VALUE] (repeatable)")->allow_extra_args(false);
  cmd->callback([a, &common, exit_code] {
    std::vector<Diagnostic> diags;
    auto fail = [&](int code) {
      if (common.format == Format::Json) std::cout << format_json(diags) << "\n";
      print_diagnostics(diags, common.format);
      *exit_code = code;
    };
    auto error = [&](const std::string& file, const std::string& message, int code) {
      diags.push_back({file, 0, 0, Severity::Error, message, "albedo"});
      fail(code);
    };
    albedo::Request req;
    req.module = a->module;
    req.target = parse_targets({a->target}).front();
    req.include_dirs = module_include_dirs(a->includes);
    req.defines = parse_defines(a->defines);
    const gl::Backend backend = parse_backend(a->backend);
    if (a->nodes < 8 || a->nodes > 512 || a->nodes % 2)
      bad(fmt::format("--nodes {}: expected an even number in 8..512", a->nodes));
    if (!(a->timeout > 0)) bad("--timeout: expected a positive number of seconds");
    req.nodes = a->nodes;
    req.theta_v = parse_theta(a->theta);
    auto sigs = read_signatures(a->module, req.include_dirs, &diags);
    if (has_errors(diags)) return fail(2);
    const FunctionSig* fn = nullptr;
    for (const auto& f : sigs)
      if (f.name == a->function) fn = &f;
    if (!fn) return error(a->module, fmt::format("no function '{}' in {} (or its includes)", a->function, a->module), 2);
    req.fn = *fn;
    std::string why;
    if (!albedo::check_signature(&req, &why)) return error(a->module, why, 2);
    assign_params(a->params, &req);
    if (albedo::case_count(req) > 65536)
      bad(fmt::format("{} cases (parameter combinations x theta_v values): at most 65536", albedo::case_count(req)));
    albedo::RefIntegrand integrand;
    if (a->reference && !albedo::make_integrand(req, &integrand, &why)) return error("", why, 2);

    std::vector<GpuJob> jobs;
    if (!albedo::make_jobs(req, &jobs, &diags)) return fail(1);
    GpuOptions go;
    go.context = context_for(req.target, backend, a->device);
    go.timeout_seconds = a->timeout;
    GpuRunResult rr = run_gpu_jobs(jobs, go);
    if (!rr.context_ok)
      return error("", fmt::format("no GL context ({}): {}", gl::describe(go.context), rr.context_error), 2);
    albedo::Report rep;
    rep.req = &req;
    rep.curves = albedo::combinations(req);
    rep.renderer = rr.renderer;
    if (!albedo::collect(req, jobs, &rep.results, &why)) return error(a->module, why, 1);
    albedo::ReferenceColumns refcols;
    if (a->reference) {
      albedo::reference_columns(req, integrand, &refcols.same_rule, &refcols.finer_rule);
      rep.reference = &refcols;
    }
    for (std::size_t i = 0; i < rep.results.size(); ++i) {
      const auto& cr = rep.results[i];
      const std::string where = fmt::format("{} {} at theta_v {}", req.fn.name,
                                            albedo::curve_label(req, rep.curves[i / req.theta_v.size()]),
                                            albedo::num(req.theta_v[i % req.theta_v.size()]));
      if (cr.nonfinite)
        diags.push_back({a->module, 0, 0, Severity::Error, where + ": the function was NaN or Inf at some node; albedo nan",
                         "albedo"});
      else if (cr.negative)
        diags.push_back({a->module, 0, 0, Severity::Warning, where + ": the function is negative at some nodes", "albedo"});
    }
    const std::string text = albedo::csv_text(rep);
    if (a->csv.empty()) {
      std::cout << text;
    } else {
      if (!write_file_atomic(a->csv, text, &why)) return error(a->csv, why, 2);
      std::cout << albedo::summary_text(rep);
    }
    if (!a->svg.empty() && !write_file_atomic(a->svg, albedo::svg_plot(rep), &why)) return error(a->svg, why, 2);
    print_diagnostics(diags, common.format);
    *exit_code = exit_code_for(diags);
  });
}

}  // namespace sk::cli
