// The quadrature of `shadekit albedo` (docs/albedo.md): the directional albedo
//   rho(V) = integral over the hemisphere N.L > 0 of f(N, L, V) d omega_L
// with N = (0, 0, 1), V = (sin theta_v, 0, cos theta_v), in polar coordinates (theta', phi)
// around the mirror direction R = reflect(-V, N) = (-sin theta_v, 0, cos theta_v), where every
// lobe of the package peaks:
//   L(theta', phi) = cos theta' R + sin theta' T(phi),  T = cos phi T1 + sin phi T2,
//   T1 = (cos theta_v, 0, sin theta_v), T2 = (0, 1, 0),  d omega = sin theta' d theta' d phi.
// Seen from R, the horizon N.L = 0 lies at theta' = theta_h(phi) = atan2(cos theta_v,
// -sin theta_v cos phi) in (0, pi) for every phi (R is above the horizon), so the hemisphere is
// exactly {theta' < theta_h(phi)}: the rule never straddles the horizon, where the integrand
// jumps or kinks.
// - Radial, in two pieces split at theta' = pi/2, where Phong's max(0, R.V) cuts its lobe
//   (R.V = cos theta' for Phong's reflected vector, so the cut is a node line, not a jump
//   inside a cell): theta' = a t^2 on [0, a], a = min(theta_h, pi/2), t by Gauss-Legendre
//   (n_t nodes; t^2 spacing puts nodes near R, where the sharpest lobes live: Phong s = 10^4
//   is 0.01 rad wide); where theta_h > pi/2, theta' = pi/2 + (theta_h - pi/2) u on the rest,
//   u by Gauss-Legendre (n_t / 2 nodes).
// - Azimuth: phi = psi - sin(4 psi)/4, psi in [0, 2 pi) by the midpoint rule (n_phi nodes):
//   a smooth periodic map, so the rule stays spectrally accurate for smooth periodic
//   integrands, that puts nodes densely near phi = 0, pi/2, pi, 3 pi/2: at grazing theta_v the
//   horizon turns (theta_h from ~cos theta_v to ~pi) within ~cos theta_v around phi = +-pi/2,
//   and the microfacet lobes squeeze to a width ~cos theta_v around phi = 0, pi.
// --nodes N runs three rules (n_t, n_phi): guard (N/2, 2N), coarse (N, 4N), fine (2N, 8N).
// The fine value is the result; its error is estimated as
//   max(|fine - coarse|, |coarse - guard| / 4)
// |fine - coarse| alone is far above the error where the integrand is smooth (the rule then
// converges spectrally); where it has kinks (Cook-Torrance's min() in G, Oren-Nayar's max/min)
// the rule converges as N^-2 only and erratically, and the second term (the fine rule's error
// if the coarse-to-fine step gained only N^-2) covers the steps where the two happen to agree.
#pragma once
#include <functional>
#include <vector>

#include "reference/common.h"

namespace sk::albedo {

using glm::dvec3;

struct Rule {
  int n_t = 0, n_phi = 0;
  // Inner radial nodes: x = t^2 (theta' = a x) and the weight 2 t w_GL (d theta' = a dx).
  std::vector<double> x, wx;
  // Outer radial nodes (n_t / 2): u and w_GL (theta' = pi/2 + (theta_h - pi/2) u).
  std::vector<double> u, wu;
  // Azimuthal nodes: cos phi, sin phi and the weight (2 pi / n_phi) (1 - cos 4 psi).
  std::vector<double> cos_phi, sin_phi, w_phi;
};

// Gauss-Legendre nodes and weights on [0, 1], ascending (Newton on P_n, double).
void gauss_legendre01(int n, std::vector<double>* nodes, std::vector<double>* weights);

Rule make_rule(int n_t, int n_phi);
inline constexpr int kPhiPerT = 4;   // n_phi = 4 n_t
Rule guard_rule(int nodes);           // (N/2, 2N)
Rule coarse_rule(int nodes);          // (N, 4N)
Rule fine_rule(int nodes);            // (2N, 8N)
// The quadrature error estimate of the fine value from the three.
double error_estimate(double guard, double coarse, double fine);

// theta_h: the angle from R to the horizon in the direction phi (cos theta_v > 0).
double horizon_angle(double cos_v, double sin_v, double cos_phi);

// The rule applied in double to f(L) at theta_v (radians, in [0, pi/2)).
double integrate(const Rule& rule, double theta_v, const std::function<double(const dvec3& L)>& f);

}  // namespace sk::albedo
