#include "bench/naive_twins.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sk {

std::string twin_sibling(const std::string& naive_name) {
  const std::string prefix = "naive_";
  return naive_name.rfind(prefix, 0) == 0 ? "sk_" + naive_name.substr(prefix.size()) : std::string();
}

std::string ablation_sibling(const std::string& name) {
  const std::string prefix = "ablate_";
  const std::size_t sep = name.find("__");
  if (name.rfind(prefix, 0) != 0 || sep == std::string::npos || sep <= prefix.size() || sep + 2 >= name.size()) return {};
  return "sk_" + name.substr(prefix.size(), sep - prefix.size());
}

std::string ablation_guard(const std::string& name) {
  return ablation_sibling(name).empty() ? std::string() : name.substr(name.find("__") + 2);
}

namespace {

// Every function of `module` that `sibling_of` maps to a benched shadekit function, as that
// function's BenchImpl (its tests, reference, pole flag and floors) under the new family.
std::vector<BenchImpl> make_siblings(const std::vector<BenchImpl>& ours, const ModelBenchOptions& o,
                                     std::vector<Diagnostic>* diags, const std::string& module, const char* dir,
                                     const std::string& family, std::string (*sibling_of)(const std::string&)) {
  std::vector<BenchImpl> out;
  std::vector<Diagnostic> sd;
  std::vector<FunctionSig> sigs = read_signatures(module, o.include_dirs, &sd);
  if (sigs.empty()) {
    diags->insert(diags->end(), sd.begin(), sd.end());
    diags->push_back({module, 0, 0, Severity::Warning, "no " + family + " functions found (is " + std::string(dir) +
                      " on the include path?)", "bench"});
    return out;
  }
  for (const FunctionSig& fn : sigs) {
    const std::string sibling = sibling_of(fn.name);
    if (sibling.empty()) continue;
    auto it = std::find_if(ours.begin(), ours.end(),
                           [&](const BenchImpl& b) { return b.family == "shadekit" && b.fn.name == sibling; });
    if (it == ours.end()) {
      diags->push_back({module, 0, 0, Severity::Warning, fn.name + ": no benched " + sibling + " to stand beside", "bench"});
      continue;
    }
    BenchImpl b = *it;
    b.family = family;
    b.label = fn.name;
    b.module = module;
    b.fn = fn;
    b.oracle = "reference of " + sibling;
    b.notes.clear();
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace

std::vector<BenchImpl> make_naive_impls(const std::vector<BenchImpl>& ours, const ModelBenchOptions& o,
                                        std::vector<Diagnostic>* diags) {
  return make_siblings(ours, o, diags, "sk_naive/twins.glsl", kNaiveDir, "naive", twin_sibling);
}

std::vector<BenchImpl> make_guard_impls(const std::vector<BenchImpl>& ours, const ModelBenchOptions& o,
                                        std::vector<Diagnostic>* diags) {
  return make_siblings(ours, o, diags, "sk_guards/ablations.glsl", kGuardsDir, "guard", ablation_sibling);
}

namespace {

std::string g3(double v) { return std::isfinite(v) ? fmt::format("{:.3g}", v) : (std::isnan(v) ? "nan" : "inf"); }

double max_e(const ImplResult& x) { return std::max(x.err.max_E, x.hard.has_E ? x.hard.max_E : 0.0); }

std::string ratio(double a, double b) { return a >= 0 && b > 0 ? fmt::format("{:.2f}", a / b) : "-"; }

// A ns/eval this small is within the timing noise of every backend here (the empty shader's
// frame-to-frame spread): no ratio is read into it.
constexpr double kNsNoise = 0.01;

// The row of the shadekit function `name` on `target` in `run`, or null.
const ImplResult* shadekit_row(const ModelBenchRun& run, const std::string& name, const std::string& target) {
  for (const auto& x : run.rows)
    if (x.ok && x.impl->family == "shadekit" && x.impl->fn.name == name && x.target.name() == target) return &x;
  return nullptr;
}

}  // namespace

std::string naive_markdown(const ModelBenchRun& run, double cost_goal) {
  std::string s;
  bool any = false;
  for (const auto& x : run.rows) any |= x.impl->family == "naive";
  if (!any) return s;
  s += "\n## Against the naive twins\n\n";
  s += fmt::format(
      "Each default function beside its naive twin (tests/bench/naive/sk_naive/twins.glsl: the same formula written "
      "plainly, no guards; never shipped), same inputs, same reference. Goal: cost at most {:.2f}x the twin's "
      "(callgrind Ir/eval where measured, deterministic; ns/eval always), with the same or better max E (or E <= 16), "
      "wc max rel (within 1.5x and 1e-7: the rounding of a different order of operations) and no NaN / Inf / "
      "negative value on the hard cases. \"noise\": both below {:.2f} ns/eval, within the "
      "timing noise; ns ratios are noisy on llvmpipe in general (its callgrind Ir are not).\n\n", cost_goal, kNsNoise);
  s += "| function | target | ns/eval ours / twin | ns ratio | Ir/eval ours / twin | Ir ratio | max E ours / twin | "
       "wc max rel ours / twin | hard NaN+Inf+neg ours / twin | goal |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : run.rows) {
    if (t.impl->family != "naive" || !t.ok) continue;
    const std::string sibling = twin_sibling(t.impl->fn.name);
    const ImplResult* o = shadekit_row(run, sibling, t.target.name());
    if (!o) continue;
    const long long bad_o = o->hard.nan + o->hard.inf + o->hard.neg, bad_t = t.hard.nan + t.hard.inf + t.hard.neg;
    const bool have_ir = o->ir_per_eval >= 0 && t.ir_per_eval > 0;
    const bool ns_ok = std::max(o->net_ns.median, t.net_ns.median) >= kNsNoise && t.net_ns.median > 0;
    const double cost = have_ir ? o->ir_per_eval / t.ir_per_eval : (ns_ok ? o->net_ns.median / t.net_ns.median : NAN);
    const bool err_ok = !(max_e(*o) > std::max(16.0, max_e(t))) &&
                        !(o->err.wc_cases && t.err.wc_cases && o->err.wc_max_rel > 1.5 * t.err.wc_max_rel + 1e-7);
    std::string goal = std::isnan(cost) ? "-" : (cost <= cost_goal ? "cost met" : fmt::format("cost {:.2f}x", cost));
    goal += bad_o == 0 ? "" : ", hard cases fail";
    goal += err_ok ? "" : ", error worse";
    s += fmt::format("| {} | {} | {:.3f} / {:.3f} | {} | {} / {} | {} | {} / {} | {} / {} | {} / {} | {} |\n", sibling,
                     t.target.name(), o->net_ns.median, t.net_ns.median,
                     ns_ok ? ratio(o->net_ns.median, t.net_ns.median) : "noise",
                     o->ir_per_eval >= 0 ? fmt::format("{:.1f}", o->ir_per_eval) : "-",
                     t.ir_per_eval >= 0 ? fmt::format("{:.1f}", t.ir_per_eval) : "-",
                     have_ir ? ratio(o->ir_per_eval, t.ir_per_eval) : "-", g3(max_e(*o)), g3(max_e(t)),
                     o->err.wc_cases ? g3(o->err.wc_max_rel) : "n/a", t.err.wc_cases ? g3(t.err.wc_max_rel) : "n/a",
                     bad_o, bad_t, goal);
  }
  return s;
}

std::string guards_markdown(const ModelBenchRun& run) {
  std::string s;
  for (const auto& t : run.rows) {
    if (t.impl->family != "guard" || !t.ok) continue;
    const std::string sibling = ablation_sibling(t.impl->fn.name);
    const ImplResult* o = shadekit_row(run, sibling, t.target.name());
    if (!o) continue;
    if (s.empty())
      s = "\n## What each guard costs\n\n"
          "Each default function beside itself with one guard or accurate form taken out (tests/bench/guards/sk_guards/"
          "ablations.glsl; never shipped), same inputs, same reference. cost: ours minus the ablation (callgrind Ir/eval "
          "where measured, ns/eval always). What each guard buys beyond these errors (the function tests that fail "
          "without it): tests/bench/guards/ledger.py.\n\n"
          "| function | guard taken out | target | ns/eval ours / without | Ir/eval ours / without | Ir the guard costs | "
          "max E ours / without | hard NaN+Inf+neg ours / without |\n|---|---|---|---|---|---|---|---|\n";
    const bool have_ir = o->ir_per_eval >= 0 && t.ir_per_eval >= 0;
    s += fmt::format("| {} | {} | {} | {:.3f} / {:.3f} | {} | {} | {} / {} | {} / {} |\n", sibling,
                     ablation_guard(t.impl->fn.name), t.target.name(), o->net_ns.median, t.net_ns.median,
                     have_ir ? fmt::format("{:.1f} / {:.1f}", o->ir_per_eval, t.ir_per_eval) : "- / -",
                     have_ir ? fmt::format("{:+.1f}", o->ir_per_eval - t.ir_per_eval) : "-", g3(max_e(*o)), g3(max_e(t)),
                     o->hard.nan + o->hard.inf + o->hard.neg, t.hard.nan + t.hard.inf + t.hard.neg);
  }
  return s;
}

}  // namespace sk
