#include "albedo/albedo.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "albedo/quadrature.h"
#include "albedo/shader.h"
#include "generate/variant.h"

namespace sk::albedo {
namespace fs = std::filesystem;

namespace {

constexpr int kMaxRowWidth = 1024;   // cases per framebuffer row (at least)
constexpr double kUnitRoundoff = 5.9604644775390625e-8;  // 2^-24, float

bool generate(const Request& r, Stage stage, const std::string& text, std::string* out,
              std::vector<Diagnostic>* diags) {
  SourceFile f;
  f.path = fs::current_path() / fmt::format("<albedo {}>.{}", r.fn.name, stage_extension(stage));
  f.display = fmt::format("<albedo shader for {} on {}>", r.fn.name, r.target.name());
  f.text = text;
  VariantRequest rq;
  rq.stage = stage;
  rq.target = r.target;
  rq.include_dirs = r.include_dirs;
  rq.defines = r.defines;
  rq.source_text = &f;
  Variant v = generate_variant(rq);
  diags->insert(diags->end(), v.diags.begin(), v.diags.end());
  if (!v.ok()) return false;
  *out = v.text_plain;
  return true;
}

// The node table of one rule: row 0 the azimuthal nodes (cos phi, sin phi, w_phi), row 1 the
// inner radial nodes (x, wx), row 2 the outer ones (u, wu); rounded to float once.
std::vector<float> node_texture(const Rule& rule, int width, int height) {
  std::vector<float> t(static_cast<std::size_t>(width) * height * 4, 0.0f);
  auto put = [&](int x, int y, int c, double v) {
    t[(static_cast<std::size_t>(y) * width + x) * 4 + c] = static_cast<float>(v);
  };
  for (int j = 0; j < rule.n_phi; ++j) {
    const auto k = static_cast<std::size_t>(j);
    put(j, 0, 0, rule.cos_phi[k]);
    put(j, 0, 1, rule.sin_phi[k]);
    put(j, 0, 2, rule.w_phi[k]);
  }
  for (std::size_t i = 0; i < rule.x.size(); ++i) {
    put(static_cast<int>(i), 1, 0, rule.x[i]);
    put(static_cast<int>(i), 1, 1, rule.wx[i]);
  }
  for (std::size_t i = 0; i < rule.u.size(); ++i) {
    put(static_cast<int>(i), 2, 0, rule.u[i]);
    put(static_cast<int>(i), 2, 1, rule.wu[i]);
  }
  return t;
}

struct Layout {
  int width = 1, height = 1, cases = 0, case_textures = 1;
  int chunks = 1, per_chunk = 1, pixels = 0;
};

Layout layout_for(const Request& r, const Rule& rule) {
  Layout l;
  l.cases = case_count(r);
  l.case_textures = (2 + static_cast<int>(r.param_names.size()) + 3) / 4;
  l.per_chunk = nodes_per_chunk(rule.n_t, static_cast<int>(rule.u.size()), rule.n_phi);
  l.chunks = (rule.n_phi + l.per_chunk - 1) / l.per_chunk;
  l.pixels = l.cases * l.chunks;
  l.width = std::max({rule.n_phi, rule.n_t, std::min(std::max(l.pixels, 1), kMaxRowWidth)});
  l.height = std::max(3, (l.pixels + l.width - 1) / l.width);
  return l;
}

}  // namespace

bool accumulates_in_double(const Target& t) { return !t.es && t.version >= 400; }

bool check_signature(Request* req, std::string* error) {
  return check_nlv_signature(req->fn, "albedo", &req->param_names, error);
}

std::vector<std::vector<double>> combinations(const Request& req) { return value_combinations(req.param_values); }

bool make_jobs(const Request& r, std::vector<GpuJob>* jobs, std::vector<Diagnostic>* diags) {
  const auto combos = combinations(r);
  std::vector<std::vector<double>> values;  // per case: cos theta_v, sin theta_v, parameters
  for (const auto& combo : combos)
    for (double tv : r.theta_v) {
      values.push_back({std::cos(tv * ref::kPi / 180.0), std::sin(tv * ref::kPi / 180.0)});
      values.back().insert(values.back().end(), combo.begin(), combo.end());
    }
  std::string vert;
  if (!generate(r, Stage::Vertex, vertex_source(), &vert, diags)) return false;
  const char* names[] = {"guard", "coarse", "fine"};
  for (int level = 0; level < 3; ++level) {
    const Rule rule = level == 0 ? guard_rule(r.nodes) : level == 1 ? coarse_rule(r.nodes) : fine_rule(r.nodes);
    const Layout l = layout_for(r, rule);
    const std::size_t texels = static_cast<std::size_t>(l.width) * l.height * 4;
    GpuJob j;
    j.inputs.assign(static_cast<std::size_t>(l.case_textures), std::vector<float>(texels, 0.0f));
    for (std::size_t c = 0; c < values.size(); ++c)
      for (std::size_t k = 0; k < values[c].size(); ++k)
        j.inputs[k / 4][c * 4 + k % 4] = static_cast<float>(values[c][k]);
    j.inputs.push_back(node_texture(rule, l.width, l.height));
    ShaderSpec s;
    s.module = r.module;
    s.fn = &r.fn;
    s.target = r.target;
    s.width = l.width;
    s.pixels = l.pixels;
    s.chunks = l.chunks;
    s.per_chunk = l.per_chunk;
    s.case_textures = l.case_textures;
    s.n_phi = rule.n_phi;
    s.n_t = rule.n_t;
    s.n_u = static_cast<int>(rule.u.size());
    s.double_sum = accumulates_in_double(r.target);
    j.name = fmt::format("albedo of {} on {} ({} rule, {} x {} nodes)", r.fn.name, r.target.name(),
                         names[level], rule.n_t, rule.n_phi);
    j.vertex = vert;
    if (!generate(r, Stage::Fragment, fragment_source(s), &j.fragment, diags)) return false;
    j.width = l.width;
    j.height = l.height;
    jobs->push_back(std::move(j));
  }
  return true;
}

bool collect(const Request& r, const std::vector<GpuJob>& jobs, std::vector<CaseResult>* out,
             std::string* error) {
  for (const auto& j : jobs)
    if (!j.ok) {
      *error = j.error;
      return false;
    }
  const Rule rules[3] = {guard_rule(r.nodes), coarse_rule(r.nodes), fine_rule(r.nodes)};
  const int cases = case_count(r);
  // Per level and case: the sum over its pixels, sum |terms|, the nodes evaluated, and the
  // nodes it must have evaluated: every inner radial node, and the outer ones where the
  // shader's test sin(theta_v) cos(phi) > 0 holds (as floats, as the GPU saw them).
  std::vector<double> sum[3], sum_abs[3];
  for (int level = 0; level < 3; ++level) {
    const Rule& rule = rules[level];
    const Layout l = layout_for(r, rule);
    const GpuJob& j = jobs[static_cast<std::size_t>(level)];
    sum[level].assign(static_cast<std::size_t>(cases), 0.0);
    sum_abs[level] = sum[level];
    std::vector<double> count = sum[level];
    for (int p = 0; p < l.pixels; ++p) {
      const float* o = &j.output[static_cast<std::size_t>(p) * 4];
      const auto c = static_cast<std::size_t>(p / l.chunks);
      sum[level][c] += static_cast<double>(o[0]) + static_cast<double>(o[1]);
      sum_abs[level][c] += o[2];
      count[c] += o[3];
    }
    for (int c = 0; c < cases; ++c) {
      const double tv = r.theta_v[static_cast<std::size_t>(c) % r.theta_v.size()];
      const bool sv_pos = static_cast<float>(std::sin(tv * ref::kPi / 180.0)) > 0.0f;
      double n = 0;
      for (double cp : rule.cos_phi)
        n += rule.n_t + (sv_pos && static_cast<float>(cp) > 0.0f ? static_cast<double>(rule.u.size()) : 0.0);
      if (count[static_cast<std::size_t>(c)] != n) {
        *error = fmt::format("{}: case {}: the GPU evaluated {} of {} nodes (a loop cut short by the driver?)",
                             j.name, c, count[static_cast<std::size_t>(c)], n);
        return false;
      }
    }
  }
  // Float rounding: each term is a product of about six rounded factors (the node weights as
  // floats, the half-angle sine and cosine, the products), and the function's own constants
  // (pi, its normalization) are rounded the same way in every term: a systematic relative
  // error of a few units in the last place; 16 u bounds it (docs/albedo.md, the measured check).
  // Without double accumulation the float sum (a row of n_t + n_u terms, then a pixel of
  // per-chunk rows) adds its worst case, (n_t + n_u + per-chunk) u.
  double k = 16.0;
  const Rule& fine = rules[2];
  const int n_u = static_cast<int>(fine.u.size());
  if (!accumulates_in_double(r.target)) k += fine.n_t + n_u + nodes_per_chunk(fine.n_t, n_u, fine.n_phi);
  out->assign(static_cast<std::size_t>(cases), CaseResult{});
  for (std::size_t c = 0; c < static_cast<std::size_t>(cases); ++c) {
    CaseResult& cr = (*out)[c];
    cr.guard = sum[0][c];
    cr.coarse = sum[1][c];
    cr.albedo = sum[2][c];
    cr.nonfinite = !std::isfinite(cr.albedo) || !std::isfinite(cr.coarse) || !std::isfinite(cr.guard);
    cr.quadrature = error_estimate(cr.guard, cr.coarse, cr.albedo);
    cr.rounding = k * kUnitRoundoff * sum_abs[2][c];
    cr.negative = sum_abs[2][c] - cr.albedo > cr.rounding;  // beyond the rounding of the two sums
    cr.error = cr.quadrature + cr.rounding;
    if (cr.nonfinite) cr.albedo = cr.error = std::nan("");
  }
  return true;
}

}  // namespace sk::albedo
