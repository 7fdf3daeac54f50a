#include "run/function_test.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>

#include "run/compare.h"
#include "run/function_eval.h"
#include "run/inputs.h"
#include "run/metamorphic.h"
#include "run/reference_eval.h"

namespace sk {

namespace {

// A metamorphic property's second batch (run/metamorphic.h): Tx, its jobs and GPU values.
struct MetaPlan {
  std::string property;
  EvalSpec spec;
  std::size_t job = 0;
  std::vector<float> gpu;
  const RefValues* ref = nullptr;
};

// One test on one target: what to run and what came back.
struct Plan {
  const FunctionTest* test;
  Target target;
  EvalSpec spec, swapped, oracle_spec;
  std::size_t job = 0, swapped_job = 0, oracle_job = 0;
  bool has_swapped = false, has_oracle = false;
  std::vector<MetaPlan> metas;
  TestOutcome out;
};

// want = the cases' `expected` values; false with *error when one is missing or the wrong size.
bool oracle_expected(const FunctionTest& t, int rc, int cases, std::vector<double>* want, std::string* error) {
  if (t.cases.empty()) {
    *error = "oracle \"expected\" needs [[test.case]] tables with expected = ...";
    return false;
  }
  want->assign(static_cast<std::size_t>(cases) * rc, 0.0);
  for (int c = 0; c < cases; ++c) {
    auto it = t.cases[static_cast<std::size_t>(c)].find("expected");
    if (it == t.cases[static_cast<std::size_t>(c)].end() || static_cast<int>(it->second.size()) != rc) {
      *error = fmt::format("case {}: expected needs {} number(s)", c + 1, rc);
      return false;
    }
    for (int i = 0; i < rc; ++i) (*want)[static_cast<std::size_t>(c) * rc + i] = it->second[static_cast<std::size_t>(i)];
  }
  return true;
}

}  // namespace

std::vector<TestOutcome> run_function_test_file(const std::filesystem::path& path, const RunOptions& options) {
  auto start = std::chrono::steady_clock::now();
  // The test file's own folder after the -I folders: a test may include a wrapper module kept
  // beside it (tests/functions/sk_test/), never shadowing a package module.
  RunOptions o = options;
  o.include_dirs.push_back(std::filesystem::absolute(path).parent_path());
  TestFile f = load_test_file(path);
  if (o.max_cases > 0)  // random sweeps only: a grid keeps its size (inputs.cpp)
    for (auto& t : f.tests) t.count = std::min(t.count, o.max_cases);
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
    for (const auto& target : !o.targets.empty() ? o.targets : t.targets.empty() ? f.targets : t.targets) {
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
      // Metamorphic properties: Tx as a further batch of the same draw, like the swap above.
      std::string meta_error;
      for (const auto& prop : t.properties) {
        if (!ok || !is_metamorphic(prop)) continue;
        MetaPlan m;
        m.property = prop;
        m.spec = s;
        if (!metamorphic_transform(prop, *fn, t.seed, s.inputs, s.cases, &m.spec.inputs, &err)) {
          meta_error = fmt::format("{}:{}: property {}: {}", f.display, t.line, prop, err);
          break;
        }
        m.job = js.size();
        ok = make_eval_jobs(m.spec, &js, &d);
        p->metas.push_back(std::move(m));
      }
      if (!meta_error.empty()) {
        p->out.message = meta_error;
        owned.push_back(std::move(p));
        continue;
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
  // Reference values and S, computed once per reference and inputs: every target of a test
  // has the same inputs, and so has a fast variant's test beside the exact one's (same seed).
  struct Cached {
    std::string ref;
    std::vector<int> offsets;                    // where its parameters are in a case
    const std::vector<float>* inputs = nullptr;  // a plan's, alive until the end
    std::unique_ptr<RefValues> values;
  };
  std::vector<Cached> ref_cache;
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
      r.message = fmt::format("no GL context for target {} (#version {}): {}", p->target.name(),
                              p->target.version_line().substr(9), run.context_error);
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
    bool meta_ok = true;
    for (auto& m : p->metas) meta_ok = meta_ok && collect_eval_results(m.spec, js, m.job, &m.gpu, &err);
    if (!meta_ok) {
      r.verdict = TestOutcome::Fail;
      r.message = err;
      results.push_back(r);
      continue;
    }
    const FunctionSig& fn = p->spec.fn;
    const FunctionTest& t = *p->test;
    // The double reference: the oracle itself, or (glsl:NAME) NAME's, for E.
    const RefValues* exact = nullptr;
    std::string ref_error;
    RefBinding binding;
    // The reference and S on one set of inputs, from the cache or computed once.
    auto reference_on = [&](const std::vector<float>& inputs) -> const RefValues* {
      for (const auto& e : ref_cache)
        if (e.ref == binding.rf->glsl_name && e.offsets == binding.offsets && *e.inputs == inputs)
          return e.values.get();
      ref_cache.push_back({binding.rf->glsl_name, binding.offsets, &inputs, std::make_unique<RefValues>()});
      eval_reference(binding, fn, inputs, p->spec.cases, true, ref_cache.back().values.get());
      return ref_cache.back().values.get();
    };
    if (t.oracle != "expected" && bind_reference(t.oracle == "reference" ? fn.name : t.oracle.substr(5), fn,
                                                 &binding, &ref_error)) {
      exact = reference_on(p->spec.inputs);
      for (auto& m : p->metas) m.ref = reference_on(m.spec.inputs);  // S(Tx) for the bound
    }
    std::vector<double> want;
    const std::vector<double>* wanted = &want;
    if (t.oracle == "reference") {
      if (!exact) {
        r.message = ref_error;
        results.push_back(r);
        continue;
      }
      wanted = &exact->exact;
    } else if (t.oracle == "expected") {
      if (!oracle_expected(t, result_components(fn), p->spec.cases, &want, &r.message)) {
        results.push_back(r);
        continue;
      }
    } else {
      want.assign(oracle_gpu.begin(), oracle_gpu.end());
    }
    if (t.tol.has_E && !exact) {
      r.message = t.oracle == "expected" ? "tolerance E needs a double reference; oracle \"expected\" has none"
                                         : "tolerance E needs a double reference: " + ref_error;
      results.push_back(r);
      continue;
    }
    if (!p->metas.empty() && !exact) {
      r.message = fmt::format("property {} needs a double reference for S: {}", p->metas.front().property,
                              t.oracle == "expected" ? "oracle \"expected\" has none" : ref_error);
      results.push_back(r);
      continue;
    }
    Comparison c;
    c.test = &t;
    for (const auto& m : p->metas) c.metamorphic.push_back({m.property, &m.spec.inputs, &m.gpu, m.ref});
    c.spec = &p->spec;
    c.gpu = &gpu;
    c.want = wanted;
    if (p->has_swapped) {
      c.swapped = &p->swapped;
      c.swapped_gpu = &swapped;
    }
    c.exact = exact;
    compare(c, o.failures_dir, stem, &r);
    results.push_back(r);
  }
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (auto& r : results) r.seconds = secs / std::max<std::size_t>(1, results.size());
  return results;
}

}  // namespace sk
