#include "bench/peer_references.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace sk {

namespace {

using V3 = std::array<double, 3>;
constexpr double kPi = 3.14159265358979323846;

V3 vec(const double* a) { return {a[0], a[1], a[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 scale(const V3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
V3 normalize(const V3& a) { return scale(a, 1.0 / std::sqrt(dot(a, a))); }  // GLSL: 0 -> NaN
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double step0(double x) { return x >= 0.0 ? 1.0 : 0.0; }  // step(0.0, x)
double mix(double a, double b, double t) { return a * (1 - t) + b * t; }
double clamp01(double x) { return std::min(1.0, std::max(0.0, x)); }

// glsl-specular-beckmann/distribution.glsl and lygia lighting/common/beckmann.glsl (same code).
double beckmann_distribution(double x, double roughness) {
  double NdotH = std::max(x, 0.0001);
  double cos2 = NdotH * NdotH;
  double tan2 = (cos2 - 1.0) / cos2;
  double r2 = roughness * roughness;
  return std::exp(tan2 / r2) / (kPi * r2 * cos2 * cos2);
}

// glsl-diffuse-oren-nayar (albedo = 1: the adapter's argument) and lygia's diffuseOrenNayar:
// the same s/t form; stackgl has A = 1 + s2 (albedo/(s2+0.13) + 0.5/(s2+0.33)) and a factor
// albedo/pi, lygia A = 1 + s2 (1/(s2+0.13) + 0.5/(s2+0.33)) without 1/pi.
double oren_nayar_st(const double* a, double albedo, bool over_pi) {
  V3 N = vec(a), L = vec(a + 3), V = vec(a + 6);
  double roughness = a[9];
  double LdotV = dot(L, V), NdotL = dot(L, N), NdotV = dot(N, V);
  double s = LdotV - NdotL * NdotV;
  double t = mix(1.0, std::max(NdotL, NdotV), step0(s));
  double s2 = roughness * roughness;
  double A = 1.0 + s2 * (albedo / (s2 + 0.13) + 0.5 / (s2 + 0.33));
  double B = 0.45 * s2 / (s2 + 0.09);
  double v = std::max(0.0, NdotL) * (A + B * s / t);
  return over_pi ? albedo * v / 3.14159265 : v;
}

double phong_peer(const double* a) {  // both: pow(max(0, V . (2 (N.L) N - L)), s), no N.L gate
  V3 N = vec(a), L = vec(a + 3), V = vec(a + 6);
  V3 R = add(scale(N, 2.0 * dot(N, L)), scale(L, -1.0));
  return std::pow(std::max(0.0, dot(V, R)), a[9]);
}

double blinn_peer(const double* a) {  // both: pow(max(0, N . normalize(L + V)), s), no N.L gate
  V3 N = vec(a), L = vec(a + 3), V = vec(a + 6);
  return std::pow(std::max(0.0, dot(N, normalize(add(L, V)))), a[9]);
}

double beckmann_peer(const double* a) {
  V3 N = vec(a), L = vec(a + 3), V = vec(a + 6);
  return beckmann_distribution(dot(N, normalize(add(L, V))), a[9]);
}

// glsl-specular-cook-torrance 2.0.1 with the adapter's fresnel exponent 5 (F = (1 - N.V)^5).
double stackgl_cook_torrance(const double* a) {
  V3 N = vec(a), L = vec(a + 3), V = vec(a + 6);
  double roughness = a[9];
  double VdotN = std::max(dot(V, N), 0.0), LdotN = std::max(dot(L, N), 0.0);
  V3 H = normalize(add(L, V));
  double NdotH = std::max(dot(N, H), 0.0);
  double VdotH = std::max(dot(V, H), 0.000001), LdotH = std::max(dot(L, H), 0.000001);
  double G1 = 2.0 * NdotH * VdotN / VdotH, G2 = 2.0 * NdotH * LdotN / LdotH;
  double G = std::min(1.0, std::min(G1, G2));
  double D = beckmann_distribution(NdotH, roughness);
  double F = std::pow(1.0 - VdotN, 5.0);
  return G * F * D / std::max(3.14159265 * VdotN, 0.000001);
}

// lygia specularCookTorrance (desktop path): GGX D * Smith-GGX correlated visibility *
// Schlick F(L.H) with f90 = saturate(dot(f0, vec3(16.5))); f0 = vec3(F0), result .x; NoV, NoL,
// NoH as raw dot products (lygia's shadingData), roughness as linearRoughness.
double lygia_cook_torrance(const double* a) {
  V3 N = vec(a), L = vec(a + 3), V = vec(a + 6);
  double r = a[9], F0 = a[10];
  V3 H = normalize(add(L, V));
  double NoV = dot(N, V), NoL = dot(N, L), NoH = dot(N, H);
  double LoH = clamp01(dot(L, H));
  double one_minus = 1.0 - NoH * NoH;
  double aa = NoH * r;
  double k = r / (one_minus + aa * aa);
  double D = k * k / kPi;
  double a2 = r * r;
  double lv = NoL * std::sqrt((NoV - a2 * NoV) * NoV + a2);
  double ll = NoV * std::sqrt((NoL - a2 * NoL) * NoL + a2);
  double Vis = 0.5 / (lv + ll);
  double f90 = clamp01(3.0 * F0 * 16.5);
  double f = std::pow(1.0 - LoH, 5.0);
  double F = f + F0 * (f90 - f);
  return D * Vis * F;
}

// lygia specularWard (anisotropic): the fibre frame from X, Y = normalize(cross(N, X)) (the
// adapter's Y is not used), exp(-2 ((X.H/ax)^2 + (Y.H/ay)^2) / (1 + N.H)).
double lygia_ward(const double* a) {
  V3 N = vec(a), L = vec(a + 3), V = vec(a + 6), X = vec(a + 9);
  double ax = a[15], ay = a[16];
  double NdotL = dot(N, L), NdotR = dot(N, V);
  V3 fx = normalize(X), fy = normalize(cross(N, X));
  if (NdotL < 0.0 || NdotR < 0.0) return 0.0;
  V3 H = normalize(add(L, V));
  double NdotH = dot(N, H), XdotH = dot(fx, H), YdotH = dot(fy, H);
  double coeff = std::sqrt(NdotL / NdotR) / (12.5663706144 * ax * ay);
  double theta = (std::pow(XdotH / ax, 2.0) + std::pow(YdotH / ay, 2.0)) / (1.0 + NdotH);
  return coeff * std::exp(-2.0 * theta);
}

double lambert_peer(const double* a) { return std::max(0.0, dot(vec(a), vec(a + 3))); }

}  // namespace

RefEval peer_reference(const std::string& name) {
  static const std::map<std::string, double (*)(const double*)> table = {
      {"stackgl_lambert", lambert_peer},
      {"stackgl_oren_nayar", [](const double* a) { return oren_nayar_st(a, 1.0, true); }},
      {"stackgl_phong", phong_peer},
      {"stackgl_blinn_phong", blinn_peer},
      {"stackgl_beckmann", beckmann_peer},
      {"stackgl_cook_torrance", stackgl_cook_torrance},
      {"lygia_lambert", lambert_peer},
      {"lygia_oren_nayar", [](const double* a) { return oren_nayar_st(a, 1.0, false); }},
      {"lygia_phong", phong_peer},
      {"lygia_blinn_phong", blinn_peer},
      {"lygia_beckmann", beckmann_peer},
      {"lygia_ward", lygia_ward},
      {"lygia_cook_torrance", lygia_cook_torrance},
  };
  auto it = table.find(name);
  if (it == table.end()) return nullptr;
  auto f = it->second;
  return [f](const double* a, double* r) { r[0] = f(a); };
}

}  // namespace sk
