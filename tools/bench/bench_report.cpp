#include "bench/bench_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "bench/naive_twins.h"
#include "bench/svg_panels.h"
#include "bench/svg_plot.h"

namespace sk {

namespace {

std::string g3(double v) { return std::isfinite(v) ? fmt::format("{:.3g}", v) : (std::isnan(v) ? "nan" : "inf"); }
std::string ns(double v) { return fmt::format("{:.3f}", v); }
// Largest E over the regular and the hard-case cases; "n/a" without S.
std::string max_e(const ImplResult& x) {
  if (!x.err.has_E) return "n/a";
  return g3(std::max(x.err.max_E, x.hard.has_E ? x.hard.max_E : 0.0));
}
std::string fs_stem(const std::string& module) {
  std::size_t slash = module.rfind('/'), dot = module.rfind('.');
  std::size_t b = slash == std::string::npos ? 0 : slash + 1;
  return module.substr(b, dot == std::string::npos || dot < b ? std::string::npos : dot - b);
}
bool is_peer(const ImplResult& x) {
  return x.impl->family != "shadekit" && x.impl->family != "naive" && x.impl->family != "guard";
}
std::string wc(const ErrorStats& e, bool p99) { return e.wc_cases ? g3(p99 ? e.wc_p99_rel : e.wc_max_rel) : "n/a"; }

std::string method(const BenchReport& r) {
  return fmt::format(
      "Method: {0}x{0} full-screen quad into an RGBA32F FBO; each pixel fetches its inputs (RGBA32F textures: "
      "{0}^2 cases of the function's regular-domain test in tests/functions) and evaluates the function K = {1} "
      "times on inputs perturbed by k*1e-7, summing into the output. An empty shader (same fetches, "
      "perturbations and write, inputs summed instead of the call) is timed too: ns/eval = (t_fn - median "
      "t_empty) / (K * pixels), median and [min, max] over {2} timed frames after {3} warm-up frames; clock: "
      "{4}. ratio = frame ns/px (K evaluations + fetch + write) over sk_lambert's in the same run and target "
      "(Lambert's net cost is within the noise of the empty shader, so a net ratio would divide by ~0). Errors: one unperturbed draw of the "
      "same pixels, and one of the test's hard-case set, against the double reference of the formula each "
      "implementation claims, on the float inputs the GPU saw. max E: over every case of both (the GPU's error "
      "in units of what the rounding of its float inputs alone forces, docs/function-tests.md; E <= 16 is the "
      "package's goal). wc max / p99 rel: relative error over the well-conditioned cases (N.L, N.V >= 0.05), "
      "where relative error is meaningful (n/a: no N and L inputs). hard: NaN / Inf / negative GPU values of "
      "the hard-case set.",
      r.size, r.evals, r.frames, r.warmup, r.models->clock);
}

}  // namespace

std::string report_markdown(const BenchReport& r, bool readme) {
  const ModelBenchRun& m = *r.models;
  std::string s;
  if (readme) {
    s += "# shadekit bench models: speed against error\n\n";
    s += fmt::format("- command: `{}`\n- machine: {}\n- backend: {}, renderer: {}, GL {}\n- date: {}\n- peers: {}\n",
                     r.command, r.machine, r.backend, m.renderer, m.gl_version, r.date, r.peer_status);
    for (const auto& p : r.peer_packages) s += "  - " + p + "\n";
    s += "\n![speed vs error](speed-vs-error.svg)\n\n";
  } else {
    s += fmt::format("renderer: {} ({}), clock: {}\npeers: {}\n", m.renderer, r.backend, m.clock, r.peer_status);
  }
  s += method(r) + "\n\n";
  s += "## Models and variants\n\n";
  s += "| implementation | target | ns/eval (median) | [min, max] | ratio to Lambert | frame ns/px | empty ns/px | "
       "max E | p99 E | wc max rel | wc p99 rel | oracle | hard NaN / Inf / neg | Ir/eval |\n";
  s += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto row = [&](const ImplResult& x) {
    if (!x.ok) return fmt::format("| {} | {} | failed: {} |||||||||||| \n", x.impl->label, x.target.name(), x.error);
    return fmt::format("| {} | {} | {} | [{}, {}] | {} | {} | {} | {} | {} | {} | {} | {} | {} / {} / {} of {} | {} |\n",
                       x.impl->label, x.target.name(), ns(x.net_ns.median), ns(x.net_ns.min), ns(x.net_ns.max),
                       fmt::format("{:.2f}", x.ratio), ns(x.gross_ns.median), ns(x.empty_ns.median), max_e(x),
                       x.err.has_E ? g3(x.err.p99_E) : "n/a", wc(x.err, false), wc(x.err, true), x.impl->oracle,
                       x.hard.nan, x.hard.inf, x.hard.neg, x.hard.cases, x.ir_per_eval >= 0 ? fmt::format("{:.1f}", x.ir_per_eval) : "-");
  };
  for (const auto& x : m.rows)
    if (x.impl->family == "shadekit") s += row(x);
  bool peers = false;
  for (const auto& x : m.rows) peers |= is_peer(x);
  if (peers) {
    s += "\n## Peers (same harness and inputs)\n\n";
    s += "| implementation | target | ns/eval | [min, max] | ratio to Lambert | max E (own formula) | wc max rel (own) | "
         "wc p99 rel (own) | ours | wc max rel vs ours | wc p99 rel vs ours | hard NaN / Inf / neg | Ir/eval |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& x : m.rows) {
      if (!is_peer(x)) continue;
      if (!x.ok) {
        s += fmt::format("| {} | {} | failed: {} ||||||||||| \n", x.impl->label, x.target.name(), x.error);
        continue;
      }
      bool ours = !x.impl->ours_name.empty();
      s += fmt::format("| {} | {} | {} | [{}, {}] | {:.2f} | {} | {} | {} | {} | {} | {} | {} / {} / {} of {} | {} |\n",
                       x.impl->label, x.target.name(), ns(x.net_ns.median), ns(x.net_ns.min), ns(x.net_ns.max), x.ratio,
                       max_e(x), wc(x.err, false), wc(x.err, true), ours ? x.impl->ours_name : "-",
                       ours ? wc(x.err_ours, false) : "-", ours ? wc(x.err_ours, true) : "-", x.hard.nan, x.hard.inf, x.hard.neg, x.hard.cases,
                       x.ir_per_eval >= 0 ? fmt::format("{:.1f}", x.ir_per_eval) : "-");
    }
    s += "\nWhere the peers' formulas differ from ours:\n\n";
    std::string last;
    for (const auto& x : m.rows)
      if (is_peer(x) && x.impl->label != last && !x.impl->notes.empty()) {
        bool dup = false;
        for (const auto& y : m.rows)
          if (&y == &x) break;
          else dup |= y.impl == x.impl;
        if (!dup) s += fmt::format("- {}: {}\n", x.impl->label, x.impl->notes);
        last = x.impl->label;
      }
  }
  s += naive_markdown(m, 1.10);
  s += guards_markdown(m);
  if (r.uber && !r.uber->empty()) {
    s += fmt::format("\n## Uber-program against specialized programs\n\n"
                     "glsl/programs/uber: a unit sphere (identity transforms, directional light, depth test) "
                     "filling a {0}x{0} RGBA32F target; ns per covered pixel (median of {1} frames, clear included), "
                     "selectors by uniform (uber) or -D SK_DIFFUSE/SK_SPECULAR (specialized); flattened fragment "
                     "source size as generated for the target.\n\n", r.size, r.frames);
    s += "| target | diffuse | specular | uber ns/px | specialized ns/px | uber / specialized | covered px | "
         "uber frag bytes / lines | specialized frag bytes / lines |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& u : *r.uber) {
      if (!u.ok) {
        s += fmt::format("| {} | {} | {} | failed: {} ||||||\n", u.target.name(), u.diffuse, u.specular, u.error);
        continue;
      }
      s += fmt::format("| {} | {} | {} | {} | {} | {:.2f} | {} | {} / {} | {} / {} |\n", u.target.name(), u.diffuse, u.specular,
                       ns(u.uber_ns.median), ns(u.special_ns.median), u.uber_ns.median / u.special_ns.median, u.covered,
                       u.uber_bytes, u.uber_lines, u.special_bytes, u.special_lines);
    }
  }
  if (r.callgrind_size > 0)
    s += fmt::format("\nIr/eval: callgrind, LP_NUM_THREADS=0, one warm {0}x{0} draw each of the function and the empty "
                     "shader: (Ir_fn - Ir_empty) / (K * pixels).\n", r.callgrind_size);
  return s;
}

std::string report_json(const BenchReport& r) {
  using nlohmann::json;
  json j;
  j["renderer"] = r.models->renderer;
  j["backend"] = r.backend;
  j["clock"] = r.models->clock;
  j["method"] = method(r);
  j["peers"] = r.peer_status;
  auto spread = [](const Spread& s) { return json{{"median", s.median}, {"min", s.min}, {"max", s.max}, {"q1", s.q1}, {"q3", s.q3}}; };
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(std::isnan(v) ? "nan" : "inf"); };
  auto err = [&](const ErrorStats& e) {
    json o{{"cases", e.cases}, {"rel_cases", e.rel_cases}, {"max_rel", num(e.max_rel)}, {"p99_rel", num(e.p99_rel)},
           {"wc_cases", e.wc_cases}, {"nan", e.nan}, {"inf", e.inf}, {"neg", e.neg}};
    if (e.wc_cases) o["wc_max_rel"] = num(e.wc_max_rel), o["wc_p99_rel"] = num(e.wc_p99_rel);
    if (e.has_E) o["max_E"] = num(e.max_E), o["p99_E"] = num(e.p99_E);
    return o;
  };
  for (const auto& x : r.models->rows) {
    json o{{"implementation", x.impl->label}, {"family", x.impl->family}, {"function", x.impl->fn.name},
           {"target", x.target.name()}, {"ok", x.ok}, {"oracle", x.impl->oracle}};
    if (!x.ok) o["error"] = x.error;
    else {
      o["ns_per_eval"] = spread(x.net_ns);
      o["frame_ns_per_px"] = spread(x.gross_ns);
      o["empty_ns_per_px"] = spread(x.empty_ns);
      o["ratio_to_lambert"] = x.ratio;
      o["error"] = err(x.err);
      o["hard"] = err(x.hard);
      if (!x.impl->ours_name.empty()) o["error_vs_ours"] = err(x.err_ours), o["ours"] = x.impl->ours_name;
      if (!x.impl->notes.empty()) o["differences"] = x.impl->notes;
      if (x.ir_per_eval >= 0) o["ir_per_eval"] = x.ir_per_eval;
    }
    j["models"].push_back(o);
  }
  if (r.uber)
    for (const auto& u : *r.uber)
      j["uber"].push_back(json{{"target", u.target.name()}, {"diffuse", u.diffuse}, {"specular", u.specular}, {"ok", u.ok},
                               {"uber_ns_per_px", spread(u.uber_ns)}, {"specialized_ns_per_px", spread(u.special_ns)},
                               {"covered", u.covered}, {"uber_bytes", u.uber_bytes}, {"uber_lines", u.uber_lines},
                               {"specialized_bytes", u.special_bytes}, {"specialized_lines", u.special_lines}});
  return j.dump(2) + "\n";
}

std::string report_csv(const BenchReport& r) {
  std::string s = "kind,implementation,target,ns_median,ns_min,ns_max,ratio,max_rel,p99_rel,max_E,p99_E,wc_max_rel,"
                  "wc_p99_rel,max_rel_ours,p99_rel_ours,hard_nan,hard_inf,hard_neg,ir_per_eval,extra\n";
  auto opt = [](bool have, double v) { return have ? fmt::format("{:.6g}", v) : std::string(); };
  for (const auto& x : r.models->rows) {
    if (!x.ok) {
      s += fmt::format("model,{},{},,,,,,,,,,,,,,,,,\"failed\"\n", x.impl->label, x.target.name());
      continue;
    }
    const bool ours = !x.impl->ours_name.empty();
    s += fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{:.4g},{:.6g},{:.6g},{},{},{},{},{},{},{},{},{},{},\n",
                     x.impl->family == "shadekit" ? "model" : (is_peer(x) ? "peer" : x.impl->family), x.impl->label, x.target.name(), x.net_ns.median,
                     x.net_ns.min, x.net_ns.max, x.ratio, x.err.max_rel, x.err.p99_rel,
                     opt(x.err.has_E, std::max(x.err.max_E, x.hard.has_E ? x.hard.max_E : 0.0)), opt(x.err.has_E, x.err.p99_E),
                     opt(x.err.wc_cases > 0, x.err.wc_max_rel), opt(x.err.wc_cases > 0, x.err.wc_p99_rel),
                     opt(ours, x.err_ours.max_rel), opt(ours, x.err_ours.p99_rel), x.hard.nan, x.hard.inf, x.hard.neg,
                     x.ir_per_eval >= 0 ? fmt::format("{:.2f}", x.ir_per_eval) : "");
  }
  if (r.uber)
    for (const auto& u : *r.uber)
      s += fmt::format("uber,{} x {},{},{:.6g},{:.6g},{:.6g},{:.4g},,,,,,,,,\"specialized {:.6g} ns/px; bytes {}/{}\"\n",
                       u.diffuse, u.specular, u.target.name(), u.uber_ns.median, u.uber_ns.min, u.uber_ns.max,
                       u.special_ns.median > 0 ? u.uber_ns.median / u.special_ns.median : 0, u.special_ns.median,
                       u.uber_bytes, u.special_bytes);
  return s;
}

std::string report_svg(const BenchReport& r) {
  std::string target;  // 450 when benched, else the first
  for (const auto& x : r.models->rows)
    if (x.ok && (target.empty() || x.target.name() == "450")) target = x.target.name();
  // Panel of a row: the module of its shadekit function (a twin's sibling, a peer's model of the
  // same name); peers without a model of ours (a D term alone) have no panel.
  std::map<std::string, std::string> module_of;
  for (const auto& x : r.models->rows)
    if (x.impl->family == "shadekit") module_of[x.impl->fn.name] = fs_stem(x.impl->module);
  static const std::map<std::string, std::string> names = {
      {"lambert", "Lambert"}, {"toon", "toon"}, {"phong", "Phong"}, {"blinn_phong", "Blinn-Phong"},
      {"oren_nayar", "Oren-Nayar"}, {"ashikhmin_shirley", "Ashikhmin-Shirley"}, {"ward", "Ward"},
      {"cook_torrance", "Cook-Torrance"}, {"fresnel", "Fresnel"}};
  std::vector<Panel> panels;
  std::map<std::string, std::size_t> index;
  auto wc_or_max = [](const ErrorStats& e) { return e.wc_cases ? e.wc_max_rel : e.max_rel; };
  for (const auto& x : r.models->rows) {
    if (!x.ok || x.target.name() != target) continue;
    const std::string& f = x.impl->family;
    std::string model = f == "shadekit" ? x.impl->fn.name : (f == "naive" ? twin_sibling(x.impl->fn.name) : x.impl->ours_name);
    auto m = module_of.find(model);
    if (m == module_of.end()) continue;
    const bool peer = f != "shadekit" && f != "naive";
    if (!index.count(m->second)) {
      index[m->second] = panels.size();
      auto n = names.find(m->second);
      panels.push_back({n == names.end() ? m->second : n->second, {}});
    }
    std::string label = x.impl->label + (f == "naive" ? " (twin)" : "");
    panels[index[m->second]].points.push_back(
        {label, x.net_ns.median, peer ? wc_or_max(x.err_ours) : wc_or_max(x.err), f});
  }
  PanelSpec sp;
  sp.title = fmt::format("Cost against error, target {} ({}), {}", target, r.backend, r.models->renderer);
  sp.note = "Error against the double reference of the model the implementation stands for (a peer: our model of its "
            "name; its error against its own formula is in the tables). Axes shared by every panel; off: a relative error above 1.";
  sp.x_label = "ns per evaluation per pixel (empty shader subtracted; cost ~0: at or below the timing noise, drawn at the left edge), log";
  sp.y_label = "max relative error, well-conditioned cases (N.L, N.V >= 0.05; all cases where there is no N.L), log";
  return svg_panels(panels, sp);
}

}  // namespace sk
