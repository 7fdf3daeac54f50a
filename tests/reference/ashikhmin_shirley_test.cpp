// Ashikhmin-Shirley: values from angles, the H = N limit, frames and reciprocity.
#include <random>

#include "reference/ashikhmin_shirley.h"
#include "test_util.h"

namespace sk::ref {
namespace {

using test::rel_near;
using test::sph;

double schlick_here(double c, double f0) { return f0 + (1.0 - f0) * std::pow(1.0 - c, 5.0); }

TEST(referenceAshikhminShirley, DiffuseHandValues) {
  for (const dvec3& n : test::test_normals()) {
    const test::Basis b = test::basis_for(n);
    for (auto [ti, tr, f0] : {std::tuple{0.0, 0.0, 0.04}, {0.4, 1.1, 0.04}, {1.3, 0.2, 0.5},
                              {0.7, 0.7, 0.0}}) {
      const double e = 28.0 / (23.0 * kPi) * (1.0 - f0) *
                       (1.0 - std::pow(1.0 - std::cos(ti) / 2.0, 5.0)) *
                       (1.0 - std::pow(1.0 - std::cos(tr) / 2.0, 5.0));
      EXPECT_TRUE(rel_near(ashikhmin_shirley_diffuse(n, b(sph(ti, 0.2)), b(sph(tr, 2.0)), f0), e,
                           1e-13));
    }
    // F0 = 1 (white specular light in the notes): no diffuse at all.
    EXPECT_EQ(ashikhmin_shirley_diffuse(n, n, n, 1.0), 0.0);
    // Back-facing light or viewer: 0, not a positive product of two negative factors.
    EXPECT_EQ(ashikhmin_shirley_diffuse(n, b(sph(2.0, 0.0)), b(sph(2.5, 1.0)), 0.04), 0.0);
    EXPECT_EQ(ashikhmin_shirley_diffuse(n, b(sph(0.5, 0.0)), b(sph(2.5, 1.0)), 0.04), 0.0);
  }
  // L = V = N, F0 = 0: 28/(23 pi) (1 - 1/32)^2.
  const dvec3 z(0, 0, 1);
  EXPECT_TRUE(rel_near(ashikhmin_shirley_diffuse(z, z, z, 0.0),
                       28.0 / (23.0 * kPi) * std::pow(31.0 / 32.0, 2.0), 1e-15));
}

// L and V built around a chosen half vector (theta_h, phi_h) with angle theta_d to it.
struct Config {
  dvec3 L, V;
};
Config around_half(const test::Basis& b, double th, double ph, double td, double pd) {
  const dvec3 H = sph(th, ph);
  const test::Basis hb = test::basis_for(H);
  const dvec3 L = hb(sph(td, pd));
  const dvec3 V = 2.0 * glm::dot(H, L) * H - L;
  return {b(L), b(V)};
}

double expected_specular(double th, double ph, const dvec3& Ll, const dvec3& Vl, double nu,
                         double nv, double f0) {
  // Local frame: N = z, t1 = x, t2 = y; H.t1 = sin th cos ph, H.t2 = sin th sin ph.
  const double E = nu * std::cos(ph) * std::cos(ph) + nv * std::sin(ph) * std::sin(ph);
  const dvec3 H = sph(th, ph);
  const double hl = glm::dot(H, Ll);
  return std::sqrt((nu + 1) * (nv + 1)) / (8.0 * kPi * hl * std::max(Ll.z, Vl.z)) *
         std::pow(std::cos(th), E) * schlick_here(hl, f0);
}

TEST(referenceAshikhminShirley, SpecularHandValuesWithExplicitFrame) {
  const test::Basis id{dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 1)};
  for (auto [nu, nv] : {std::pair{100.0, 100.0}, {100.0, 5000.0}, {5000.0, 10.0}, {0.0, 0.0}}) {
    for (auto [th, ph, td, pd] : {std::tuple{0.05, 0.3, 0.4, 1.0}, {0.2, 1.2, 0.9, 2.0},
                                  {0.01, 2.5, 0.2, 0.5}, {0.3, 0.0, 1.1, 1.5}}) {
      const Config c = around_half(id, th, ph, td, pd);
      ASSERT_GT(c.L.z, 0.0);
      ASSERT_GT(c.V.z, 0.0);
      const double e = expected_specular(th, ph, c.L, c.V, nu, nv, 0.04);
      EXPECT_TRUE(rel_near(ashikhmin_shirley_specular(id.n, c.L, c.V, id.u, id.v, nu, nv, 0.04), e,
                           1e-10))
          << nu << " " << nv << " " << th << " " << ph;
    }
  }
}

TEST(referenceAshikhminShirley, SpecularDefaultFrameIsTheLecturesAwayFromX) {
  const dvec3 N = glm::normalize(dvec3(0.2, 1.0, 1.0));
  const dvec3 t1 = glm::normalize(glm::cross(N, dvec3(1, 0, 0))), t2 = glm::cross(N, t1);
  const test::Basis b{t1, t2, N};  // local (x, y, z) -> (t1, t2, N)
  const test::Basis id{dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 1)};
  for (auto [th, ph] : {std::pair{0.1, 0.4}, {0.25, 2.0}}) {
    const Config local = around_half(id, th, ph, 0.6, 1.3);
    EXPECT_TRUE(rel_near(ashikhmin_shirley_specular(N, b(local.L), b(local.V), 100.0, 5000.0, 0.5),
                         expected_specular(th, ph, local.L, local.V, 100.0, 5000.0, 0.5), 1e-10));
  }
}

TEST(referenceAshikhminShirley, HalfVectorAlongNormalIsTheLimit) {
  // At H = N, E = 0/0 but (N.H)^E -> 1: value = sqrt((nu+1)(nv+1)) F(cos td) / (8 pi cos^2 td).
  for (const dvec3& n : test::test_normals()) {
    const test::Basis b = test::basis_for(n);
    for (auto [nu, nv] : {std::pair{100.0, 5000.0}, {10000.0, 0.0}, {0.0, 0.0}}) {
      const double td = 0.5;
      const Config at = around_half(b, 0.0, 0.0, td, 0.7);
      const double limit = std::sqrt((nu + 1) * (nv + 1)) * schlick_here(std::cos(td), 0.04) /
                           (8.0 * kPi * std::cos(td) * std::cos(td));
      const double v0 = ashikhmin_shirley_specular(n, at.L, at.V, nu, nv, 0.04);
      EXPECT_TRUE(rel_near(v0, limit, 1e-9)) << nu << " " << nv;
      for (double eps : {1e-3, 1e-5, 1e-7, 1e-9}) {
        for (double ph : {0.0, 0.8, 1.6}) {
          const Config c = around_half(b, eps, ph, td, 0.7);
          const double v = ashikhmin_shirley_specular(n, c.L, c.V, nu, nv, 0.04);
          // (cos eps)^E ~ 1 - E eps^2 / 2 with E <= 10000, and max(N.L, N.V) moves by
          // ~ eps sin(td) (first order) since L, V turn with H.
          EXPECT_LE(std::abs(v - limit), limit * (6000.0 * eps * eps + 2.0 * eps + 1e-12)) << eps;
        }
      }
      const Config close = around_half(b, 1e-11, 0.3, td, 0.7);
      EXPECT_TRUE(rel_near(ashikhmin_shirley_specular(n, close.L, close.V, nu, nv, 0.04), v0, 1e-9));
    }
  }
}

TEST(referenceAshikhminShirley, SpecularRules) {
  const dvec3 N(0, 0, 1);
  EXPECT_EQ(ashikhmin_shirley_specular(N, sph(2.0, 0.0), N, 100, 100, 0.04), 0.0);  // light below
  EXPECT_EQ(ashikhmin_shirley_specular(N, N, sph(1.8, 0.0), 100, 100, 0.04), 0.0);  // viewer below
  EXPECT_EQ(ashikhmin_shirley_specular(N, sph(0.5, 0.0), dvec3(0.6, 0.8, 0.0), 100, 100, 0.04), 0.0);
  // Equal exponents: isotropic, any frame about N gives the same value.
  const dvec3 L = sph(0.6, 0.2), V = sph(0.9, 2.9);
  const double ref = ashikhmin_shirley_specular(N, L, V, 300, 300, 0.2);
  for (double a : {0.0, 0.7, 2.0}) {
    const dvec3 t1(std::cos(a), std::sin(a), 0), t2(-std::sin(a), std::cos(a), 0);
    EXPECT_TRUE(rel_near(ashikhmin_shirley_specular(N, L, V, t1, t2, 300, 300, 0.2), ref, 1e-12));
  }
  // Swapping nu and nv equals swapping t1 and t2.
  EXPECT_TRUE(rel_near(
      ashikhmin_shirley_specular(N, L, V, dvec3(1, 0, 0), dvec3(0, 1, 0), 10, 5000, 0.2),
      ashikhmin_shirley_specular(N, L, V, dvec3(0, 1, 0), dvec3(1, 0, 0), 5000, 10, 0.2), 1e-12));
  // F0 = 1: F = 1.
  const Config c = around_half({dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 1)}, 0.1, 0.5, 0.8, 0.1);
  EXPECT_TRUE(rel_near(ashikhmin_shirley_specular(N, c.L, c.V, 100, 100, 1.0),
                       expected_specular(0.1, 0.5, c.L, c.V, 100, 100, 1.0), 1e-11));
}

TEST(referenceAshikhminShirley, Reciprocity) {
  // Both terms as the notes write them (no cosine factor) are symmetric in L and V.
  std::mt19937 rng(9);
  std::normal_distribution<double> g;
  for (int i = 0; i < 5000; ++i) {
    const dvec3 N = glm::normalize(dvec3(g(rng), g(rng), g(rng)));
    const dvec3 L = glm::normalize(dvec3(g(rng), g(rng), g(rng)));
    const dvec3 V = glm::normalize(dvec3(g(rng), g(rng), g(rng)));
    EXPECT_TRUE(rel_near(ashikhmin_shirley_specular(N, L, V, 100, 5000, 0.3),
                         ashikhmin_shirley_specular(N, V, L, 100, 5000, 0.3), 1e-9));
    EXPECT_TRUE(rel_near(ashikhmin_shirley_diffuse(N, L, V, 0.3),
                         ashikhmin_shirley_diffuse(N, V, L, 0.3), 1e-12));
  }
}

}  // namespace
}  // namespace sk::ref
