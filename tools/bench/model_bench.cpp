#include "bench/model_bench.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "generate/variant.h"
#include "reference/registry.h"
#include "run/function_eval.h"
#include "run/gpu_batch.h"
#include "run/inputs.h"

namespace sk {
namespace fs = std::filesystem;

namespace {

const char* kVertex = "void main() { gl_Position = vec4(SK_VERTEX.xy, 0.0, 1.0); }\n";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool defines_function(const std::string& text, const std::string& name) {
  for (std::size_t at = text.find(name + "("); at != std::string::npos; at = text.find(name + "(", at + 1)) {
    std::size_t b = text.rfind('\n', at);
    std::string line = text.substr(b == std::string::npos ? 0 : b + 1, at - (b == std::string::npos ? 0 : b + 1));
    if (line.find("float ") == 0 || line.find("vec3 ") == 0) return true;
  }
  return false;
}

}  // namespace

bool generate_stage(const std::string& display, Stage stage, const std::string& text, const Target& t,
                    const std::vector<fs::path>& include_dirs, const Defines& defines, std::string* out,
                    std::vector<Diagnostic>* diags, const fs::path& source) {
  SourceFile f;
  f.path = source.empty() ? fs::current_path() / fmt::format("<bench {}>.{}", display, stage_extension(stage)) : source;
  f.display = fmt::format("<bench shader {} on {}>", display, t.name());
  f.text = text;
  VariantRequest rq;
  rq.stage = stage;
  rq.target = t;
  rq.include_dirs = include_dirs;
  rq.defines = defines;
  rq.source_text = &f;
  Variant v = generate_variant(rq);
  diags->insert(diags->end(), v.diags.begin(), v.diags.end());
  if (!v.ok()) return false;
  *out = v.text_plain;
  return true;
}

const std::vector<std::pair<std::string, std::string>>& variant_oracles() {
  static const std::vector<std::pair<std::string, std::string>> t = {
      {"sk_schlick_pow", "sk_schlick"},
      // (sk_ward_fast and sk_oren_nayar_fast are retired: their exact forms themselves)
  };
  return t;
}

bool selected(const BenchImpl& impl, const std::vector<std::string>& only) {
  if (only.empty()) return true;
  for (const auto& s : only)
    if (s == impl.label || s == impl.fn.name || s == impl.family) return true;
  return false;
}

bool load_impl_tests(const fs::path& test_file, const std::string& function, BenchImpl* impl, std::string* error) {
  TestFile tf;
  try {
    tf = load_test_file(test_file);
  } catch (const std::exception& e) {
    *error = fmt::format("{}: {}", test_file.string(), e.what());
    return false;
  }
  bool have_regular = false, have_hard = false;
  for (const auto& t : tf.tests) {
    if (t.function != function || !t.cases.empty() || t.oracle == "expected") continue;
    bool hard = !t.hard_cases.empty() || t.name.find("hard") != std::string::npos;
    if (hard && !have_hard) {
      impl->hard = t;
      have_hard = true;
    } else if (!hard && !have_regular && t.count > 0) {
      impl->regular = t;
      // as the test's own report (run/compare.cpp): above its abs tolerance and 1e-30
      impl->abs_floor = std::max(t.tol.abs, 1e-30);
      have_regular = true;
    }
  }
  if (!have_regular) {
    *error = fmt::format("{}: no regular-domain test of {}", test_file.string(), function);
    return false;
  }
  if (!have_hard) impl->hard = impl->regular;  // no hard set: the regular one, counted
  return true;
}

std::vector<BenchImpl> discover_shadekit(const ModelBenchOptions& o, std::vector<Diagnostic>* diags) {
  std::vector<BenchImpl> out;
  std::vector<fs::path> modules;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(o.module_dir, ec))
    if (e.path().extension() == ".glsl") modules.push_back(e.path());
  std::sort(modules.begin(), modules.end());
  std::map<std::string, std::string> variants(variant_oracles().begin(), variant_oracles().end());
  std::set<std::string> seen;
  for (const auto& m : modules) {
    std::string include = "shadekit/" + m.filename().string();
    std::string text = read_text(m);
    std::vector<FunctionSig> sigs = read_signatures(include, o.include_dirs, diags);
    for (const auto& fn : sigs) {
      if (seen.count(fn.name) || !fn.supported || fn.void_result || fn.result.components != 1) continue;
      if (!defines_function(text, fn.name)) continue;
      bool variant = variants.count(fn.name) > 0;
      const ref::RefFunction* r = ref::find_reference(variant ? variants[fn.name] : fn.name);
      if (!r || r->result_components != 1) continue;
      seen.insert(fn.name);
      BenchImpl b;
      b.family = "shadekit";
      b.label = fn.name;
      b.module = include;
      b.fn = fn;
      b.oracle = variant ? "reference of " + variants[fn.name] : "reference";
      b.ref = r->eval;
      b.pole = r->backscatter_horizon_pole;
      // The module's test file, else the function's own (sk_phong_normalized: phong_normalized.toml).
      std::string err;
      fs::path tf = o.tests_dir / (m.stem().string() + ".toml");
      const fs::path own = o.tests_dir / (fn.name.substr(fn.name.rfind("sk_", 0) == 0 ? 3 : 0) + ".toml");
      bool loaded = load_impl_tests(tf, fn.name, &b, &err);
      if (!loaded && fs::exists(own)) loaded = load_impl_tests(tf = own, fn.name, &b, &err);
      if (!loaded) {
        diags->push_back({tf.string(), 0, 0, Severity::Warning, err, "bench"});
        continue;
      }
      out.push_back(std::move(b));
    }
  }
  // Lambert first: it is the baseline of every ratio.
  std::stable_sort(out.begin(), out.end(), [](const BenchImpl& a, const BenchImpl& b) {
    return (a.fn.name == "sk_lambert") > (b.fn.name == "sk_lambert");
  });
  return out;
}

std::string timing_fragment_source(const std::string& module, const FunctionSig& fn, int k, bool empty) {
  int comps = fn.input_components();
  int textures = std::max(1, (comps + 3) / 4);
  std::string s = fmt::format("#include \"{}\"\n", module);
  s += "#if defined(GL_ES) && __VERSION__ >= 300\n#define SK_BENCH_SAMPLER highp sampler2D\n#else\n"
       "#define SK_BENCH_SAMPLER sampler2D\n#endif\n";
  for (int i = 0; i < textures; ++i) s += fmt::format("uniform SK_BENCH_SAMPLER sk_in{};\n", i);
  s += "uniform vec2 sk_in_size;\nuniform float sk_perturb;  // 1e-7: inputs differ per evaluation\n";
  s += "void main() {\n";
  s += "#if (defined(GL_ES) && __VERSION__ >= 300) || (!defined(GL_ES) && __VERSION__ >= 130)\n";
  for (int i = 0; i < textures; ++i) s += fmt::format("  vec4 t{0} = texelFetch(sk_in{0}, ivec2(gl_FragCoord.xy), 0);\n", i);
  s += "#else\n";
  for (int i = 0; i < textures; ++i)
    s += fmt::format("  vec4 t{0} = texture2D(sk_in{0}, (floor(gl_FragCoord.xy) + 0.5) / sk_in_size);\n", i);
  s += "#endif\n  float acc = 0.0;\n";
  s += fmt::format("  for (int k = 0; k < {}; ++k) {{\n    float e = sk_perturb * float(k);\n", k);
  int c = 0;
  std::vector<std::string> args, sums;
  for (const auto& p : fn.params) {
    if (p.out) {
      s += fmt::format("    {} a_{};\n", p.type.glsl(), p.name);
      args.push_back("a_" + p.name);
      continue;
    }
    std::string comps_s;
    for (int i = 0; i < p.type.components; ++i, ++c)
      comps_s += fmt::format("{}t{}.{}", i ? ", " : "", c / 4, "xyzw"[c % 4]);
    s += fmt::format("    {0} a_{1} = {0}({2}) + e;\n", p.type.glsl(), p.name, comps_s);
    args.push_back("a_" + p.name);
    for (int i = 0; i < p.type.components; ++i)
      sums.push_back(p.type.components == 1 ? "a_" + p.name : fmt::format("a_{}.{}", p.name, "xyzw"[i]));
  }
  if (empty) {
    std::string sum;
    for (const auto& x : sums) sum += (sum.empty() ? "" : " + ") + x;
    s += "    acc += " + (sum.empty() ? std::string("e") : sum) + ";\n";
  } else {
    std::string call = fn.name + "(";
    for (std::size_t i = 0; i < args.size(); ++i) call += (i ? ", " : "") + args[i];
    s += "    acc += " + call + ");\n";
  }
  s += "  }\n  SK_FRAG_COLOR = vec4(acc, 0.0, 0.0, 1.0);\n}\n";
  return s;
}

bool make_impl_inputs(const BenchImpl& impl, bool hard, int cases, std::vector<float>* inputs, int* n,
                      std::string* error) {
  FunctionTest t = hard ? impl.hard : impl.regular;
  if (!hard) t.count = cases;
  return make_inputs(t, impl.fn, inputs, n, error);
}

bool make_timing_draw(const BenchImpl& impl, const Target& t, const ModelBenchOptions& o, bool empty,
                      const std::vector<float>& inputs, TimedDraw* d, std::vector<Diagnostic>* diags) {
  d->name = fmt::format("{}{} on {}", impl.label, empty ? " (empty)" : "", t.name());
  if (!generate_stage(impl.label, Stage::Vertex, kVertex, t, o.include_dirs, o.defines, &d->vertex, diags)) return false;
  if (!generate_stage(impl.label, Stage::Fragment, timing_fragment_source(impl.module, impl.fn, o.evals, empty), t,
                      o.include_dirs, o.defines, &d->fragment, diags))
    return false;
  d->width = d->height = o.size;
  const int comps = impl.fn.input_components();
  const int textures = std::max(1, (comps + 3) / 4);
  const std::size_t px = static_cast<std::size_t>(o.size) * static_cast<std::size_t>(o.size);
  d->inputs.assign(static_cast<std::size_t>(textures), std::vector<float>(px * 4, 0.0f));
  for (std::size_t c = 0; c < px && (c + 1) * static_cast<std::size_t>(comps) <= inputs.size(); ++c)
    for (int k = 0; k < comps; ++k)
      d->inputs[static_cast<std::size_t>(k / 4)][c * 4 + static_cast<std::size_t>(k % 4)] =
          inputs[c * static_cast<std::size_t>(comps) + static_cast<std::size_t>(k)];
  d->uniforms_f = {{"sk_perturb", 1e-7f}};
  return true;
}

ModelBenchRun run_model_bench(const std::vector<BenchImpl>& impls, const ModelBenchOptions& o) {
  ModelBenchRun run;
  const int px = o.size * o.size;
  struct References {
    bool ok = false;
    RefValues regular, hard, ours;  // ours: exact values only
  };
  std::map<const BenchImpl*, References> refs;
  for (const Target& t : o.targets) {
    struct Pending {
      const BenchImpl* impl;
      std::vector<float> in, hard_in;
      int n = 0, hard_n = 0;
      std::size_t job = 0, hard_job = 0, draw = 0, empty_draw = 0;
      ImplResult r;
    };
    std::vector<Pending> ps;
    std::vector<GpuJob> jobs;
    std::vector<TimedDraw> draws;
    std::map<std::string, std::size_t> empties;  // empty fragment text -> draw index
    for (const BenchImpl& impl : impls) {
      Pending p;
      p.impl = &impl;
      p.r.impl = &impl;
      p.r.target = t;
      std::string err;
      if (!make_impl_inputs(impl, false, px, &p.in, &p.n, &err) ||
          !make_impl_inputs(impl, true, 0, &p.hard_in, &p.hard_n, &err)) {
        p.r.error = err;
        ps.push_back(std::move(p));
        continue;
      }
      EvalSpec es{impl.module, impl.fn, t, o.include_dirs, o.defines, p.in, p.n};
      EvalSpec hs{impl.module, impl.fn, t, o.include_dirs, o.defines, p.hard_in, p.hard_n};
      TimedDraw fd, ed;
      p.job = jobs.size();
      bool ok = make_eval_jobs(es, &jobs, &run.diags);
      p.hard_job = jobs.size();
      ok = ok && make_eval_jobs(hs, &jobs, &run.diags);
      ok = ok && make_timing_draw(impl, t, o, false, p.in, &fd, &run.diags) &&
           make_timing_draw(impl, t, o, true, p.in, &ed, &run.diags);
      if (!ok) {
        p.r.error = "shader generation failed (see diagnostics)";
        ps.push_back(std::move(p));
        continue;
      }
      p.draw = draws.size();
      draws.push_back(std::move(fd));
      auto it = empties.find(ed.fragment);
      if (it == empties.end()) {
        it = empties.emplace(ed.fragment, draws.size()).first;
        draws.push_back(std::move(ed));
      }
      p.empty_draw = it->second;
      p.r.ok = true;
      ps.push_back(std::move(p));
    }
    GpuOptions go;
    go.context = context_for(t, o.backend, o.device);
    go.timeout_seconds = o.timeout_seconds;
    GpuRunResult gr = run_gpu_jobs(jobs, go);
    TimingOptions to;
    to.context = go.context;
    to.warmup = o.warmup;
    to.frames = o.frames;
    to.clock = o.clock;
    to.timeout_seconds = o.timeout_seconds;
    TimingRun tr = run_timed_draws(draws, to);
    if (!gr.context_ok || !tr.context_ok) {
      run.context_error = fmt::format("{}: {}", t.name(), gr.context_ok ? tr.context_error : gr.context_error);
      for (auto& p : ps) {
        p.r.ok = false;
        p.r.error = run.context_error;
        run.rows.push_back(std::move(p.r));
      }
      continue;
    }
    if (run.renderer.empty()) {
      run.renderer = tr.renderer;
      run.gl_version = tr.version;
    }
    run.clock = tr.used_queries ? "GL_TIME_ELAPSED queries" : "glFinish + steady wall clock";
    double lambert = 0;
    std::size_t first_row = run.rows.size();
    for (auto& p : ps) {
      if (p.r.ok) {
        std::vector<float> out, hout;
        std::string err;
        EvalSpec es{p.impl->module, p.impl->fn, t, {}, {}, {}, p.n};
        EvalSpec hs{p.impl->module, p.impl->fn, t, {}, {}, {}, p.hard_n};
        const TimedDraw& fd = draws[p.draw];
        const TimedDraw& ed = draws[p.empty_draw];
        if (!collect_eval_results(es, jobs, p.job, &out, &err) || !collect_eval_results(hs, jobs, p.hard_job, &hout, &err)) {
          p.r.ok = false;
          p.r.error = err;
        } else if (!fd.ok || !ed.ok) {
          p.r.ok = false;
          p.r.error = fd.ok ? ed.error : fd.error;
        } else {
          // The reference and S do not depend on the target: computed for the first, kept.
          auto& cached = refs[p.impl];
          if (!cached.ok) {
            cached.regular = bench_reference(p.impl->fn, p.impl->ref, p.impl->pole, p.in, p.n);
            cached.hard = bench_reference(p.impl->fn, p.impl->ref, p.impl->pole, p.hard_in, p.hard_n);
            if (p.impl->ours) cached.ours = bench_reference(p.impl->fn, p.impl->ours, false, p.in, p.n, false);
            cached.ok = true;
          }
          p.r.err = error_stats(p.impl->fn, p.in, p.n, out, cached.regular, true, p.impl->abs_floor);
          if (p.impl->ours) p.r.err_ours = error_stats(p.impl->fn, p.in, p.n, out, cached.ours, false, p.impl->abs_floor);
          p.r.hard = error_stats(p.impl->fn, p.hard_in, p.hard_n, hout, cached.hard, true, p.impl->abs_floor);
          double empty_med = spread_of(ed.frame_ns).median;
          std::vector<double> net, gross, emp;
          for (double ns : fd.frame_ns) {
            net.push_back((ns - empty_med) / (static_cast<double>(o.evals) * px));
            gross.push_back(ns / px);
          }
          for (double ns : ed.frame_ns) emp.push_back(ns / px);
          p.r.net_ns = spread_of(net);
          p.r.gross_ns = spread_of(gross);
          p.r.empty_ns = spread_of(emp);
          if (p.impl->family == "shadekit" && p.impl->fn.name == "sk_lambert") lambert = p.r.gross_ns.median;
        }
      }
      run.rows.push_back(std::move(p.r));
    }
    for (std::size_t i = first_row; i < run.rows.size(); ++i)
      if (run.rows[i].ok && lambert > 0) run.rows[i].ratio = run.rows[i].gross_ns.median / lambert;
  }
  return run;
}

}  // namespace sk
