#include "reference/ward.h"

#include <algorithm>
#include <cmath>

namespace sk::ref {
namespace {

// The pieces both forms share, for N.L > 0 and N.V > 0.
struct WardGeometry {
  dvec3 H;
  double cos_h2;       // (N.H)^2
  double cosine_term;  // max(0,N.L) / sqrt((N.L)(N.V)) = sqrt(N.L) / sqrt(N.V)
};

WardGeometry geometry(const dvec3& N, const dvec3& L, const dvec3& V, double cos_l,
                      double cos_v) {
  WardGeometry g;
  g.H = half_vector(L, V);
  const double cos_h = std::min(glm::dot(N, g.H), 1.0);  // rounding above 1 cut
  g.cos_h2 = cos_h * cos_h;
  g.cosine_term = std::sqrt(cos_l) / std::sqrt(cos_v);
  return g;
}

}  // namespace

double ward(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in, double roughness) {
  const dvec3 N = normalize_or_zero(N_in), L = normalize_or_zero(L_in),
              V = normalize_or_zero(V_in);
  const double cos_l = glm::dot(N, L), cos_v = glm::dot(N, V);
  if (!(cos_l > 0.0) || !(cos_v > 0.0)) return 0.0;  // light or viewer below the horizon
  const WardGeometry g = geometry(N, L, V, cos_l, cos_v);
  if (!(g.cos_h2 > 0.0)) return 0.0;  // N.H -> 0: exp(-inf) = 0, avoid inf/0
  const double r = std::max(roughness, kMinRoughness);  // r = 0 is a Dirac delta
  const double tan2 = std::max(0.0, (1.0 - g.cos_h2) / g.cos_h2);
  return g.cosine_term * std::exp(-tan2 / (r * r)) / (4.0 * kPi * r * r);
}

double ward_anisotropic(const dvec3& N_in, const dvec3& L_in, const dvec3& V_in,
                        const dvec3& X_in, const dvec3& Y_in, double ax, double ay) {
  const dvec3 N = normalize_or_zero(N_in), L = normalize_or_zero(L_in),
              V = normalize_or_zero(V_in);
  const double cos_l = glm::dot(N, L), cos_v = glm::dot(N, V);
  if (!(cos_l > 0.0) || !(cos_v > 0.0)) return 0.0;  // light or viewer below the horizon
  const WardGeometry g = geometry(N, L, V, cos_l, cos_v);
  if (!(g.cos_h2 > 0.0)) return 0.0;  // N.H -> 0: exp(-inf) = 0, avoid x/0
  const double rx = std::max(ax, kMinRoughness), ry = std::max(ay, kMinRoughness);
  const double hx = glm::dot(g.H, normalize_or_zero(X_in)) / rx;
  const double hy = glm::dot(g.H, normalize_or_zero(Y_in)) / ry;
  return g.cosine_term * std::exp(-(hx * hx + hy * hy) / g.cos_h2) / (4.0 * kPi * rx * ry);
}

}  // namespace sk::ref
