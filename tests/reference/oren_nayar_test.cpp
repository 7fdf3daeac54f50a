// Oren-Nayar: the three forms against the formulas evaluated here from angles.
#include <random>

#include "reference/lambert_phong.h"
#include "reference/oren_nayar.h"
#include "test_util.h"

namespace sk::ref {
namespace {

using test::rel_near;
using test::sph;

enum class Form { Notes, Paper, Qualitative };

// The spec's formulas, straight from the angles (std::tan, std::cos; no shared code).
double expected(double ti, double tr, double dphi, double r, Form form) {
  const double alpha = std::max(ti, tr), beta = std::min(ti, tr), s2 = r * r;
  if (form == Form::Qualitative) {
    const double A = 1.0 - 0.5 * s2 / (s2 + 0.33), B = 0.45 * s2 / (s2 + 0.09);
    return std::cos(ti) *
           (A + B * std::max(0.0, std::cos(dphi)) * std::sin(alpha) * std::tan(beta));
  }
  const double gamma = form == Form::Paper ? std::cos(dphi)
                                           : std::sin(ti) * std::sin(tr) * std::cos(dphi);
  const double C1 = 1.0 - 0.5 * s2 / (s2 + 0.33);
  const double C2 = 0.45 * s2 / (s2 + 0.09) *
                    (gamma >= 0 ? std::sin(alpha)
                                : std::sin(alpha) - std::pow(2.0 * beta / kPi, 3.0));
  const double C3 = 0.125 * s2 / (s2 + 0.09) * std::pow(4.0 * alpha * beta / (kPi * kPi), 2.0);
  return std::cos(ti) * (C1 + gamma * C2 * std::tan(beta) +
                         (1.0 - std::abs(gamma)) * C3 * std::tan(0.5 * (alpha + beta)));
}

double eval(Form f, const dvec3& N, const dvec3& L, const dvec3& V, double r) {
  switch (f) {
    case Form::Notes: return oren_nayar(N, L, V, r);
    case Form::Paper: return oren_nayar_paper(N, L, V, r);
    case Form::Qualitative: return oren_nayar_qualitative(N, L, V, r);
  }
  return -1.0;
}

constexpr Form kForms[] = {Form::Notes, Form::Paper, Form::Qualitative};

TEST(referenceOrenNayar, HandValuesAllForms) {
  struct Case { double ti, tr, dphi, r; };
  const Case cases[] = {{0.3, 0.8, 0.5, 0.3},  {1.0, 0.4, 2.5, 0.3}, {0.7, 1.2, kPi, 0.7},
                        {1.3, 1.1, 0.0, 1.0},  {0.5, 0.5, kPi / 2, 0.5}, {0.9, 0.9, 0.0, 0.3},
                        {0.2, 1.45, 1.0, 0.3}, {1.2, 0.6, 3.0, 0.15}};
  for (const dvec3& n : test::test_normals()) {
    const test::Basis b = test::basis_for(n);
    for (const Case& c : cases) {
      const dvec3 L = b(sph(c.ti, 0.4)), V = b(sph(c.tr, 0.4 + c.dphi));
      for (Form f : kForms)
        EXPECT_TRUE(rel_near(eval(f, n, L, V, c.r), expected(c.ti, c.tr, c.dphi, c.r, f), 1e-12))
            << c.ti << " " << c.tr << " " << c.dphi << " form " << int(f);
    }
  }
}

TEST(referenceOrenNayar, NotesPicturesRoughness) {
  // r = 0.3 (the notes' pictures), L = V = N: C1 = 1 - 0.5 * 0.09 / 0.42.
  const dvec3 N(0, 0, 1);
  for (Form f : kForms) EXPECT_TRUE(rel_near(eval(f, N, N, N, 0.3), 1.0 - 0.045 / 0.42, 1e-15));
}

TEST(referenceOrenNayar, ZeroRoughnessIsLambertExactly) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int i = 0; i < 20000; ++i) {
    const dvec3 N(g(rng), g(rng), g(rng)), L(g(rng), g(rng), g(rng)), V(g(rng), g(rng), g(rng));
    for (Form f : kForms) ASSERT_EQ(eval(f, N, L, V, 0.0), lambert(N, L));
  }
}

TEST(referenceOrenNayar, LimitAtViewerOrLightAlongNormal) {
  // V -> N (or L -> N): beta -> 0, chi and eps -> 0, the value -> N.L C1 (C1 at L = N),
  // whatever the (undefined) azimuth. The value at the singular point is that limit.
  const double r = 0.5, C1 = 1.0 - 0.5 * 0.25 / 0.58;
  for (const dvec3& n : test::test_normals()) {
    const test::Basis b = test::basis_for(n);
    const double ti = 0.8;
    const dvec3 L = b(sph(ti, 0.0));
    const double limit_v = std::cos(ti) * C1, limit_l = C1 * 1.0;
    for (Form f : kForms) {
      EXPECT_TRUE(rel_near(eval(f, n, L, n, r), limit_v, 1e-9)) << int(f);
      EXPECT_TRUE(rel_near(eval(f, n, n, L, r), limit_l, 1e-9)) << int(f);
      for (double eps : {1e-3, 1e-5, 1e-7, 1e-9, 1e-11}) {
        for (double phi : {0.0, 1.0, 2.5, kPi}) {
          const double v = eval(f, n, L, b(sph(eps, phi)), r);
          EXPECT_LE(std::abs(v - limit_v), 0.5 * eps + 1e-14) << int(f) << " " << eps;
          const double l = eval(f, n, b(sph(eps, phi)), L, r);
          EXPECT_LE(std::abs(l - limit_l), 0.5 * eps + 1e-14) << int(f) << " " << eps;
        }
      }
      // Within 1e-9 relative of the limit once close enough.
      EXPECT_TRUE(rel_near(eval(f, n, L, b(sph(1e-11, 2.0)), r), limit_v, 1e-9));
    }
  }
}

TEST(referenceOrenNayar, TangentNearHalfPiBoundedProducts) {
  // L = V -> horizon, same azimuth: N.L tan(beta) -> 1, the C3 term -> 0, so the value
  // tends to 0.45 r^2/(r^2 + 0.09) (gamma -> 1 in both full forms; qualitative: B).
  const double r = 0.3, k = 0.45 * 0.09 / 0.18;
  for (const dvec3& n : test::test_normals()) {
    const test::Basis b = test::basis_for(n);
    const double th = 0.5 * kPi - 1e-11;
    const dvec3 L = b(sph(th, 1.0));
    for (Form f : kForms) {
      const double v = eval(f, n, L, L, r);
      EXPECT_TRUE(std::isfinite(v));
      EXPECT_TRUE(rel_near(v, k, 1e-9)) << int(f);
    }
  }
  // One angle near pi/2, the other not: against std::tan directly.
  const dvec3 N(0, 0, 1);
  for (double d : {1e-4, 1e-8, 1e-12}) {
    const double ti = 0.5 * kPi - d;
    for (Form f : kForms) {
      EXPECT_TRUE(rel_near(eval(f, N, sph(ti, 0.0), sph(0.5, 2.0), 0.6),
                           expected(ti, 0.5, 2.0, 0.6, f), 1e-6));
      EXPECT_TRUE(rel_near(eval(f, N, sph(0.5, 0.0), sph(ti, 0.3), 0.6),
                           expected(0.5, ti, 0.3, 0.6, f), 1e-6));
    }
  }
}

TEST(referenceOrenNayar, FullFormClampsTheNegativeDip) {
  // r = 1, both angles near pi/2, opposite azimuths: the raw formula is negative
  // (C1 - (6/pi) 0.45/1.09 ~ -0.16 times N.L); the reference returns 0.
  const dvec3 N(0, 0, 1);
  const double th = 0.5 * kPi - 1e-3;
  for (Form f : {Form::Notes, Form::Paper}) {
    EXPECT_LT(expected(th, th, kPi, 1.0, f), 0.0);
    EXPECT_EQ(eval(f, N, sph(th, 0.0), sph(th, kPi), 1.0), 0.0);
  }
  EXPECT_GT(eval(Form::Qualitative, N, sph(th, 0.0), sph(th, kPi), 1.0), 0.0);
}

TEST(referenceOrenNayar, ViewerBelowHorizonIsTreatedAsGrazing) {
  const dvec3 N(0, 0, 1), L = sph(0.7, 0.0);
  for (Form f : kForms) {
    const double above = eval(f, N, L, sph(0.5 * kPi - 1e-12, 2.0), 0.8);
    const double below = eval(f, N, L, sph(0.5 * kPi + 1e-12, 2.0), 0.8);
    EXPECT_NEAR(above, below, 1e-10) << int(f);
    EXPECT_TRUE(test::finite_nonneg(eval(f, N, L, -L, 0.8)));
    EXPECT_TRUE(test::finite_nonneg(eval(f, N, L, -N, 1.0)));
    EXPECT_EQ(eval(f, N, -L, N, 0.5), 0.0);  // light below: 0
  }
}

TEST(referenceOrenNayar, Reciprocity) {
  // The BRDF value / N.L = C1 + chi + eps is symmetric in L and V (alpha, beta, gamma are).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double ti = 1.5 * u(rng), tr = 1.5 * u(rng), pi_ = 6.28 * u(rng), pr = 6.28 * u(rng);
    const double r = u(rng);
    const dvec3 N = glm::normalize(dvec3(0.1, 0.2, 1.0));
    const test::Basis b = test::basis_for(N);
    const dvec3 L = b(sph(ti, pi_)), V = b(sph(tr, pr));
    for (Form f : kForms)
      EXPECT_TRUE(rel_near(eval(f, N, L, V, r) / glm::dot(N, L),
                           eval(f, N, V, L, r) / glm::dot(N, V), 1e-9));
  }
}

}  // namespace
}  // namespace sk::ref
