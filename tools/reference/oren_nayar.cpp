#include "reference/oren_nayar.h"

#include <optional>

#include <algorithm>
#include <cmath>

namespace sk::ref {
namespace {

// Everything the three forms share, for N.L > 0.
struct Geometry {
  double cos_i;            // N.L > 0
  double alpha, beta;      // max / min of theta_i, theta_r (theta_r <= pi/2)
  double comp_beta;        // pi/2 - beta, computed as an angle of its own (no cancellation)
  double cos_alpha;        // min(cos_i, cos_r)
  double nl_tan_beta;      // N.L tan(beta), bounded form
  double nl_tan_half_sum;  // N.L tan((alpha + beta) / 2), bounded form
  double gamma_notes;      // (V - N(V.N)) . (L - N(L.N))
  double cos_dphi;         // normalized projections' dot; 0 where a projection vanishes
};

// Angle between unit N and unit X: acos(N.X) computed as atan2(|N x X|, N.X).
double angle_to(const dvec3& N, const dvec3& X) {
  return std::atan2(glm::length(glm::cross(N, X)), glm::dot(N, X));
}

Geometry geometry(const dvec3& N, const dvec3& L, const dvec3& V, double cos_i_raw) {
  Geometry g;
  g.cos_i = cos_i_raw;  // not clamped at 1: r = 0 must give Lambert's max(0, N.L) bit for bit
  const double cos_v = glm::dot(N, V);
  // Viewer below the horizon: treated as grazing (theta_r = pi/2). atan2 alone would give
  // theta_r = pi - ..., beyond the model's range, where tan((a+b)/2) changes sign.
  const double cos_r = saturate(cos_v);
  const double theta_i = angle_to(N, L);
  const double theta_r = cos_v > 0.0 ? angle_to(N, V) : 0.5 * kPi;
  g.alpha = std::max(theta_i, theta_r);
  g.beta = std::min(theta_i, theta_r);
  // pi/2 - theta = atan2(N.X, |N x X|): at grazing angles 2 beta/pi rounds to 1 in double
  // too, and sin(alpha) - (2 beta/pi)^3 below would be all rounding.
  const double comp_i = std::atan2(cos_i_raw, glm::length(glm::cross(N, L)));
  const double comp_r = cos_v > 0.0 ? std::atan2(cos_v, glm::length(glm::cross(N, V))) : 0.0;
  g.comp_beta = std::max(comp_i, comp_r);
  g.cos_alpha = std::min(g.cos_i, cos_r);

  // beta is the smaller angle, so cos(beta) = max(cos_i, cos_r) >= cos_i > 0: the ratio
  // cos_i / cos(beta) is <= 1 and never divides by a vanishing cosine.
  g.nl_tan_beta = std::sin(g.beta) * (g.cos_i / std::max(g.cos_i, cos_r));
  // tan((a+b)/2) = (sin a + sin b)/(cos a + cos b); the denominator is >= cos_i > 0.
  g.nl_tan_half_sum = (std::sin(theta_i) + std::sin(theta_r)) * (g.cos_i / (g.cos_i + cos_r));

  const dvec3 proj_l = L - N * cos_i_raw;
  const dvec3 proj_v = V - N * cos_v;
  g.gamma_notes = std::clamp(glm::dot(proj_v, proj_l), -1.0, 1.0);  // rounding only
  // A zero projection (V = N or L = N) has no azimuth: normalize_or_zero gives 0 there.
  g.cos_dphi = std::clamp(glm::dot(normalize_or_zero(proj_v), normalize_or_zero(proj_l)),
                          -1.0, 1.0);
  return g;
}

// max(0, N.L) (C1 + chi + eps) for a given gamma (eqs. 30-32 with the notes' coefficients).
double full_model(const Geometry& g, double gamma, double r) {
  const double r2 = r * r;
  const double c1 = 1.0 - 0.5 * r2 / (r2 + 0.33);
  const double k = 0.45 * r2 / (r2 + 0.09);
  // gamma < 0: sin(alpha) - (2 beta/pi)^3 = (1 - (1 - u)^3) - (1 - sin(alpha))
  //   = u (3 - 3u + u^2) - cos(alpha)^2 / (1 + sin(alpha)),  u = 2 (pi/2 - beta) / pi,
  // exact identities that keep the digits as both angles near pi/2.
  const double u = 2.0 * g.comp_beta / kPi;
  const double sin_a = std::sin(g.alpha);
  const double c2 = gamma >= 0.0 ? k * sin_a
                                 : k * (u * (3.0 - u * (3.0 - u)) - g.cos_alpha * g.cos_alpha / (1.0 + sin_a));
  const double ab = 4.0 * g.alpha * g.beta / (kPi * kPi);
  const double c3 = 0.125 * (r2 / (r2 + 0.09)) * ab * ab;
  const double value = g.cos_i * c1                                  // N.L C1
                       + gamma * c2 * g.nl_tan_beta                  // N.L chi
                       + (1.0 - std::abs(gamma)) * c3 * g.nl_tan_half_sum;  // N.L eps
  // The formula dips below 0 near grazing forward scattering for r > ~0.665 (header).
  return std::max(0.0, value);
}

// The angles of a lit point, or nothing when the light is below the horizon (the spec's
// "clamp as in Lambert": the term is 0 there).
std::optional<Geometry> lit_geometry(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in) {
  const dvec3 N = normalize_or_zero(N_in), L = normalize_or_zero(L_in),
              V = normalize_or_zero(V_in);
  const double cos_i = glm::dot(N, L);
  if (!(cos_i > 0.0)) return std::nullopt;
  return geometry(N, L, V, cos_i);
}

}  // namespace

double oren_nayar(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in, double roughness) {
  const std::optional<Geometry> lit = lit_geometry(N_in, L_in, V_in);
  if (!lit) return 0.0;  // light below the horizon
  const Geometry& g = *lit;
  return full_model(g, g.gamma_notes, roughness);
}

double oren_nayar_paper(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in,
                        double roughness) {
  const std::optional<Geometry> lit = lit_geometry(N_in, L_in, V_in);
  if (!lit) return 0.0;  // light below the horizon
  const Geometry& g = *lit;
  return full_model(g, g.cos_dphi, roughness);
}

double oren_nayar_qualitative(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in,
                              double roughness) {
  const std::optional<Geometry> lit = lit_geometry(N_in, L_in, V_in);
  if (!lit) return 0.0;  // light below the horizon
  const Geometry& g = *lit;
  const double r2 = roughness * roughness;
  const double a = 1.0 - 0.5 * r2 / (r2 + 0.33);
  const double b = 0.45 * r2 / (r2 + 0.09);
  return g.cos_i * a + b * std::max(0.0, g.cos_dphi) * std::sin(g.alpha) * g.nl_tan_beta;
}

}  // namespace sk::ref
