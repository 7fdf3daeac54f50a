// Helpers shared by the reference tests: directions from angles, an independent local
// basis, relative comparisons and sphere samples.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "reference/common.h"

namespace sk::ref::test {

// Direction at polar angle theta from +z and azimuth phi from +x, in a z-up local frame.
inline dvec3 sph(double theta, double phi) {
  return dvec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
               std::cos(theta));
}

// An orthonormal basis (u, v, n) built here independently of the library's frames:
// u from the world axis least aligned with n.
struct Basis {
  dvec3 u, v, n;
  dvec3 operator()(const dvec3& local) const { return local.x * u + local.y * v + local.z * n; }
};

inline Basis basis_for(const dvec3& n_in) {
  const dvec3 n = n_in / std::sqrt(glm::dot(n_in, n_in));
  const dvec3 ax = std::abs(n.x) < 0.57 ? dvec3(1, 0, 0)
                   : std::abs(n.y) < 0.57 ? dvec3(0, 1, 0)
                                          : dvec3(0, 0, 1);
  dvec3 u = ax - n * glm::dot(n, ax);
  u /= std::sqrt(glm::dot(u, u));
  return {u, glm::cross(n, u), n};
}

// A few normals of varied orientation (none on an axis but the explicit ones).
inline std::vector<dvec3> test_normals() {
  return {dvec3(0, 0, 1),
          glm::normalize(dvec3(0.3, -0.5, 0.81)),
          glm::normalize(dvec3(-2, 1, 3)),
          glm::normalize(dvec3(0.1, 0.9, -0.4))};
}

// |a - b| <= tol * max(|a|, |b|), or both below tol absolutely.
inline ::testing::AssertionResult rel_near(double a, double b, double tol) {
  const double scale = std::max({std::abs(a), std::abs(b), 1e-300});
  if (std::abs(a - b) <= tol * scale || std::abs(a - b) <= tol * 1e-12)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b << " (rel "
                                       << std::abs(a - b) / scale << " > " << tol << ")";
}

// `count` random triples of unit vectors (N, L, V), each the normalized (x, y, z) of three
// standard normal draws from a std::mt19937 seeded with `seed`: each(N, L, V) for every one.
template <typename Each>
void for_random_triples(unsigned seed, int count, Each each) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  for (int i = 0; i < count; ++i) {
    const dvec3 N = glm::normalize(dvec3(g(rng), g(rng), g(rng)));
    const dvec3 L = glm::normalize(dvec3(g(rng), g(rng), g(rng)));
    const dvec3 V = glm::normalize(dvec3(g(rng), g(rng), g(rng)));
    each(N, L, V);
  }
}

inline bool finite_nonneg(double x) { return std::isfinite(x) && x >= 0.0; }

// n points spread evenly over the sphere (Fibonacci lattice).
inline std::vector<dvec3> sphere_points(int n) {
  std::vector<dvec3> pts;
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    pts.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return pts;
}

}  // namespace sk::ref::test
