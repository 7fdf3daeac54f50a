#include "albedo/quadrature.h"

#include <algorithm>
#include <cmath>

namespace sk::albedo {

void gauss_legendre01(int n, std::vector<double>* nodes, std::vector<double>* weights) {
  nodes->assign(static_cast<std::size_t>(n), 0.0);
  weights->assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    // Root i of P_n in (-1, 1), descending, from Tricomi's first guess; Newton in double.
    double z = std::cos(ref::kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::fabs(dz) < 1e-16) break;
    }
    const double w = 2.0 / ((1.0 - z * z) * dp * dp);
    // Map z in (-1, 1) to [0, 1]: the pair (-z, z) -> (1 - z)/2, (1 + z)/2.
    const auto lo = static_cast<std::size_t>(i), hi = static_cast<std::size_t>(n - 1 - i);
    (*nodes)[lo] = 0.5 * (1.0 - z);
    (*nodes)[hi] = 0.5 * (1.0 + z);
    (*weights)[lo] = (*weights)[hi] = 0.5 * w;
  }
}

Rule make_rule(int n_t, int n_phi) {
  Rule r;
  r.n_t = n_t;
  r.n_phi = n_phi;
  std::vector<double> t, w;
  gauss_legendre01(n_t, &t, &w);
  for (int i = 0; i < n_t; ++i) {
    const auto k = static_cast<std::size_t>(i);
    r.x.push_back(t[k] * t[k]);
    r.wx.push_back(2.0 * t[k] * w[k]);
  }
  gauss_legendre01(std::max(1, n_t / 2), &r.u, &r.wu);
  const double h = 2.0 * ref::kPi / n_phi;
  for (int j = 0; j < n_phi; ++j) {
    const double psi = (j + 0.5) * h;
    const double phi = psi - 0.25 * std::sin(4.0 * psi);
    const double s2 = std::sin(2.0 * psi);
    r.cos_phi.push_back(std::cos(phi));
    r.sin_phi.push_back(std::sin(phi));
    r.w_phi.push_back(h * 2.0 * s2 * s2);  // h (1 - cos 4 psi), no cancellation near psi = 0
  }
  return r;
}

Rule guard_rule(int nodes) { return make_rule(nodes / 2, kPhiPerT * (nodes / 2)); }
Rule coarse_rule(int nodes) { return make_rule(nodes, kPhiPerT * nodes); }
Rule fine_rule(int nodes) { return make_rule(2 * nodes, 2 * kPhiPerT * nodes); }

double error_estimate(double guard, double coarse, double fine) {
  return std::max(std::fabs(fine - coarse), 0.25 * std::fabs(coarse - guard));
}

double horizon_angle(double cos_v, double sin_v, double cos_phi) {
  // N.L = cos theta' cos_v + sin theta' sin_v cos_phi = 0 at theta' = atan2(cos_v, -sin_v cos_phi).
  return std::atan2(cos_v, -sin_v * cos_phi);
}

double integrate(const Rule& rule, double theta_v, const std::function<double(const dvec3& L)>& f) {
  const double c = std::cos(theta_v), s = std::sin(theta_v);
  const dvec3 R(-s, 0.0, c);
  double sum = 0.0;
  for (std::size_t j = 0; j < rule.cos_phi.size(); ++j) {
    const dvec3 T(c * rule.cos_phi[j], rule.sin_phi[j], s * rule.cos_phi[j]);
    const double th = horizon_angle(c, s, rule.cos_phi[j]);
    // Split at pi/2 where the horizon lies beyond it: towards V (sin theta_v cos phi > 0).
    const bool split = s * rule.cos_phi[j] > 0.0;
    const double a = split ? 0.5 * ref::kPi : th, b = split ? std::max(th - 0.5 * ref::kPi, 0.0) : 0.0;
    double inner = 0.0, outer = 0.0;
    for (std::size_t i = 0; i < rule.x.size(); ++i) {
      const double t = a * rule.x[i];
      inner += f(std::cos(t) * R + std::sin(t) * T) * std::sin(t) * rule.wx[i];
    }
    for (std::size_t i = 0; split && i < rule.u.size(); ++i) {
      const double t = 0.5 * ref::kPi + b * rule.u[i];
      outer += f(std::cos(t) * R + std::sin(t) * T) * std::sin(t) * rule.wu[i];
    }
    sum += (inner * a + outer * b) * rule.w_phi[j];
  }
  return sum;
}

}  // namespace sk::albedo
