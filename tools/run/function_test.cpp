#include "run/function_test.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>

#include "common/huge_pages.h"
#include "common/source_file.h"
#include "reference/registry.h"
#include "run/csv_io.h"
#include "run/function_eval.h"
#include "run/inputs.h"

namespace sk {

namespace {

double ulp_distance(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return INFINITY;
  auto key = [](float f) {
    std::int32_t i;
    std::memcpy(&i, &f, 4);
    return i < 0 ? static_cast<std::int64_t>(INT32_MIN) - i : static_cast<std::int64_t>(i);
  };
  return static_cast<double>(std::llabs(key(a) - key(b)));
}

// One test on one target: what to run and what came back.
struct Plan {
  const FunctionTest* test;
  Target target;
  EvalSpec spec, swapped, oracle_spec;
  std::size_t job = 0, swapped_job = 0, oracle_job = 0;
  bool has_swapped = false, has_oracle = false;
  TestOutcome out;
};

std::string describe_inputs(const FunctionSig& fn, const float* in) {
  std::string s;
  int k = 0;
  for (const auto& p : fn.params) {
    if (p.out) continue;
    s += (s.empty() ? "" : " ") + p.name + "=";
    if (p.type.components > 1) s += "(";
    for (int c = 0; c < p.type.components; ++c) s += (c ? "," : "") + format_float(in[k++]);
    if (p.type.components > 1) s += ")";
  }
  return s;
}

std::string eval_header(const FunctionSig& fn) {
  std::string h;
  for (const auto& p : fn.params) {
    if (p.out) continue;
    for (int c = 0; c < p.type.components; ++c)
      h += (h.empty() ? "" : ",") + (p.type.components == 1 ? p.name : p.name + "." + "xyzw"[c]);
  }
  return h;
}

// Swaps the L and V parameters of each case (for reciprocity).
bool swap_lv(const FunctionSig& fn, std::vector<float>* in) {
  int k = 0, l = -1, v = -1;
  for (const auto& p : fn.params) {
    if (p.out) continue;
    if (p.name == "L" && p.type.components == 3) l = k;
    if (p.name == "V" && p.type.components == 3) v = k;
    k += p.type.components;
  }
  if (l < 0 || v < 0) return false;
  for (std::size_t c = 0; c < in->size() / static_cast<std::size_t>(k); ++c)
    for (int i = 0; i < 3; ++i) std::swap((*in)[c * k + l + i], (*in)[c * k + v + i]);
  return true;
}

void compare(Plan& p, const FunctionSig& fn, const std::vector<float>& gpu,
             const std::vector<double>& want, const std::vector<float>* swapped_gpu,
             const RunOptions& o, const std::string& file_stem) {
  TestOutcome& r = p.out;
  const FunctionTest& t = *p.test;
  const int rc = result_components(fn);
  const int comps = fn.input_components();
  std::vector<double> rels;
  reserve_huge(rels, static_cast<std::size_t>(p.spec.cases) * static_cast<std::size_t>(rc));
  std::vector<Worst> worst;
  std::vector<int> failing;
  auto has_prop = [&](const char* prop) { return std::find(t.properties.begin(), t.properties.end(), prop) != t.properties.end(); };
  // Looked up once: the loop below runs for every case.
  const bool non_negative = has_prop("non_negative"), finite = has_prop("finite");
  const bool bounded = has_prop("bounds") && t.bounds.has_value(), brdf = has_prop("reciprocity_brdf");
  int nl_offset = -1, k = 0;  // N and L, for reciprocity_brdf
  int n_off = -1;
  for (const auto& pp : fn.params) {
    if (pp.out) continue;
    if (pp.name == "N") n_off = k;
    if (pp.name == "L") nl_offset = k;
    k += pp.type.components;
  }
  double rel_sum = 0;
  for (int c = 0; c < p.spec.cases; ++c) {
    bool bad = false;
    for (int i = 0; i < rc; ++i) {
      float g = gpu[static_cast<std::size_t>(c) * rc + i];
      double w = want[static_cast<std::size_t>(c) * rc + i];
      if (std::isnan(g)) ++r.nan;
      if (std::isinf(g)) ++r.inf;
      if (g < 0) ++r.negative;
      double err = std::fabs(static_cast<double>(g) - w);
      double rel = w != 0 ? err / std::fabs(w) : (err == 0 ? 0 : INFINITY);
      double ulp = ulp_distance(g, static_cast<float>(w));
      if (std::isnan(w) || std::isnan(g) || std::isinf(g) != std::isinf(w)) { err = rel = ulp = INFINITY; }
      if (std::isinf(g) && std::isinf(w) && (g > 0) == (w > 0)) err = rel = ulp = 0;
      bool ok = err <= t.tol.abs || rel <= t.tol.rel || ulp <= t.tol.ulp;
      if (std::fabs(w) > t.tol.abs) {  // relative statistics where the value is not ~0
        rels.push_back(rel);
        rel_sum += std::isfinite(rel) ? rel : 0;
      }
      r.max_abs = std::max(r.max_abs, err);
      r.max_ulp = std::max(r.max_ulp, ulp);
      if (non_negative && g < 0) ok = false;
      if (finite && !std::isfinite(g)) ok = false;
      if (bounded && (g < t.bounds->first || g > t.bounds->second)) ok = false;
      if (swapped_gpu) {
        float s = (*swapped_gpu)[static_cast<std::size_t>(c) * rc + i];
        const float* in = &p.spec.inputs[static_cast<std::size_t>(c) * comps];
        double a = g, b = s;
        if (brdf && n_off >= 0 && nl_offset >= 0) {
          // f(L,V)/(N.L) = f(V,L)/(N.V): compare f(L,V) (N.V) with f(V,L) (N.L).
          double nl = 0, nv = 0;
          for (int j = 0; j < 3; ++j) nl += in[n_off + j] * in[nl_offset + j];
          const float* sw = &p.swapped.inputs[static_cast<std::size_t>(c) * comps];
          for (int j = 0; j < 3; ++j) nv += sw[n_off + j] * sw[nl_offset + j];
          a = g * nv;
          b = s * nl;
        }
        double d = std::fabs(a - b);
        if (!(d <= t.tol.abs || d <= t.tol.rel * std::max(std::fabs(a), std::fabs(b)))) {
          ok = false;
          ++r.property_failures;
        }
      }
      if (!ok) bad = true;
      if (worst.size() < 5 || rel > worst.back().rel || !ok) {
        worst.push_back({describe_inputs(fn, &p.spec.inputs[static_cast<std::size_t>(c) * comps]), g, w,
                         std::isfinite(rel) ? rel : 1e300});
        std::sort(worst.begin(), worst.end(), [](const Worst& a, const Worst& b) { return a.rel > b.rel; });
        if (worst.size() > 5) worst.pop_back();
      }
    }
    if (bad) failing.push_back(c);
  }
  r.cases = p.spec.cases;
  r.failures = static_cast<int>(failing.size());
  if (!rels.empty()) {
    auto p99 = rels.begin() + static_cast<std::ptrdiff_t>(
                   std::min(rels.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(rels.size()))));
    std::nth_element(rels.begin(), p99, rels.end());
    r.p99_rel = *p99;
    r.max_rel = *std::max_element(p99, rels.end());
    r.mean_rel = rel_sum / static_cast<double>(rels.size());
  }
  r.worst = worst;
  r.verdict = failing.empty() ? TestOutcome::Pass : TestOutcome::Fail;
  if (!failing.empty()) {
    r.message = fmt::format("{} of {} cases out of tolerance", failing.size(), r.cases);
    std::string csv = "# failing cases of " + t.name + " on " + p.target.name() + "; replay with shadekit eval\n" + eval_header(fn) + "\n";
    for (int c : failing) {
      const float* in = &p.spec.inputs[static_cast<std::size_t>(c) * comps];
      for (int j = 0; j < comps; ++j) csv += (j ? "," : "") + format_float(in[j]);
      csv += "\n";
    }
    std::string name = file_stem + "." + t.name + "." + p.target.name() + ".failed.csv";
    for (char& ch : name)
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-' && ch != '_') ch = '_';
    std::filesystem::path path = o.failures_dir / name;
    std::string err;
    if (write_file_atomic(path, csv, &err)) r.replay_file = display_path(std::filesystem::absolute(path));
  }
}

}  // namespace

std::vector<TestOutcome> run_function_test_file(const std::filesystem::path& path, const RunOptions& o) {
  auto start = std::chrono::steady_clock::now();
  TestFile f = load_test_file(path);
  std::vector<TestOutcome> results;
  std::vector<Diagnostic> diags;
  auto sigs = read_signatures(f.module, o.include_dirs, &diags);
  auto skip_all = [&](const std::string& why, TestOutcome::Verdict v) {
    for (const auto& t : f.tests) {
      TestOutcome r = TestOutcome::make(f.display, t.name, "", v, why);
      results.push_back(r);
    }
    return results;
  };
  if (has_errors(diags)) return skip_all(format_gcc(diags.front()), TestOutcome::Fail);
  auto find = [&](const std::string& n) -> const FunctionSig* {
    for (const auto& s : sigs)
      if (s.name == n) return &s;
    return nullptr;
  };
  // Plans grouped by context: one child process per context kind.
  std::map<std::string, std::vector<Plan>> by_ctx;
  std::map<std::string, std::vector<GpuJob>> jobs;
  std::vector<Plan*> all;
  std::vector<std::unique_ptr<Plan>> owned;
  for (const auto& t : f.tests) {
    const FunctionSig* fn = find(t.function);
    for (const auto& target : t.targets.empty() ? f.targets : t.targets) {
      auto p = std::make_unique<Plan>();
      p->test = &t;
      p->target = target;
      p->out = TestOutcome::make(f.display, t.name, target.name());
      if (!fn) {
        p->out.message = fmt::format("no function '{}' in {}", t.function, f.module);
        owned.push_back(std::move(p));
        continue;
      }
      EvalSpec& s = p->spec;
      s.module = f.module;
      s.fn = *fn;
      s.target = target;
      s.include_dirs = o.include_dirs;
      std::string err;
      if (!make_inputs(t, *fn, &s.inputs, &s.cases, &err)) {
        p->out.message = fmt::format("{}:{}: {}", f.display, t.line, err);
        owned.push_back(std::move(p));
        continue;
      }
      std::string key = gl::describe(context_for(target, o.backend, o.device));
      auto& js = jobs[key];
      std::vector<Diagnostic> d;
      p->job = js.size();
      bool ok = make_eval_jobs(s, &js, &d);
      bool recip = std::find_if(t.properties.begin(), t.properties.end(),
                                [](const std::string& x) { return x.rfind("reciprocity", 0) == 0; }) != t.properties.end();
      if (ok && recip) {
        p->swapped = s;
        p->has_swapped = swap_lv(*fn, &p->swapped.inputs);
        if (p->has_swapped) { p->swapped_job = js.size(); ok = make_eval_jobs(p->swapped, &js, &d); }
      }
      if (ok && t.oracle.rfind("glsl:", 0) == 0) {
        const FunctionSig* other = find(t.oracle.substr(5));
        if (!other) {
          p->out.message = fmt::format("oracle function '{}' not found in {}", t.oracle.substr(5), f.module);
          owned.push_back(std::move(p));
          continue;
        }
        p->oracle_spec = s;
        p->oracle_spec.fn = *other;
        p->has_oracle = true;
        p->oracle_job = js.size();
        ok = make_eval_jobs(p->oracle_spec, &js, &d);
      }
      if (!ok) p->out.message = d.empty() ? "cannot build the test shader" : format_gcc(d.front());
      p->out.target = target.name() + "|" + key;  // context key, stripped below
      owned.push_back(std::move(p));
    }
  }
  std::map<std::string, GpuRunResult> runs;
  for (auto& [key, js] : jobs) {
    GpuOptions go;
    bool found = false;
    for (auto& p : owned)
      if (!found && p->out.target.ends_with("|" + key)) {
        go.context = context_for(p->target, o.backend, o.device);
        found = true;
      }
    go.timeout_seconds = o.timeout_seconds;
    runs[key] = run_gpu_jobs(js, go);
  }
  std::string stem = std::filesystem::path(f.display).stem().string();
  for (auto& p : owned) {
    TestOutcome& r = p->out;
    auto bar = r.target.find('|');
    std::string key = bar == std::string::npos ? "" : r.target.substr(bar + 1);
    r.target = p->target.name();
    if (!r.message.empty() || key.empty()) {
      r.verdict = TestOutcome::Fail;
      results.push_back(r);
      continue;
    }
    const GpuRunResult& run = runs[key];
    if (!run.context_ok) {
      r.verdict = TestOutcome::Skip;
      r.message = "no GL context: " + run.context_error;
      results.push_back(r);
      continue;
    }
    const auto& js = jobs[key];
    std::vector<float> gpu, swapped, oracle_gpu;
    std::string err;
    if (!collect_eval_results(p->spec, js, p->job, &gpu, &err) ||
        (p->has_swapped && !collect_eval_results(p->swapped, js, p->swapped_job, &swapped, &err)) ||
        (p->has_oracle && !collect_eval_results(p->oracle_spec, js, p->oracle_job, &oracle_gpu, &err))) {
      r.verdict = TestOutcome::Fail;
      r.message = err;
      results.push_back(r);
      continue;
    }
    const FunctionSig& fn = p->spec.fn;
    const int rc = result_components(fn);
    std::vector<double> want;
    assign_huge(want, gpu.size(), 0.0);
    const FunctionTest& t = *p->test;
    if (t.oracle == "reference") {
      const ref::RefFunction* rf = ref::find_reference(fn.name);
      if (!rf) {
        r.message = fmt::format("no built-in reference for {}: use oracle = \"expected\" or \"glsl:...\"", fn.name);
        results.push_back(r);
        continue;
      }
      // Map the reference's parameters to ours by name.
      std::vector<int> offs;
      int total = 0;
      for (const auto& rp : rf->params) {
        int k = 0, found = -1;
        for (const auto& sp : fn.params) {
          if (sp.out) continue;
          if (sp.name == rp.name && sp.type.components == rp.components) found = k;
          k += sp.type.components;
        }
        if (found < 0) { err = fmt::format("the reference of {} has parameter '{}' that the GLSL function lacks", fn.name, rp.name); break; }
        offs.push_back(found);
        total += rp.components;
      }
      if (!err.empty() || rf->result_components != rc) {
        r.message = err.empty() ? "the reference and the GLSL function return different sizes" : err;
        results.push_back(r);
        continue;
      }
      const int comps = fn.input_components();
      std::vector<double> args(static_cast<std::size_t>(total));
      for (int c = 0; c < p->spec.cases; ++c) {
        std::size_t a = 0;
        for (std::size_t i = 0; i < rf->params.size(); ++i)
          for (int j = 0; j < rf->params[i].components; ++j)
            args[a++] = p->spec.inputs[static_cast<std::size_t>(c) * comps + offs[i] + j];
        rf->eval(args.data(), &want[static_cast<std::size_t>(c) * rc]);
      }
    } else if (t.oracle == "expected") {
      if (t.cases.empty()) { r.message = "oracle \"expected\" needs [[test.case]] tables with expected = ..."; results.push_back(r); continue; }
      for (int c = 0; c < p->spec.cases; ++c) {
        auto it = t.cases[static_cast<std::size_t>(c)].find("expected");
        if (it == t.cases[static_cast<std::size_t>(c)].end() || static_cast<int>(it->second.size()) != rc) {
          r.message = fmt::format("case {}: expected needs {} number(s)", c + 1, rc);
          break;
        }
        for (int i = 0; i < rc; ++i) want[static_cast<std::size_t>(c) * rc + i] = it->second[static_cast<std::size_t>(i)];
      }
      if (!r.message.empty()) { results.push_back(r); continue; }
    } else {
      for (std::size_t i = 0; i < want.size(); ++i) want[i] = oracle_gpu[i];
    }
    compare(*p, fn, gpu, want, p->has_swapped ? &swapped : nullptr, o, stem);
    results.push_back(r);
  }
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (auto& r : results) r.seconds = secs / std::max<std::size_t>(1, results.size());
  return results;
}

}  // namespace sk
