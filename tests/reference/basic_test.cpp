// Schlick, Lambert, Phong, Blinn-Phong and toon: values from angles, computed here.
#include <cmath>
#include <limits>

#include "reference/fresnel.h"
#include "reference/lambert_phong.h"
#include "reference/toon.h"
#include "test_util.h"

namespace sk::ref {
namespace {

using test::rel_near;
using test::sph;

TEST(referenceSchlick, HandValues) {
  // F0 + (1 - F0)(1 - x)^5 at x = 0.5, F0 = 0.04: 0.04 + 0.96 / 32.
  EXPECT_TRUE(rel_near(schlick(0.5, 0.04), 0.07, 1e-15));
  EXPECT_TRUE(rel_near(schlick(0.8, 0.5), 0.5 + 0.5 * std::pow(0.2, 5), 1e-15));
  EXPECT_EQ(schlick(0.0, 0.04), 1.0);
  EXPECT_EQ(schlick(1.0, 0.04), 0.04);
  EXPECT_EQ(schlick(0.3, 1.0), 1.0);
  EXPECT_TRUE(rel_near(schlick(0.3, 0.0), std::pow(0.7, 5), 1e-15));
}

TEST(referenceSchlick, CosineOutsideUnitIntervalIsClamped) {
  // A cosine a hair above 1 must not make the base negative.
  EXPECT_EQ(schlick(1.0 + 1e-12, 0.04), 0.04);
  EXPECT_EQ(schlick(std::nextafter(1.0, 2.0), 0.3), 0.3);
  EXPECT_EQ(schlick(2.0, 0.0), 0.0);
  EXPECT_EQ(schlick(-0.5, 0.04), 1.0);
  EXPECT_EQ(schlick(0.5, 1.5), 1.0);   // F0 above the domain: clamped to 1
  EXPECT_EQ(schlick(1.0, -0.5), 0.0);  // below: clamped to 0
}

TEST(referenceSchlick, VectorF0PerChannel) {
  const dvec3 f = schlick(0.5, dvec3(0.0, 0.04, 1.0));
  EXPECT_TRUE(rel_near(f.x, 1.0 / 32.0, 1e-15));
  EXPECT_TRUE(rel_near(f.y, 0.07, 1e-15));
  EXPECT_EQ(f.z, 1.0);
  EXPECT_EQ(schlick(1.0 + 1e-12, dvec3(0.2)), dvec3(0.2));
}

TEST(referenceLambert, CosineAndClamp) {
  for (const dvec3& n : test::test_normals()) {
    const test::Basis b = test::basis_for(n);
    for (double th : {0.0, 0.4, 1.2, 1.5})
      EXPECT_TRUE(rel_near(lambert(n, b(sph(th, 0.7))), std::cos(th), 1e-14)) << th;
    EXPECT_EQ(lambert(n, b(sph(2.0, 0.7))), 0.0);
    EXPECT_EQ(lambert(n, -n), 0.0);
  }
  EXPECT_EQ(lambert(dvec3(0, 0, 3), dvec3(0, 0, 0.5)), 1.0);  // inputs normalized
}

TEST(referencePhong, LobeAroundTheMirrorDirection) {
  for (const dvec3& n : test::test_normals()) {
    const test::Basis b = test::basis_for(n);
    const double ti = 0.6;
    const dvec3 L = b(sph(ti, 0.0));
    // V at angle d from R = (-sin ti, 0, cos ti), rotated in the plane of incidence.
    for (double d : {0.0, 0.05, 0.3, 1.0}) {
      const dvec3 V = b(sph(ti - d, kPi));
      for (double s : {1.0, 8.0, 100.0}) {
        EXPECT_TRUE(rel_near(phong(n, L, V, s), std::pow(std::cos(d), s), 1e-12)) << d << " " << s;
      }
    }
    // s = 10000 just off the peak: cos(0.01)^10000 ~ exp(-0.5).
    EXPECT_TRUE(rel_near(phong(n, L, b(sph(ti - 0.01, kPi)), 10000.0),
                         std::pow(std::cos(0.01), 10000.0), 1e-9));
    EXPECT_TRUE(rel_near(phong(n, L, b(sph(ti, kPi)), 10000.0), 1.0, 1e-9));
    EXPECT_EQ(phong(n, -L, b(sph(ti, kPi)), 8.0), 0.0);  // light below the horizon
  }
}

TEST(referencePhong, PowZeroZeroRule) {
  const dvec3 N(0, 0, 1), L = sph(0.5, 0.0);
  // s = 0: 1 wherever R.V > 0 ...
  EXPECT_EQ(phong(N, L, sph(0.5, kPi), 0.0), 1.0);
  EXPECT_EQ(phong(N, L, sph(1.4, kPi - 0.3), 0.0), 1.0);
  // ... and 0 where R.V <= 0 (pow(0, 0) := 0).
  EXPECT_EQ(phong(N, L, sph(1.2, 0.0), 0.0), 0.0);  // R.V = cos(1.7) < 0
  EXPECT_EQ(clamped_pow(0.0, 0.0), 0.0);
  EXPECT_EQ(clamped_pow(-0.5, 0.0), 0.0);
  EXPECT_EQ(clamped_pow(0.25, 0.0), 1.0);
  EXPECT_EQ(clamped_pow(0.25, 0.5), 0.5);
  EXPECT_EQ(clamped_pow(1.0 + 1e-15, 10000.0), 1.0);
  EXPECT_EQ(clamped_pow(0.5, -2.0), 1.0);  // s < 0 raised to 0
}

TEST(referenceBlinnPhong, HalfVectorLobe) {
  for (const dvec3& n : test::test_normals()) {
    const test::Basis b = test::basis_for(n);
    // L at +a, V at -c in the same plane: H sits at (a - c)/2 from N.
    for (auto [a, c] : {std::pair{0.3, 0.3}, {0.9, 0.2}, {1.2, -0.4}, {0.1, 1.4}}) {
      const dvec3 L = b(sph(a, 0.0)), V = b(sph(c, kPi));
      for (double s : {0.5, 1.0, 32.0, 10000.0})
        EXPECT_TRUE(rel_near(blinn_phong(n, L, V, s), std::pow(std::cos(0.5 * (a - c)), s), 1e-10))
            << a << " " << c << " " << s;
    }
    EXPECT_EQ(blinn_phong(n, b(sph(2.0, 0.0)), n, 8.0), 0.0);  // light below the horizon
    // L = -V with the light above: no half vector, no highlight (also at s = 0).
    const dvec3 L = b(sph(0.4, 1.0));
    EXPECT_EQ(blinn_phong(n, L, -L, 8.0), 0.0);
    EXPECT_EQ(blinn_phong(n, L, -L, 0.0), 0.0);
    EXPECT_EQ(blinn_phong(n, L, n, 0.0), 1.0);
  }
}

TEST(referenceToon, LevelsAwayFromTheEdges) {
  const dvec3 N(0, 0, 1);
  // cos: 1, 0.980, 0.878, 0.540, 0.362, 0.170, < 0.
  for (auto [th, level] : {std::pair{0.0, 1.0}, {0.2, 1.0}, {0.5, 0.6}, {1.0, 0.6}, {1.2, 0.4},
                           {1.4, 0.0}, {2.5, 0.0}}) {
    EXPECT_EQ(toon(N, sph(th, 0.3)), level) << th;
    const dvec3 M = glm::normalize(dvec3(1, 2, 3));
    EXPECT_EQ(toon(M, test::basis_for(M)(sph(th, 0.3))), level) << th;
  }
  EXPECT_EQ(toon(N, N * (1.0 + 1e-15)), 1.0);
}

TEST(referenceToon, ThresholdsPlusMinusOneUlp) {
  for (auto [t, below, above] : {std::tuple{0.95, 0.6, 1.0}, {0.5, 0.4, 0.6}, {0.25, 0.0, 0.4}}) {
    EXPECT_EQ(toon_level(t), below) << t;  // strict '>': the threshold itself is below
    EXPECT_EQ(toon_level(std::nextafter(t, 0.0)), below) << t;
    EXPECT_EQ(toon_level(std::nextafter(t, 1.0)), above) << t;
  }
  EXPECT_EQ(toon_level(0.0), 0.0);
  EXPECT_EQ(toon_level(-1.0), 0.0);
  // toon(N, L) is toon_level of exactly Lambert's cosine.
  for (const dvec3& L : test::sphere_points(500)) {
    const dvec3 N = glm::normalize(dvec3(0.3, 0.2, 0.9));
    EXPECT_EQ(toon(N, L), toon_level(lambert(N, L)));
  }
}

TEST(referenceReciprocity, LambertPhongBlinn) {
  // Lambert: the BRDF (result / N.L) is the constant 1.
  // Phong and Blinn-Phong: the lobes themselves are symmetric, R(L).V = R(V).L and H(L,V) =
  // H(V,L), where both L and V are above the horizon; as BRDFs (lobe / N.L, how the spec
  // writes them, without a cosine factor) they are NOT reciprocal.
  const dvec3 N = glm::normalize(dvec3(0.2, -0.4, 0.9));
  const test::Basis b = test::basis_for(N);
  for (auto [ti, tr, dphi] : {std::tuple{0.3, 1.1, 2.8}, {0.7, 0.2, 3.1}, {1.3, 1.2, 3.0}}) {
    const dvec3 L = b(sph(ti, 0.0)), V = b(sph(tr, dphi));
    EXPECT_TRUE(rel_near(lambert(N, L) / glm::dot(N, L), lambert(N, V) / glm::dot(N, V), 1e-14));
    EXPECT_TRUE(rel_near(phong(N, L, V, 20.0), phong(N, V, L, 20.0), 1e-12));
    EXPECT_TRUE(rel_near(blinn_phong(N, L, V, 20.0), blinn_phong(N, V, L, 20.0), 1e-12));
    EXPECT_FALSE(rel_near(phong(N, L, V, 20.0) / std::cos(ti), phong(N, V, L, 20.0) / std::cos(tr),
                          1e-3));
    EXPECT_FALSE(rel_near(blinn_phong(N, L, V, 20.0) / std::cos(ti),
                          blinn_phong(N, V, L, 20.0) / std::cos(tr), 1e-3));
  }
  // With the viewer below the horizon the N.L gate breaks the symmetry.
  const dvec3 L = b(sph(0.3, 0.0)), V = b(sph(1.7, kPi));
  EXPECT_GT(phong(N, L, V, 2.0), 0.0);
  EXPECT_EQ(phong(N, V, L, 2.0), 0.0);
}

}  // namespace
}  // namespace sk::ref
