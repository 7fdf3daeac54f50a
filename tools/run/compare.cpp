#include "run/compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/huge_pages.h"
#include "common/source_file.h"
#include "run/csv_io.h"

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

std::string eval_header(const FunctionSig& fn) {
  std::string h;
  for (const auto& p : fn.params) {
    if (p.out) continue;
    for (int c = 0; c < p.type.components; ++c)
      h += (h.empty() ? "" : ",") + (p.type.components == 1 ? p.name : p.name + "." + "xyzw"[c]);
  }
  return h;
}

void write_replay(const Comparison& c, const std::vector<int>& failing, const std::filesystem::path& dir,
                  const std::string& file_stem, TestOutcome* r) {
  const FunctionSig& fn = c.spec->fn;
  const int comps = fn.input_components();
  std::string csv = "# failing cases of " + c.test->name + " on " + c.spec->target.name() +
                    "; replay with shadekit eval\n" + eval_header(fn) + "\n";
  for (int k : failing) {
    const float* in = &c.spec->inputs[static_cast<std::size_t>(k) * comps];
    for (int j = 0; j < comps; ++j) csv += (j ? "," : "") + format_float(in[j]);
    csv += "\n";
  }
  std::string name = file_stem + "." + c.test->name + "." + c.spec->target.name() + ".failed.csv";
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-' && ch != '_') ch = '_';
  std::filesystem::path path = dir / name;
  std::string err;
  if (write_file_atomic(path, csv, &err)) r->replay_file = display_path(std::filesystem::absolute(path));
}

}  // namespace

// Max and 99th percentile of v (reordered); both 0 when empty.
void max_p99(std::vector<double>& v, double* max, double* p99) {
  *max = *p99 = 0;
  if (v.empty()) return;
  auto at = v.begin() + static_cast<std::ptrdiff_t>(
                std::min(v.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(v.size()))));
  std::nth_element(v.begin(), at, v.end());
  *p99 = *at;
  *max = *std::max_element(at, v.end());
}

// Offset of the 3-component in-parameter `name`, or -1.
int vec3_offset(const FunctionSig& fn, const char* name) {
  int k = 0;
  for (const auto& p : fn.params) {
    if (p.out) continue;
    if (p.name == name && p.type.components == 3) return k;
    k += p.type.components;
  }
  return -1;
}

// The cosine of the angle between two float 3-vectors, in double.
double cosine(const float* a, const float* b) {
  double ab = 0, aa = 0, bb = 0;
  for (int j = 0; j < 3; ++j) {
    ab += static_cast<double>(a[j]) * b[j];
    aa += static_cast<double>(a[j]) * a[j];
    bb += static_cast<double>(b[j]) * b[j];
  }
  return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0;
}

double error_in_s(float g, double exact, double S) {
  if (std::isnan(g) || std::isnan(exact)) return INFINITY;
  if (static_cast<double>(g) == exact) return 0;
  if (!std::isfinite(exact) || std::isinf(g)) return std::isinf(S) && std::isfinite(exact) ? 0 : INFINITY;
  if (std::isinf(S)) return 0;
  return std::fabs(static_cast<double>(g) - exact) / S;
}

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

void compare(const Comparison& cmp, const std::filesystem::path& failures_dir, const std::string& file_stem,
             TestOutcome* out) {
  TestOutcome& r = *out;
  const FunctionTest& t = *cmp.test;
  const EvalSpec& spec = *cmp.spec;
  const FunctionSig& fn = spec.fn;
  const std::vector<float>& gpu = *cmp.gpu;
  const std::vector<double>& want = *cmp.want;
  const int rc = result_components(fn);
  const int comps = fn.input_components();
  const std::size_t values = static_cast<std::size_t>(spec.cases) * static_cast<std::size_t>(rc);
  std::vector<double> rels, es, wc_rels;
  reserve_huge(rels, values);
  if (cmp.exact) reserve_huge(es, values);
  std::vector<Worst> worst;
  std::vector<int> failing;
  auto has_prop = [&](const char* prop) { return std::find(t.properties.begin(), t.properties.end(), prop) != t.properties.end(); };
  // Looked up once: the loop below runs for every case.
  const bool non_negative = has_prop("non_negative"), finite = has_prop("finite");
  const bool bounded = has_prop("bounds") && t.bounds.has_value(), brdf = has_prop("reciprocity_brdf");
  const int n_off = vec3_offset(fn, "N"), l_off = vec3_offset(fn, "L"), v_off = vec3_offset(fn, "V");
  const bool wc_domain = n_off >= 0 && l_off >= 0;
  if (wc_domain) reserve_huge(wc_rels, values);
  double rel_sum = 0;
  std::vector<MetamorphicStats> meta(cmp.metamorphic.size());
  r.has_E = cmp.exact != nullptr;
  r.worst_E = Worst{};
  bool have_worst_e = false;
  for (int c = 0; c < spec.cases; ++c) {
    const float* in = &spec.inputs[static_cast<std::size_t>(c) * comps];
    bool bad = false;
    bool wc = wc_domain && cosine(in + n_off, in + l_off) >= 0.05 && (v_off < 0 || cosine(in + n_off, in + v_off) >= 0.05);
    for (int i = 0; i < rc; ++i) {
      const std::size_t at = static_cast<std::size_t>(c) * rc + i;
      float g = gpu[at];
      double w = want[at];
      if (std::isnan(g)) ++r.nan;
      if (std::isinf(g)) ++r.inf;
      if (g < 0) ++r.negative;
      double err = std::fabs(static_cast<double>(g) - w);
      double rel = w != 0 ? err / std::fabs(w) : (err == 0 ? 0 : INFINITY);
      double ulp = ulp_distance(g, static_cast<float>(w));
      if (std::isnan(w) || std::isnan(g) || std::isinf(g) != std::isinf(w)) { err = rel = ulp = INFINITY; }
      if (std::isinf(g) && std::isinf(w) && (g > 0) == (w > 0)) err = rel = ulp = 0;
      bool ok = err <= t.tol.abs || rel <= t.tol.rel || ulp <= t.tol.ulp;
      if (cmp.exact) {
        const double ex = cmp.exact->exact[at], S = cmp.exact->S[at];
        const double e = error_in_s(g, ex, S);
        es.push_back(e);
        if (t.tol.has_E && e <= t.tol.E) ok = true;
        if (!have_worst_e || e > r.worst_E.E) {
          r.worst_E = {describe_inputs(fn, in), g, ex, std::isfinite(rel) ? rel : 1e300, S, e};
          have_worst_e = true;
        }
      }
      // Relative statistics where the value is not ~0: above the absolute tolerance and above
      // 1e-30, far enough over FLT_MIN (1.2e-38) that float arithmetic keeps relative precision
      // (below it GLSL may flush intermediates; E judges those values).
      if (std::fabs(w) > std::max(t.tol.abs, 1e-30)) {
        rels.push_back(rel);
        rel_sum += std::isfinite(rel) ? rel : 0;
        if (wc) wc_rels.push_back(rel);
      }
      r.max_abs = std::max(r.max_abs, err);
      r.max_ulp = std::max(r.max_ulp, ulp);
      if (non_negative && g < 0) ok = false;
      if (finite && !std::isfinite(g)) ok = false;
      if (bounded && (g < t.bounds->first || g > t.bounds->second)) ok = false;
      if (cmp.swapped_gpu) {
        float s = (*cmp.swapped_gpu)[at];
        double a = g, b = s;
        if (brdf && n_off >= 0 && l_off >= 0) {
          // f(L,V)/(N.L) = f(V,L)/(N.V): compare f(L,V) (N.V) with f(V,L) (N.L).
          double nl = 0, nv = 0;
          for (int j = 0; j < 3; ++j) nl += in[n_off + j] * in[l_off + j];
          const float* sw = &cmp.swapped->inputs[static_cast<std::size_t>(c) * comps];
          for (int j = 0; j < 3; ++j) nv += sw[n_off + j] * sw[l_off + j];
          a = g * nv;
          b = s * nl;
        }
        double d = std::fabs(a - b);
        if (!(d <= t.tol.abs || d <= t.tol.rel * std::max(std::fabs(a), std::fabs(b)))) {
          ok = false;
          ++r.property_failures;
        }
      }
      for (std::size_t m = 0; cmp.exact && m < cmp.metamorphic.size(); ++m)
        if (judge_metamorphic(cmp.metamorphic[m], fn, in, c, i, rc, g, cmp.exact->exact[at], cmp.exact->S[at],
                              &meta[m]) > 1) {
          ok = false;
          ++r.property_failures;
        }
      if (!ok) bad = true;
      // The worst five: failing values first, then by relative error.
      if (worst.size() < 5 || !ok || (!worst.back().fails && rel > worst.back().rel)) {
        Worst x{describe_inputs(fn, in), g, w, std::isfinite(rel) ? rel : 1e300};
        if (cmp.exact) x.S = cmp.exact->S[at], x.E = es.back();
        x.fails = !ok;
        worst.push_back(std::move(x));
        std::stable_sort(worst.begin(), worst.end(), [](const Worst& a, const Worst& b) {
          return a.fails != b.fails ? a.fails : a.rel > b.rel;
        });
        if (worst.size() > 5) worst.pop_back();
      }
    }
    if (bad) failing.push_back(c);
  }
  r.cases = spec.cases;
  r.failures = static_cast<int>(failing.size());
  if (!rels.empty()) r.mean_rel = rel_sum / static_cast<double>(rels.size());
  max_p99(rels, &r.max_rel, &r.p99_rel);
  max_p99(es, &r.max_E, &r.p99_E);
  r.wc_cases = static_cast<int>(wc_rels.size());
  max_p99(wc_rels, &r.wc_max_rel, &r.wc_p99_rel);
  r.worst = worst;
  r.verdict = failing.empty() ? TestOutcome::Pass : TestOutcome::Fail;
  if (!failing.empty()) {
    r.message = fmt::format("{} of {} cases out of tolerance", failing.size(), r.cases);
    write_replay(cmp, failing, failures_dir, file_stem, &r);
  }
  // Every metamorphic property says its largest ratio to the bound, passing or not; a
  // failing one also names its worst case (x and Tx).
  for (std::size_t m = 0; m < meta.size(); ++m)
    r.message += (r.message.empty() ? "" : "\n    ") + describe_metamorphic(cmp.metamorphic[m], meta[m], fn, spec.inputs);
}

}  // namespace sk
