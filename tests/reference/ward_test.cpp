// Ward isotropic and anisotropic (Walter form): values from angles, domain rules.

#include "reference/ward.h"
#include "test_util.h"

namespace sk::ref {
namespace {

using test::rel_near;
using test::sph;

struct Config {
  dvec3 L, V;
};
// L, V (local, N = z) around the half vector sph(th, ph), at angle td from it.
Config around_half(double th, double ph, double td, double pd) {
  const dvec3 H = sph(th, ph);
  const test::Basis hb = test::basis_for(H);
  const dvec3 L = hb(sph(td, pd));
  return {L, 2.0 * glm::dot(H, L) * H - L};
}

struct Angles { double th, ph, td, pd; };
const Angles kConfigs[] = {{0.0, 0.0, 0.3, 0.0}, {0.1, 0.5, 0.4, 1.0}, {0.3, 2.0, 0.8, 2.5},
                           {0.6, 1.0, 0.5, 0.3}, {0.05, 4.0, 1.2, 1.9}};

TEST(referenceWard, IsotropicHandValues) {
  for (const dvec3& n : test::test_normals()) {
    const test::Basis b = test::basis_for(n);
    for (const Angles& a : kConfigs) {
      const Config c = around_half(a.th, a.ph, a.td, a.pd);
      ASSERT_GT(c.L.z, 0.0);
      ASSERT_GT(c.V.z, 0.0);
      for (double r : {0.05, 0.15, 0.3, 1.0}) {
        const double t = std::tan(a.th);
        const double e = c.L.z * std::exp(-(t * t) / (r * r)) /
                         (4.0 * kPi * r * r * std::sqrt(c.L.z * c.V.z));
        EXPECT_TRUE(rel_near(ward(n, b(c.L), b(c.V), r), e, 1e-10)) << a.th << " " << r;
      }
    }
  }
}

TEST(referenceWard, AnisotropicHandValuesWalterForm) {
  const dvec3 N(0, 0, 1), X(1, 0, 0), Y(0, 1, 0);
  for (const Angles& a : kConfigs) {
    const Config c = around_half(a.th, a.ph, a.td, a.pd);
    for (auto [ax, ay] : {std::pair{0.15, 0.15}, {0.1, 0.5}, {0.6, 0.05}}) {
      const double hx = std::sin(a.th) * std::cos(a.ph) / ax, hy = std::sin(a.th) * std::sin(a.ph) / ay;
      const double e = c.L.z * std::exp(-(hx * hx + hy * hy) / std::pow(std::cos(a.th), 2.0)) /
                       (4.0 * kPi * ax * ay * std::sqrt(c.L.z * c.V.z));
      EXPECT_TRUE(rel_near(ward_anisotropic(N, c.L, c.V, X, Y, ax, ay), e, 1e-10)) << a.th;
    }
  }
}

TEST(referenceWard, WalterFormIsNotTheOtherCirculatingForm) {
  // The spec: exp(-2((H.X/a)^2 + (H.Y/a)^2)/(1 + H.N)) differs 196x at theta_h = 0.6, a = 0.15.
  const double th = 0.6, a = 0.15, s = std::sin(th) / a;
  const double walter = std::exp(-(s * s) / std::pow(std::cos(th), 2.0));
  const double other = std::exp(-2.0 * s * s / (1.0 + std::cos(th)));
  EXPECT_NEAR(other / walter, 196.0, 1.0);
  const Config c = around_half(th, 0.0, 0.2, 0.0);
  const double v = ward_anisotropic(dvec3(0, 0, 1), c.L, c.V, dvec3(1, 0, 0), dvec3(0, 1, 0), a, a);
  EXPECT_TRUE(rel_near(v, c.L.z * walter / (4 * kPi * a * a * std::sqrt(c.L.z * c.V.z)), 1e-10));
}

TEST(referenceWard, IsotropicEqualsAnisotropicWithEqualRoughness) {
  test::for_random_triples(13, 3000, [](const dvec3& N, const dvec3& L, const dvec3& V) {
    const test::Basis b = test::basis_for(N);
    for (double r : {0.0, 0.15, 0.7})
      EXPECT_TRUE(rel_near(ward(N, L, V, r), ward_anisotropic(N, L, V, b.u, b.v, r, r), 1e-9));
  });
}

TEST(referenceWard, RoughnessFloorAndDomainRules) {
  const dvec3 N(0, 0, 1);
  const Config c = around_half(0.0005, 0.3, 0.4, 1.0);
  EXPECT_EQ(ward(N, c.L, c.V, 0.0), ward(N, c.L, c.V, kMinRoughness));
  EXPECT_EQ(ward(N, c.L, c.V, -1.0), ward(N, c.L, c.V, kMinRoughness));
  EXPECT_EQ(ward_anisotropic(N, c.L, c.V, dvec3(1, 0, 0), dvec3(0, 1, 0), 0.0, 0.0),
            ward_anisotropic(N, c.L, c.V, dvec3(1, 0, 0), dvec3(0, 1, 0), 1e-3, 1e-3));
  EXPECT_GT(ward(N, c.L, c.V, 0.0), 0.0);
  EXPECT_EQ(kMinRoughness, 1e-3);
  EXPECT_EQ(ward(N, sph(2.0, 0.0), N, 0.3), 0.0);  // light below
  EXPECT_EQ(ward(N, N, sph(2.0, 0.0), 0.3), 0.0);  // viewer below
  EXPECT_EQ(ward(N, N, dvec3(1, 0, 0), 0.3), 0.0);       // N.V = 0 exactly
}

TEST(referenceWard, GrazingViewerPoleStaysFinite) {
  // sqrt(N.L)/sqrt(N.V) grows like N.V^-1/2 as the viewer grazes; finite for any N.V > 0.
  const dvec3 N(0, 0, 1), L = sph(0.3, 0.0);
  double prev = 0.0;
  for (double nv : {1e-2, 1e-4, 1e-8, 1e-16, 1e-100, 1e-300, 4.9e-324}) {
    const dvec3 V(-std::sqrt(1.0 - nv * nv), 0.0, nv);
    const double v = ward(N, L, V, 1.0);
    EXPECT_TRUE(test::finite_nonneg(v)) << nv;
    EXPECT_GT(v, prev);
    prev = v;
  }
}

TEST(referenceWard, Reciprocity) {
  test::for_random_triples(17, 5000, [](const dvec3& N, const dvec3& L, const dvec3& V) {
    const double nl = glm::dot(N, L), nv = glm::dot(N, V);
    if (nl <= 0 || nv <= 0) return;
    const test::Basis b = test::basis_for(N);
    EXPECT_TRUE(rel_near(ward(N, L, V, 0.3) / nl, ward(N, V, L, 0.3) / nv, 1e-9));
    EXPECT_TRUE(rel_near(ward_anisotropic(N, L, V, b.u, b.v, 0.1, 0.4) / nl,
                         ward_anisotropic(N, V, L, b.u, b.v, 0.1, 0.4) / nv, 1e-9));
  });
}

}  // namespace
}  // namespace sk::ref
