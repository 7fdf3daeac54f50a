#include "scene/variant_choice.h"

#include <fmt/format.h>

#include <unistd.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "bench/callgrind_bench.h"
#include "bench/model_bench.h"
#include "bench/timing_child.h"
#include "common/source_file.h"
#include "reference/registry.h"

namespace sk {
namespace fs = std::filesystem;

bool FiguresCache::load(const fs::path& file, std::string* error) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return true;
  try {
    auto j = nlohmann::json::parse(slurp(file));
    for (auto& [k, v] : j.items())
      map_[k] = Figures{v.at("max_rel").get<double>(), v.at("p99_rel").get<double>(), v.at("ns").get<double>(),
                        v.value("ir", -1.0)};
  } catch (const std::exception& e) {
    *error = fmt::format("{}: not a figures cache ({})", display_path(file), e.what());
    return false;
  }
  return true;
}

const Figures* FiguresCache::find(const std::string& key) const {
  auto it = map_.find(key);
  return it == map_.end() ? nullptr : &it->second;
}

std::string FiguresCache::to_json() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [k, f] : map_) {
    j[k] = {{"max_rel", f.max_rel}, {"p99_rel", f.p99_rel}, {"ns", f.ns}};
    if (f.ir >= 0) j[k]["ir"] = f.ir;
  }
  return j.dump(2) + "\n";
}

const std::vector<FormFamily>& form_families() {
  static const std::vector<FormFamily> t = {
      {"oren_nayar", "SK_OREN_NAYAR_FORM", "sk_oren_nayar",
       // (sk_oren_nayar_fast is sk_oren_nayar itself since both take the polynomial angles)
       {{"exact", "sk_oren_nayar"}, {"qualitative", "sk_oren_nayar_qualitative"}},
       "roughness", "oren_nayar.glsl", {"oren_nayar"}},
      // (sk_ward_fast is sk_ward itself since both take the plain sum L + V)
      {"ward", "SK_WARD_FORM", "sk_ward", {{"exact", "sk_ward"}}, "roughness", "ward.glsl", {"ward"}},
      // The Fresnel factor of the specular models that call SK_FRESNEL_FN (fresnel.glsl); its
      // relative error carries over to theirs to first order (F multiplies the lobe).
      {"fresnel", "SK_FRESNEL_FORM", "sk_schlick", {{"exact", "sk_schlick"}, {"pow", "sk_schlick_pow"}}, "F0",
       "fresnel.glsl", {"cook_torrance", "ashikhmin_shirley"}},
  };
  return t;
}

bool callgrind_usable() {
#if defined(__SANITIZE_ADDRESS__)
  return false;  // valgrind cannot run an AddressSanitizer build
#else
  static const bool ok = callgrind_available() && std::system("valgrind --version >/dev/null 2>&1") == 0;
  return ok;
#endif
}

int pick_cheapest(std::vector<Candidate>& cs, double budget) {
  bool by_ir = !cs.empty();
  for (const auto& c : cs) by_ir &= c.fig.ir >= 0;
  auto cost = [&](const Candidate& c) { return by_ir ? c.fig.ir : c.fig.ns; };
  int best = -1;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    cs[i].meets = cs[i].fig.max_rel <= budget;
    if (cs[i].meets && (best < 0 || cost(cs[i]) < cost(cs[static_cast<std::size_t>(best)])))
      best = static_cast<int>(i);
  }
  return best;
}

namespace {

std::string macro_of(const std::string& form) {
  std::string u = "SK_FORM_";
  for (char c : form) u += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// Auto takes callgrind only where the CLI to run under valgrind is known.
bool use_callgrind(const ChoiceOptions& o) {
  return o.cost == CostMeasure::Callgrind || (o.cost == CostMeasure::Auto && callgrind_usable() && !o.shadekit.empty());
}

std::string figures_key(const std::string& fn, const Target& t, const ParamRange& p, const ChoiceOptions& o,
                        std::uint64_t src_hash) {
  std::string cost = use_callgrind(o) ? fmt::format("|ir={}px", o.callgrind_size) : "";
  return fmt::format("{}|{}|{}=[{},{}]|seed={}|cases={}|src={:016x}{}", fn, t.name(), p.name, p.lo, p.hi, o.seed,
                     o.size * o.size, src_hash, cost);
}

// Callgrind Ir per evaluation of one function: `shadekit bench models --callgrind-child` run
// under valgrind in the package root, the function's draw minus the empty shader's.
bool callgrind_cost(const std::string& fn, const ChoiceOptions& o, double* ir, std::string* error) {
  std::vector<std::string> args = {"bench", "models", "--only", fn, "--target", o.target.name(), "--size",
                                   std::to_string(o.callgrind_size), "--evals", "8", "--backend", "osmesa",
                                   "--no-peers"};
  fs::path dir = fs::temp_directory_path() / fmt::format("shadekit-scene-cg-{}", static_cast<long>(::getpid()));
  fs::create_directories(dir);
  std::string self = o.shadekit.string();
  double fn_ir = 0, empty_ir = 0;
  bool ok = callgrind_run(self, args, false, dir / (fn + ".fn.out"), &fn_ir, error, o.root) &&
            callgrind_run(self, args, true, dir / (fn + ".empty.out"), &empty_ir, error, o.root);
  if (ok) *ir = std::max(0.0, (fn_ir - empty_ir) / (8.0 * o.callgrind_size * o.callgrind_size));
  std::error_code ec;
  if (ok) fs::remove_all(dir, ec);  // on failure the logs stay for the message
  return ok;
}

// Measures every function of `wanted` not in the cache (one bench run), stores the figures.
bool measure(const std::vector<std::string>& wanted, const std::string& exact, const ParamRange& range,
             const ChoiceOptions& o, const std::vector<std::string>& keys, std::string* error) {
  ModelBenchOptions mo;
  mo.targets = {o.target};
  mo.size = o.size;
  mo.frames = 5;
  mo.warmup = 1;
  mo.include_dirs = {o.root / "glsl"};
  mo.tests_dir = o.root / "tests/functions";
  mo.module_dir = o.root / "glsl/shadekit";
  mo.timeout_seconds = o.timeout_seconds;
  if (use_callgrind(o) && (!callgrind_usable() || o.shadekit.empty())) {
    *error = o.shadekit.empty() ? "callgrind cost: no shadekit executable to run under valgrind"
                                : "--cost callgrind: valgrind (callgrind) is not available here";
    return false;
  }
  std::vector<Diagnostic> diags;
  std::vector<BenchImpl> all = discover_shadekit(mo, &diags), impls;
  const ref::RefFunction* r = ref::find_reference(exact);
  if (!r) {
    *error = fmt::format("no double reference of {}", exact);
    return false;
  }
  for (const auto& fn : wanted)
    for (const auto& b : all)
      if (b.fn.name == fn) {
        BenchImpl c = b;
        c.ref = r->eval;  // every formulation against the exact model's reference
        c.oracle = "reference of " + exact;
        InputGen g;
        if (range.fixed()) {
          g.kind = InputGen::Value;
          g.value = {range.lo};
        } else {
          g.kind = InputGen::Uniform;
          g.lo = range.lo;
          g.hi = range.hi;
        }
        c.regular.inputs[range.name] = g;
        c.regular.seed = o.seed;
        impls.push_back(std::move(c));
      }
  if (impls.size() != wanted.size()) {
    *error = fmt::format("cannot find every formulation of {} in {}", exact, display_path(mo.module_dir));
    return false;
  }
  ModelBenchRun run = run_model_bench(impls, mo);
  for (std::size_t i = 0; i < run.rows.size(); ++i) {
    const ImplResult& row = run.rows[i];
    if (!row.ok) {
      *error = fmt::format("measuring {} on {}: {}", row.impl->fn.name, o.target.name(), row.error);
      return false;
    }
    Figures f{row.err.max_rel, row.err.p99_rel, std::max(0.0, row.net_ns.median), -1};
    if (use_callgrind(o) && !callgrind_cost(row.impl->fn.name, o, &f.ir, error)) return false;
    o.cache->put(keys[i], f);
  }
  return true;
}

}  // namespace

bool choose_forms(const Scene& scene, const SceneMaterial& m, const ChoiceOptions& o, std::vector<FormChoice>* out,
                  std::vector<Diagnostic>* diags) {
  for (const auto& fam : form_families()) {
    bool used = false;
    for (const auto& u : fam.used_by) used |= m.diffuse == u || m.specular == u;
    if (!used) continue;
    FormChoice fc;
    fc.model = fam.model;
    fc.define = fam.define;
    if (!m.max_rel_error) {
      fc.why = fmt::format("{}: {}: no budget, exact form ({})", m.name, fam.model, fam.exact_function);
      out->push_back(std::move(fc));
      continue;
    }
    const ParamRange* range = m.param(fam.param);
    std::uint64_t h = fnv1a(slurp(o.root / "glsl/shadekit" / fam.module));
    std::vector<std::string> fns, keys, missing, missing_keys;
    for (const auto& [form, fn] : fam.forms) {
      fns.push_back(fn);
      keys.push_back(figures_key(fn, o.target, *range, o, h));
      if (!o.cache->find(keys.back())) {
        missing.push_back(fn);
        missing_keys.push_back(keys.back());
      }
    }
    o.cache->hits += fns.size() - missing.size();
    o.cache->misses += missing.size();
    std::string err;
    if (!missing.empty() && !measure(missing, fam.exact_function, *range, o, missing_keys, &err)) {
      diags->push_back({scene.display, m.budget_line, m.budget_col, Severity::Error, err, "scene"});
      return false;
    }
    for (std::size_t i = 0; i < fns.size(); ++i)
      fc.candidates.push_back({fam.forms[i].first, macro_of(fam.forms[i].first), fns[i], *o.cache->find(keys[i]), false});
    int pick = pick_cheapest(fc.candidates, *m.max_rel_error);
    std::string list;
    for (const auto& c : fc.candidates)
      list += fmt::format("{}{} {} (max rel {:.3g}, {}{:.3g} ns){}", list.empty() ? "" : ", ", c.form, c.function,
                          c.fig.max_rel, c.fig.ir >= 0 ? fmt::format("{:.1f} Ir, ", c.fig.ir) : "", c.fig.ns,
                          c.meets ? "" : " over budget");
    std::string where = range->fixed() ? fmt::format("{} {}", fam.param, range->lo)
                                       : fmt::format("{} [{}, {}]", fam.param, range->lo, range->hi);
    if (pick < 0) {
      diags->push_back({scene.display, m.budget_line, m.budget_col, Severity::Error,
                        fmt::format("material '{}': no formulation of {} meets max_rel_error = {} over {} on {}: {}",
                                    m.name, fam.model, *m.max_rel_error, where, o.target.name(), list),
                        "scene"});
      return false;
    }
    fc.pick = static_cast<std::size_t>(pick);
    bool by_ir = true;
    for (const auto& c : fc.candidates) by_ir &= c.fig.ir >= 0;
    fc.why = fmt::format("{}: {} (budget {}, {}, {}): {} -> pick {} (cheapest by {} that meets the budget)", m.name,
                         fam.model, *m.max_rel_error, where, o.target.name(), list, fc.candidates[fc.pick].function,
                         by_ir ? "callgrind Ir" : "wall-clock ns");
    out->push_back(std::move(fc));
  }
  return true;
}

}  // namespace sk
