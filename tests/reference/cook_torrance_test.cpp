// Cook-Torrance: values from angles, G/(N.V) without 0/0, domain rules.
#include <random>

#include "reference/cook_torrance.h"
#include "test_util.h"

namespace sk::ref {
namespace {

using test::rel_near;
using test::sph;

// The notes' formula from angles, with the in-plane geometry: N = z, L at +a, V at -c.
double expected(double a, double c, double r, double f0) {
  const double th = 0.5 * (a - c);              // H from N
  const double hv = std::cos(0.5 * (a + c));    // H.V = H.L: half the L-V angle
  const double nh = std::cos(th), nl = std::cos(a), nv = std::cos(c);
  const double F = f0 + (1 - f0) * std::pow(1 - hv, 5.0);
  const double G = std::min({1.0, 2 * nh * nv / hv, 2 * nh * nl / hv});
  const double R = std::exp(-std::pow(std::tan(th) / r, 2.0)) / (r * r * std::pow(nh, 4.0));
  return nl * F * G * R / (nv * nl);
}

TEST(referenceCookTorrance, HandValues) {
  for (const dvec3& n : test::test_normals()) {
    const test::Basis b = test::basis_for(n);
    for (auto [a, c] : {std::pair{0.3, 0.3}, {0.9, 0.2}, {1.2, -0.4}, {0.1, 1.4}, {1.45, 1.3},
                        {0.6, 1.0}}) {
      for (double r : {0.3, 0.7, 1.0}) {
        for (double f0 : {0.0, 0.04, 1.0}) {
          EXPECT_TRUE(rel_near(cook_torrance(n, b(sph(a, 0.0)), b(sph(c, kPi)), r, f0),
                               expected(a, c, r, f0), 1e-10))
              << a << " " << c << " " << r << " " << f0;
        }
      }
    }
  }
}

TEST(referenceCookTorrance, GeometryOverNvCases) {
  // Against min(1, g_v, g_l) / N.V directly, where that is well conditioned.
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double nh = u(rng), nl = u(rng), nv = u(rng), hv = u(rng);
    const double G = std::min({1.0, 2 * nh * nv / hv, 2 * nh * nl / hv});
    EXPECT_TRUE(rel_near(cook_torrance_g_over_nv(nh, nl, nv, hv), G / nv, 1e-13));
  }
  // N.V -> 0 with the rest fixed: G/(N.V) -> 2 N.H / H.V, no 0/0.
  for (double nv : {1e-8, 1e-100, 1e-300, 4.9e-324})
    EXPECT_TRUE(rel_near(cook_torrance_g_over_nv(0.8, 0.6, nv, 0.5), 2 * 0.8 / 0.5, 1e-15));
}

TEST(referenceCookTorrance, GrazingViewerLimit) {
  // L fixed at 0.5 rad, V -> horizon on the other side: the value tends to
  // F(H0.V0) (2 N.H0 / H0.V0) R(H0) with H0 halfway between L and the horizon.
  const dvec3 N(0, 0, 1);
  const double a = 0.5, c = 0.5 * kPi, r = 0.7, f0 = 0.04;
  const double th = 0.5 * (a - c), hv = std::cos(0.5 * (a + c)), nh = std::cos(th);
  const double limit = (f0 + (1 - f0) * std::pow(1 - hv, 5.0)) * (2 * nh / hv) *
                       std::exp(-std::pow(std::tan(th) / r, 2.0)) / (r * r * std::pow(nh, 4.0));
  for (double eps : {1e-4, 1e-8, 1e-12, 1e-200}) {
    const dvec3 V = sph(c - eps, kPi);
    EXPECT_TRUE(rel_near(cook_torrance(N, sph(a, 0.0), V, r, f0), limit, 10.0 * eps + 1e-12)) << eps;
  }
  EXPECT_EQ(cook_torrance(N, sph(a, 0.0), dvec3(-1, 0, 0), r, f0), 0.0);  // N.V = 0 exactly
}

TEST(referenceCookTorrance, RoughnessFloorAndRules) {
  const dvec3 N(0, 0, 1), L = sph(0.4, 0.0), V = sph(0.4005, kPi);
  EXPECT_EQ(cook_torrance(N, L, V, 0.0, 0.04), cook_torrance(N, L, V, kMinRoughness, 0.04));
  EXPECT_GT(cook_torrance(N, L, V, 0.0, 0.04), 0.0);
  EXPECT_EQ(cook_torrance(N, sph(1.7, 0.0), V, 0.3, 0.04), 0.0);  // light below
  EXPECT_EQ(cook_torrance(N, L, sph(1.7, 0.0), 0.3, 0.04), 0.0);  // viewer below
  // r = 1, N.H -> 0 (both grazing, same side): exp decays faster than (N.H)^-4 grows.
  const double d = 1e-6;
  EXPECT_TRUE(test::finite_nonneg(cook_torrance(N, sph(0.5 * kPi - d, 0.0),
                                                sph(0.5 * kPi - d, 0.001), 1.0, 0.04)));
}

TEST(referenceCookTorrance, Reciprocity) {
  test::for_random_triples(23, 5000, [](const dvec3& N, const dvec3& L, const dvec3& V) {
    const double nl = glm::dot(N, L), nv = glm::dot(N, V);
    if (nl <= 0 || nv <= 0) return;
    EXPECT_TRUE(rel_near(cook_torrance(N, L, V, 0.3, 0.2) / nl,
                         cook_torrance(N, V, L, 0.3, 0.2) / nv, 1e-9));
  });
}

}  // namespace
}  // namespace sk::ref
