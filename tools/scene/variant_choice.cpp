#include "scene/variant_choice.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "bench/model_bench.h"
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
      map_[k] = Figures{v.at("max_rel").get<double>(), v.at("p99_rel").get<double>(), v.at("ns").get<double>()};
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
  for (const auto& [k, f] : map_) j[k] = {{"max_rel", f.max_rel}, {"p99_rel", f.p99_rel}, {"ns", f.ns}};
  return j.dump(2) + "\n";
}

const std::vector<FormFamily>& form_families() {
  static const std::vector<FormFamily> t = {
      {"oren_nayar", "SK_OREN_NAYAR_FORM", "sk_oren_nayar",
       {{"exact", "sk_oren_nayar"}, {"fast", "sk_oren_nayar_fast"}, {"qualitative", "sk_oren_nayar_qualitative"}}},
      {"ward", "SK_WARD_FORM", "sk_ward", {{"exact", "sk_ward"}, {"fast", "sk_ward_fast"}}},
  };
  return t;
}

int pick_cheapest(std::vector<Candidate>& cs, double budget) {
  int best = -1;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    cs[i].meets = cs[i].fig.max_rel <= budget;
    if (cs[i].meets && (best < 0 || cs[i].fig.ns < cs[static_cast<std::size_t>(best)].fig.ns))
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

std::string figures_key(const std::string& fn, const Target& t, const ParamRange& p, const ChoiceOptions& o,
                        std::uint64_t src_hash) {
  return fmt::format("{}|{}|{}=[{},{}]|seed={}|cases={}|src={:016x}", fn, t.name(), p.name, p.lo, p.hi, o.seed,
                     o.size * o.size, src_hash);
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
    o.cache->put(keys[i], Figures{row.err.max_rel, row.err.p99_rel, std::max(0.0, row.net_ns.median)});
  }
  return true;
}

}  // namespace

bool choose_forms(const Scene& scene, const SceneMaterial& m, const ChoiceOptions& o, std::vector<FormChoice>* out,
                  std::vector<Diagnostic>* diags) {
  for (const auto& fam : form_families()) {
    if (m.diffuse != fam.model && m.specular != fam.model) continue;
    FormChoice fc;
    fc.model = fam.model;
    fc.define = fam.define;
    if (!m.max_rel_error) {
      fc.why = fmt::format("{}: {}: no budget, exact form ({})", m.name, fam.model, fam.exact_function);
      out->push_back(std::move(fc));
      continue;
    }
    const ParamRange* range = m.param("roughness");
    std::string module = fam.model == "ward" ? "ward.glsl" : "oren_nayar.glsl";
    std::uint64_t h = fnv1a(slurp(o.root / "glsl/shadekit" / module));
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
      list += fmt::format("{}{} {} (max rel {:.3g}, {:.3g} ns){}", list.empty() ? "" : ", ", c.form, c.function,
                          c.fig.max_rel, c.fig.ns, c.meets ? "" : " over budget");
    std::string where = range->fixed() ? fmt::format("roughness {}", range->lo)
                                       : fmt::format("roughness [{}, {}]", range->lo, range->hi);
    if (pick < 0) {
      diags->push_back({scene.display, m.budget_line, m.budget_col, Severity::Error,
                        fmt::format("material '{}': no formulation of {} meets max_rel_error = {} over {} on {}: {}",
                                    m.name, fam.model, *m.max_rel_error, where, o.target.name(), list),
                        "scene"});
      return false;
    }
    fc.pick = static_cast<std::size_t>(pick);
    fc.why = fmt::format("{}: {} (budget {}, {}, {}): {} -> pick {} (cheapest that meets the budget)", m.name,
                         fam.model, *m.max_rel_error, where, o.target.name(), list, fc.candidates[fc.pick].function);
    out->push_back(std::move(fc));
  }
  return true;
}

}  // namespace sk
