// The exact dielectric Fresnel reflectance (reference/fresnel.h) against physics it must obey,
// and Schlick's approximation measured against it: the figures docs/models/fresnel.md quotes.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/fresnel.h"

namespace sk::ref {
namespace {

double f0_of(double eta) { return std::pow((eta - 1.0) / (eta + 1.0), 2.0); }

TEST(fresnelDielectric, NormalIncidenceIsF0) {
  for (double eta : {1.0, 1.33, 1.5, 2.4, 0.5})
    EXPECT_NEAR(fresnel_dielectric(1.0, eta), f0_of(eta), 1e-15) << eta;
}

TEST(fresnelDielectric, GrazingIsOneAndNoInterfaceIsZero) {
  for (double eta : {1.001, 1.33, 1.5, 2.4}) EXPECT_DOUBLE_EQ(fresnel_dielectric(0.0, eta), 1.0) << eta;
  for (double c : {0.01, 0.3, 0.7, 1.0}) EXPECT_NEAR(fresnel_dielectric(c, 1.0), 0.0, 1e-20) << c;  // ct = c to rounding
}

// Brewster's angle: tan(theta_B) = eta, where the p-polarized part vanishes and F is the
// s-polarized half alone: F = r_s^2 / 2 with r_s = (c - eta ct) / (c + eta ct).
TEST(fresnelDielectric, BrewsterAngleLeavesOnlyTheSPart) {
  for (double eta : {1.33, 1.5, 2.4}) {
    const double tb = std::atan(eta), c = std::cos(tb), ct = std::sqrt(1.0 - std::pow(std::sin(tb) / eta, 2.0));
    const double rs = (c - eta * ct) / (c + eta * ct);
    EXPECT_NEAR(fresnel_dielectric(c, eta), 0.5 * rs * rs, 1e-15) << eta;
  }
}

TEST(fresnelDielectric, TotalInternalReflectionPastTheCriticalAngle) {
  const double eta = 1.0 / 1.5, cc = std::sqrt(1.0 - eta * eta);  // from glass into air
  EXPECT_DOUBLE_EQ(fresnel_dielectric(cc * 0.999, eta), 1.0);
  EXPECT_LT(fresnel_dielectric(cc * 1.001, eta), 1.0);
  // The far side of an interface is the inverse interface.
  for (double c : {0.2, 0.5, 0.9}) EXPECT_DOUBLE_EQ(fresnel_dielectric(-c, 1.5), fresnel_dielectric(c, eta)) << c;
}

// Reciprocity of the interface: the reflectance is the same from either side at angles that
// Snell's law pairs (theta_i outside, theta_t inside).
TEST(fresnelDielectric, EqualFromBothSidesAtSnellPairedAngles) {
  for (double eta : {1.33, 1.5, 2.4})
    for (double ci : {0.1, 0.4, 0.8}) {
      const double ct = std::sqrt(1.0 - (1.0 - ci * ci) / (eta * eta));
      EXPECT_NEAR(fresnel_dielectric(ci, eta), fresnel_dielectric(ct, 1.0 / eta), 1e-14) << eta << " " << ci;
    }
}

TEST(fresnelDielectric, F0FormMatchesTheEtaForm) {
  for (double eta : {1.33, 1.5, 2.4})
    for (double c : {0.0, 0.2, 0.6, 1.0})
      EXPECT_NEAR(fresnel_dielectric_f0(c, f0_of(eta)), fresnel_dielectric(c, eta), 1e-13) << eta << " " << c;
  EXPECT_EQ(fresnel_dielectric_f0(0.5, 1.0), 1.0);
}

// Schlick's error against the exact form over cos_theta in [0, 1] (1e6 + 1 points), with
// F0 = ((eta - 1)/(eta + 1))^2: the table in docs/models/fresnel.md. The approximation is
// exact at both ends and worst at mid-grazing angles.
struct SchlickError {
  double max_abs, at_abs, max_rel, at_rel;
};

SchlickError schlick_error(double eta) {
  SchlickError e{0, 0, 0, 0};
  const int n = 1000000;
  for (int i = 0; i <= n; ++i) {
    const double c = static_cast<double>(i) / n;
    const double exact = fresnel_dielectric(c, eta), approx = schlick(c, f0_of(eta));
    const double a = std::fabs(approx - exact), r = a / exact;
    if (a > e.max_abs) e = {a, c, e.max_rel, e.at_rel};
    if (r > e.max_rel) e.max_rel = r, e.at_rel = c;
  }
  return e;
}

TEST(fresnelSchlick, ErrorAgainstTheExactFormAsDocumented) {
  struct Row {
    double eta, max_abs, at_abs, max_rel, at_rel;
  };
  // Values printed by this test (rounded to 3 digits) and quoted in docs/models/fresnel.md.
  const Row rows[] = {
      {1.33, 5.992e-2, 0.1082, 0.2266, 0.6277},
      {1.5, 3.569e-2, 0.0876, 0.2324, 0.5658},
      {2.4, 7.404e-2, 0.0952, 0.1359, 0.1399},
  };
  for (const Row& row : rows) {
    SchlickError e = schlick_error(row.eta);
    std::printf("eta %.2f: F0 %.5f, max |Schlick - exact| %.3e at cos %.4f (angle %.1f deg), max relative %.3e at cos %.4f (%.1f deg)\n",
                row.eta, f0_of(row.eta), e.max_abs, e.at_abs, std::acos(e.at_abs) * 180 / M_PI, e.max_rel, e.at_rel,
                std::acos(e.at_rel) * 180 / M_PI);
    EXPECT_NEAR(e.max_abs, row.max_abs, 5e-3 * row.max_abs) << row.eta;
    EXPECT_NEAR(e.at_abs, row.at_abs, 1e-3) << row.eta;
    EXPECT_NEAR(e.max_rel, row.max_rel, 5e-3 * row.max_rel) << row.eta;
    EXPECT_NEAR(e.at_rel, row.at_rel, 1e-3) << row.eta;
  }
}

}  // namespace
}  // namespace sk::ref
