// The quadrature of `shadekit albedo` in double (tools/albedo/quadrature.h): exact where it
// must be, and its error estimate |fine - coarse| against a much finer rule, with the double
// references (tools/reference/registry.h).
#include <gtest/gtest.h>

#include <cmath>

#include "albedo/quadrature.h"
#include "albedo/reference.h"
#include "reference/common.h"
#include "reference/registry.h"

namespace sk::albedo {
namespace {

constexpr double kPi = ref::kPi;

TEST(AlbedoGaussLegendre, ExactForPolynomialsUpToDegree2nMinus1) {
  for (int n = 1; n <= 24; ++n) {
    std::vector<double> x, w;
    gauss_legendre01(n, &x, &w);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double q = 0;
      for (int i = 0; i < n; ++i) q += w[static_cast<std::size_t>(i)] * std::pow(x[static_cast<std::size_t>(i)], k);
      EXPECT_NEAR(q, 1.0 / (k + 1), 1e-14) << "n " << n << " degree " << k;
    }
    for (int i = 1; i < n; ++i) EXPECT_LT(x[static_cast<std::size_t>(i - 1)], x[static_cast<std::size_t>(i)]);
  }
}

TEST(AlbedoRule, HorizonAngleIsWhereNdotLVanishes) {
  for (double tv : {0.0, 0.3, 1.0, 1.5, 1.55}) {
    const double c = std::cos(tv), s = std::sin(tv);
    for (double phi : {0.0, 0.7, 1.5707963, 2.0, kPi, 4.0, 5.9}) {
      const double th = horizon_angle(c, s, std::cos(phi));
      EXPECT_GT(th, 0.0);
      EXPECT_LT(th, kPi);
      // N.L of L = cos th R + sin th T, R = (-s, 0, c), T = (c cos phi, sin phi, s cos phi).
      EXPECT_NEAR(std::cos(th) * c + std::sin(th) * s * std::cos(phi), 0.0, 1e-15);
    }
  }
}

TEST(AlbedoRule, HemisphereMomentsAreExact) {
  // integral of 1, N.L and (N.L)^2 over the hemisphere: 2 pi, pi, 2 pi / 3, at any theta_v.
  const Rule r = fine_rule(32);
  for (double deg : {0.0, 10.0, 45.0, 80.0, 89.0, 89.9}) {
    const double tv = deg * kPi / 180;
    EXPECT_NEAR(integrate(r, tv, [](const dvec3&) { return 1.0; }), 2 * kPi, 1e-11) << deg;
    EXPECT_NEAR(integrate(r, tv, [](const dvec3& L) { return std::max(L.z, 0.0); }), kPi, 1e-11) << deg;
    EXPECT_NEAR(integrate(r, tv, [](const dvec3& L) { return L.z * L.z; }), 2 * kPi / 3, 1e-11) << deg;
  }
}

// The reference function's albedo at theta_v (degrees) with the given rule.
double ref_albedo(const char* fn, double p, double deg, const Rule& rule, double F0 = 1.0) {
  Request q;
  q.fn.name = fn;
  RefIntegrand f;
  f.fn = ref::find_reference(fn);
  EXPECT_NE(f.fn, nullptr) << fn;
  std::vector<double> values;
  for (const auto& prm : f.fn->params) {
    if (prm.name == "N" || prm.name == "L" || prm.name == "V") {
      f.param_index.push_back(-1);
      continue;
    }
    f.param_index.push_back(static_cast<int>(values.size()));
    values.push_back(prm.name == "F0" ? F0 : p);
  }
  return reference_albedo(f, values, deg, rule);
}

TEST(AlbedoRule, NormalizedLobesHaveAlbedoOneAtNormalIncidence) {
  const Rule r = fine_rule(64);
  for (double s : {0.0, 1.0, 10.0, 100.0, 1000.0, 10000.0}) {
    EXPECT_NEAR(ref_albedo("sk_phong_normalized", s, 0, r), 1.0, 1e-12) << s;
    EXPECT_NEAR(ref_albedo("sk_blinn_phong_normalized", s, 0, r), 1.0, 1e-12) << s;
  }
  // Blinn-Phong at s = 0 is Lambert / pi: albedo 1 at every theta_v.
  for (double deg : {30.0, 60.0, 89.0}) EXPECT_NEAR(ref_albedo("sk_blinn_phong_normalized", 0, deg, r), 1.0, 1e-12);
  EXPECT_NEAR(ref_albedo("sk_lambert", 0, 89, r), kPi, 1e-12);
}

TEST(AlbedoRule, PhongLobeCutIsANodeLine) {
  // sk_phong_normalized at s = 0 is (N.L)/pi inside R.V > 0: the rule splits at theta' = pi/2,
  // so the cut costs no accuracy: exact values (1 + cos theta_v)/2.
  const Rule r = fine_rule(32);
  for (double deg : {20.0, 60.0, 85.0}) {
    EXPECT_NEAR(ref_albedo("sk_phong_normalized", 0, deg, r), 0.5 * (1 + std::cos(deg * kPi / 180)), 1e-12) << deg;
  }
}

// The estimate at --nodes 64 (half the default, to keep this quick in the sanitized tree)
// against the rule 4x finer, for smooth integrands (spectral convergence: the estimate is far
// above the error) and for the kinked ones (Cook-Torrance's G, Oren-Nayar: N^-2).
TEST(AlbedoRule, ErrorEstimateBoundsTheErrorOfTheFineRule) {
  const int n = 64;
  const Rule guard = guard_rule(n), coarse = coarse_rule(n), fine = fine_rule(n), finer = finer_rule(n);
  struct C {
    const char* fn;
    double p, deg;
  };
  const C cases[] = {{"sk_phong_normalized", 10000, 89},  {"sk_phong_normalized", 1, 75},
                     {"sk_blinn_phong_normalized", 10000, 88}, {"sk_blinn_phong_normalized", 100, 60},
                     {"sk_ward_normalized", 0.01, 89},     {"sk_ward_normalized", 0.05, 85},
                     {"sk_cook_torrance_walter", 0.01, 80}, {"sk_cook_torrance_walter", 0.3, 45},
                     {"sk_cook_torrance_walter", 1, 0},    {"sk_oren_nayar", 0.3, 60}};
  for (const C& c : cases) {
    const double qg = ref_albedo(c.fn, c.p, c.deg, guard), qc = ref_albedo(c.fn, c.p, c.deg, coarse);
    const double qf = ref_albedo(c.fn, c.p, c.deg, fine), best = ref_albedo(c.fn, c.p, c.deg, finer);
    EXPECT_LE(std::fabs(qf - best), error_estimate(qg, qc, qf) + 1e-13)
        << c.fn << " " << c.p << " at " << c.deg << ": fine " << qf << " coarse " << qc << " guard " << qg
        << " finer " << best;
  }
}

}  // namespace
}  // namespace sk::albedo
