// bench*: the SVG writer, peer adapters (when the peer cache exists), timing on a tiny size,
// the uber/specialized comparison. No timing thresholds.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>

#include "bench/bench_report.h"
#include "bench/model_bench.h"
#include "bench/naive_twins.h"
#include "bench/peers.h"
#include "bench/svg_panels.h"
#include "bench/svg_plot.h"
#include "bench/uber_bench.h"

namespace sk {
namespace {
namespace fs = std::filesystem;

const fs::path kSrc = SHADEKIT_SOURCE_DIR;

ModelBenchOptions tiny() {
  ModelBenchOptions o;
  o.targets = {*parse_target("450")};
  o.size = 16;
  o.frames = 2;
  o.warmup = 1;
  o.evals = 2;
  o.include_dirs = {kSrc / "glsl"};
  o.tests_dir = kSrc / "tests" / "functions";
  o.module_dir = kSrc / "glsl" / "shadekit";
  o.timeout_seconds = 60;
  return o;
}

// Minimal XML well-formedness: every tag closes in order.
bool well_formed(const std::string& s, std::string* why) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  while ((i = s.find('<', i)) != std::string::npos) {
    std::size_t j = s.find('>', i);
    if (j == std::string::npos) return *why = "unterminated tag", false;
    std::string tag = s.substr(i + 1, j - i - 1);
    i = j + 1;
    if (tag.empty()) return *why = "empty tag", false;
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name) return *why = "mismatched </" + name + ">", false;
      stack.pop_back();
      continue;
    }
    if (tag.back() == '/') continue;
    stack.push_back(tag.substr(0, tag.find_first_of(" \t\n")));
  }
  if (!stack.empty()) return *why = "unclosed <" + stack.back() + ">", false;
  return true;
}

TEST(bench_svg, one_point_per_row_and_well_formed) {
  std::vector<PlotPoint> pts = {{"sk_lambert", 0.5, 1e-6, "shadekit"}, {"a <b> & \"c\"", 3.0, 0.0, "lygia"},
                                {"inf error", 2.0, INFINITY, "stackgl"}, {"sk_ward", 12.0, 3e-3, "shadekit"}};
  std::string svg = svg_scatter(pts, PlotSpec{"t", "x", "y"});
  std::string why;
  EXPECT_TRUE(well_formed(svg, &why)) << why;
  std::regex point("<circle class=\"point\"");
  auto n = std::distance(std::sregex_iterator(svg.begin(), svg.end(), point), std::sregex_iterator());
  EXPECT_EQ(n, static_cast<long>(pts.size()));
  EXPECT_NE(svg.find("a &lt;b&gt; &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(bench_panels, labels_never_overlap_each_other_or_the_points) {
  // Ten points at nearly the same place (as a model's implementations often are) and two off scale.
  Panel a{"Ward", {}}, b{"Phong", {{"p", 1.0, 1e-4, "shadekit"}, {"q", 1.0, 1e-4, "lygia"}}};
  for (int i = 0; i < 10; ++i) a.points.push_back({fmt::format("impl {}", i), 1.0 + 1e-3 * i, 1e-5 * (1 + 1e-3 * i), "shadekit"});
  a.points.push_back({"another model", 2.0, 3e5, "lygia"});
  a.points.push_back({"nan", 2.0, NAN, "naive"});
  std::string svg = svg_panels({a, b}, PanelSpec{});
  std::string why;
  ASSERT_TRUE(well_formed(svg, &why)) << why;
  std::regex label("<text class=\"label\" x=\"([0-9.]+)\" y=\"([0-9.]+)\"");
  std::regex point("<circle class=\"point\" cx=\"([0-9.]+)\" cy=\"([0-9.]+)\"");
  std::vector<std::pair<double, double>> ls, ps;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), label); it != std::sregex_iterator(); ++it)
    ls.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), point); it != std::sregex_iterator(); ++it)
    ps.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  ASSERT_EQ(ls.size(), 14u);
  ASSERT_EQ(ps.size(), 14u);
  for (std::size_t i = 0; i < ls.size(); ++i) {
    for (std::size_t j = i + 1; j < ls.size(); ++j) {
      if (std::fabs(ls[i].first - ls[j].first) < 1.0) {  // the same column
        EXPECT_GE(std::fabs(ls[i].second - ls[j].second), 10.0) << i << " " << j;
      }
    }
  }
  // Every label starts right of every point of its panel (the column beside the plot area).
  for (std::size_t i = 0; i < 12; ++i) {
    for (std::size_t j = 0; j < 12; ++j) EXPECT_GT(ls[i].first, ps[j].first + 3.0);
  }
  EXPECT_NE(svg.find("another model (off: 3e+05)"), std::string::npos);
  EXPECT_NE(svg.find("nan (inf/nan)"), std::string::npos);
  std::vector<double> at = spread_labels({100, 100, 100, 300}, 50, 310, 11);
  EXPECT_DOUBLE_EQ(at[0], 100);
  EXPECT_DOUBLE_EQ(at[1], 111);
  EXPECT_DOUBLE_EQ(at[3], 300);
  at = spread_labels({300, 305, 309}, 50, 310, 11);  // pushed up from the bottom
  EXPECT_DOUBLE_EQ(at[2], 310);
  EXPECT_DOUBLE_EQ(at[1], 299);
}

TEST(bench_discovery, finds_every_model_and_variant) {
  std::vector<Diagnostic> d;
  auto impls = discover_shadekit(tiny(), &d);
  std::vector<std::string> names;
  for (const auto& b : impls) names.push_back(b.fn.name);
  for (const char* want : {"sk_lambert", "sk_phong", "sk_blinn_phong", "sk_toon", "sk_schlick", "sk_schlick_pow",
                           "sk_oren_nayar", "sk_oren_nayar_paper", "sk_oren_nayar_qualitative",
                           "sk_ashikhmin_shirley_diffuse", "sk_ashikhmin_shirley_specular", "sk_ward",
                           "sk_ward_anisotropic", "sk_cook_torrance", "sk_fresnel_dielectric", "sk_phong_normalized",
                           "sk_blinn_phong_normalized", "sk_blinn_phong_normalized_approx", "sk_cook_torrance_walter",
                           "sk_ward_normalized"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  EXPECT_EQ(names.front(), "sk_lambert");
  // Retired: the same function as sk_oren_nayar since both take the polynomial angles, and as
  // sk_ward since both take the plain sum L + V.
  EXPECT_EQ(std::find(names.begin(), names.end(), "sk_oren_nayar_fast"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "sk_ward_fast"), names.end());
}

// The names of `impls`, each checked to stand beside its shadekit sibling: the family, the
// sibling's reference as oracle, a reference and a regular-domain sweep.
std::vector<std::string> checked_sibling_names(const std::vector<BenchImpl>& impls, const std::string& family,
                                               std::string (*sibling_of)(const std::string&)) {
  std::vector<std::string> names;
  for (const auto& t : impls) {
    names.push_back(t.fn.name);
    EXPECT_EQ(t.family, family);
    EXPECT_EQ(t.oracle, "reference of " + sibling_of(t.fn.name));
    EXPECT_TRUE(static_cast<bool>(t.ref)) << t.fn.name;
    EXPECT_GT(t.regular.count, 0) << t.fn.name;
  }
  return names;
}

TEST(bench_guards, every_ablation_stands_beside_its_default_function) {
  ModelBenchOptions o = tiny();
  o.include_dirs.push_back(kSrc / kGuardsDir);
  std::vector<Diagnostic> d;
  std::vector<BenchImpl> ours = discover_shadekit(o, &d);
  std::vector<BenchImpl> ablations = make_guard_impls(ours, o, &d);
  for (const auto& x : d) ADD_FAILURE() << x.message;
  std::vector<std::string> names = checked_sibling_names(ablations, "guard", ablation_sibling);
  for (const char* want : {"ablate_phong__accurate_lobe", "ablate_blinn_phong__half_sum", "ablate_ward__scaled_exp",
                           "ablate_ward_anisotropic__scaled_exp", "ablate_cook_torrance__fresnel_clamps"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  // The helpers without "__" (ablate_plain_geometry, ablate_cook_torrance) are not ablations.
  EXPECT_EQ(std::find(names.begin(), names.end(), "ablate_cook_torrance"), names.end());
  EXPECT_EQ(ablation_sibling("ablate_ward_anisotropic__scaled_exp"), "sk_ward_anisotropic");
  EXPECT_EQ(ablation_guard("ablate_ward_anisotropic__scaled_exp"), "scaled_exp");
  EXPECT_EQ(ablation_sibling("ablate_cook_torrance"), "");
  EXPECT_EQ(ablation_sibling("ablate___x"), "");
  EXPECT_EQ(ablation_sibling("ablate_ward__"), "");
  EXPECT_EQ(ablation_sibling("naive_ward"), "");
}

TEST(bench_naive, every_default_model_has_a_twin_with_its_tests_and_reference) {
  ModelBenchOptions o = tiny();
  o.include_dirs.push_back(kSrc / kNaiveDir);
  std::vector<Diagnostic> d;
  std::vector<BenchImpl> ours = discover_shadekit(o, &d);
  std::vector<BenchImpl> twins = make_naive_impls(ours, o, &d);
  std::vector<std::string> names = checked_sibling_names(twins, "naive", twin_sibling);
  for (const char* want : {"naive_lambert", "naive_toon", "naive_phong", "naive_blinn_phong", "naive_oren_nayar",
                           "naive_ashikhmin_shirley_diffuse", "naive_ashikhmin_shirley_specular", "naive_ward",
                           "naive_ward_anisotropic", "naive_cook_torrance", "naive_schlick"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  EXPECT_EQ(twin_sibling("naive_ward_anisotropic"), "sk_ward_anisotropic");
  EXPECT_EQ(twin_sibling("sk_ward"), "");
}

// The twin and its sibling on the same inputs: the twin is unguarded, so the hard cases show
// NaN or Inf where the default function shows none, and the comparison table has their row.
TEST(bench_naive, the_twin_fails_hard_cases_the_default_passes) {
  ModelBenchOptions o = tiny();
  o.include_dirs.push_back(kSrc / kNaiveDir);
  o.only = {"sk_ward", "naive_ward"};
  std::vector<Diagnostic> d;
  std::vector<BenchImpl> impls, chosen;
  impls = discover_shadekit(o, &d);
  std::vector<BenchImpl> twins = make_naive_impls(impls, o, &d);
  impls.insert(impls.end(), twins.begin(), twins.end());
  for (auto& b : impls)
    if (selected(b, o.only)) chosen.push_back(b);
  ASSERT_EQ(chosen.size(), 2u);
  ModelBenchRun run = run_model_bench(chosen, o);
  if (!run.context_error.empty()) GTEST_SKIP() << run.context_error;
  ASSERT_EQ(run.rows.size(), 2u);
  const ImplResult& ours = run.rows[0].impl->family == "shadekit" ? run.rows[0] : run.rows[1];
  const ImplResult& twin = run.rows[0].impl->family == "naive" ? run.rows[0] : run.rows[1];
  ASSERT_TRUE(ours.ok && twin.ok) << ours.error << twin.error;
  EXPECT_EQ(ours.hard.nan + ours.hard.inf + ours.hard.neg, 0);
  EXPECT_GT(twin.hard.nan + twin.hard.inf, 0);  // measured: 144 of 384 on llvmpipe
  EXPECT_LE(std::max(ours.err.max_E, ours.hard.max_E), 16.0);
  std::string md = naive_markdown(run, 1.10);
  EXPECT_NE(md.find("| sk_ward | 450 |"), std::string::npos) << md;
}

TEST(bench_timing, finite_positive_numbers_for_a_tiny_size) {
  ModelBenchOptions o = tiny();
  o.only = {"sk_lambert", "sk_oren_nayar"};
  std::vector<Diagnostic> d;
  std::vector<BenchImpl> impls;
  for (auto& b : discover_shadekit(o, &d))
    if (selected(b, o.only)) impls.push_back(b);
  ASSERT_EQ(impls.size(), 2u);
  ModelBenchRun run = run_model_bench(impls, o);
  if (!run.context_error.empty()) GTEST_SKIP() << run.context_error;
  ASSERT_EQ(run.rows.size(), 2u);
  for (const auto& r : run.rows) {
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(std::isfinite(r.gross_ns.median) && r.gross_ns.median > 0);
    EXPECT_TRUE(std::isfinite(r.empty_ns.median) && r.empty_ns.median > 0);
    EXPECT_TRUE(std::isfinite(r.net_ns.median));
    EXPECT_GT(r.err.rel_cases, 0);
    EXPECT_TRUE(std::isfinite(r.err.max_rel));
    // E over the regular and the hard-case sets against the double reference (both functions
    // are at E <= 16 in their function tests), relative error where it is meaningful.
    ASSERT_TRUE(r.err.has_E && r.hard.has_E);
    EXPECT_LE(r.err.max_E, 16) << r.impl->label;
    EXPECT_LE(r.hard.max_E, 16) << r.impl->label;
    EXPECT_LE(r.err.p99_E, r.err.max_E);
    EXPECT_GT(r.err.wc_cases, 0);
    EXPECT_LT(r.err.wc_cases, r.err.rel_cases);  // the regular domain has grazing cases too
    EXPECT_LT(r.err.wc_max_rel, 1e-4) << r.impl->label;
    EXPECT_LE(r.err.wc_max_rel, r.err.max_rel);
  }
}

TEST(bench_uber, both_numbers_for_every_pair) {
  ModelBenchOptions o = tiny();
  o.size = 32;
  std::vector<Diagnostic> d;
  std::string renderer;
  auto rows = run_uber_bench(o, (kSrc / "glsl" / "programs").string(), &d, &renderer);
  ASSERT_EQ(rows.size(), 24u);
  if (!rows[0].ok && rows[0].error.find("context") != std::string::npos) GTEST_SKIP() << rows[0].error;
  for (const auto& r : rows) {
    ASSERT_TRUE(r.ok) << r.diffuse << " x " << r.specular << ": " << r.error;
    EXPECT_TRUE(std::isfinite(r.uber_ns.median) && r.uber_ns.median > 0);
    EXPECT_TRUE(std::isfinite(r.special_ns.median) && r.special_ns.median > 0);
    EXPECT_GT(r.covered, 0);
    EXPECT_GT(r.uber_bytes, r.special_bytes);
  }
}

TEST(bench_peers, adapters_compile) {
  const char* env = std::getenv("SHADEKIT_PEER_CACHE");
  std::vector<fs::path> candidates = {env ? fs::path(env) : fs::path(), kSrc / "build" / ".cache" / "peers",
                                      fs::path(SHADEKIT_BINARY_DIR) / ".cache" / "peers"};
  PeerSetup s;
  for (const auto& c : candidates)
    if (!c.empty() && !s.available) s = ensure_peers(c, false);
  if (!s.available) GTEST_SKIP() << "no peer cache (run shadekit bench models once): " << s.status;
  ModelBenchOptions o = tiny();
  o.include_dirs.push_back(s.adapters);
  o.include_dirs.push_back(s.node_modules);
  std::vector<Diagnostic> d;
  auto impls = make_peer_impls(s, o, &d);
  std::string msgs;
  for (const auto& x : d) msgs += x.message + "\n";
  EXPECT_EQ(impls.size(), 13u) << msgs;
  for (const auto& b : impls) {
    EXPECT_TRUE(b.ref) << b.label;
    EXPECT_EQ(b.fn.name.rfind("sk_peer_", 0), 0u);
  }
}

TEST(bench_peers, glslify_require_renames_the_export) {
  fs::path dir = fs::temp_directory_path() / "shadekit-glslify-test";
  fs::create_directories(dir / "nm" / "dep");
  std::ofstream(dir / "nm" / "dep" / "d.glsl") << "float depFn(float x) { return x; }\n#pragma glslify: export(depFn)\n";
  std::ofstream(dir / "main.glsl") << "#pragma glslify: local = require(dep/d)\nfloat f(float x) { return local(x); }\n"
                                      "#pragma glslify: export(f)\n";
  std::string err;
  std::string out = glslify_inline(dir / "main.glsl", dir / "nm", "", &err);
  EXPECT_TRUE(err.empty()) << err;
  EXPECT_NE(out.find("float local(float x)"), std::string::npos) << out;
  EXPECT_EQ(out.find("#pragma glslify"), std::string::npos) << out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sk
