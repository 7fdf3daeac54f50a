// common.h: guarded math, normalization, and the tangent frame.
#include <random>

#include "reference/common.h"
#include "test_util.h"

namespace sk::ref {
namespace {

using test::rel_near;

TEST(referenceCommon, SafeAcosAndSqrtClampRoundedArguments) {
  EXPECT_EQ(safe_acos(1.0 + 1e-15), 0.0);
  EXPECT_EQ(safe_acos(-1.0 - 1e-15), kPi);
  EXPECT_TRUE(rel_near(safe_acos(0.5), kPi / 3.0, 1e-15));
  EXPECT_EQ(safe_sqrt(-1e-17), 0.0);
  EXPECT_EQ(safe_sqrt(4.0), 2.0);
  EXPECT_EQ(sin_from_cos(1.0 + 1e-15), 0.0);
}

TEST(referenceCommon, SmoothstepMatchesGlsl) {
  EXPECT_EQ(smoothstep(0.9, 1.0, 0.5), 0.0);
  EXPECT_EQ(smoothstep(0.9, 1.0, 1.0), 1.0);
  EXPECT_TRUE(rel_near(smoothstep(0.9, 1.0, 0.95), 0.5, 1e-12));
  EXPECT_TRUE(rel_near(smoothstep(0.0, 2.0, 0.5), 0.25 * 0.25 * (3.0 - 0.5), 1e-15));
}

TEST(referenceCommon, NormalizeOrZeroHandlesZeroTinyAndHuge) {
  EXPECT_EQ(normalize_or_zero(dvec3(0.0)), dvec3(0.0));
  EXPECT_EQ(normalize_or_zero(dvec3(4.9e-324, 0, 0)), dvec3(1, 0, 0));
  const dvec3 h = normalize_or_zero(dvec3(1e300, -1e300, 0));
  EXPECT_TRUE(rel_near(h.x, 1.0 / std::sqrt(2.0), 1e-15));
  EXPECT_TRUE(rel_near(h.y, -1.0 / std::sqrt(2.0), 1e-15));
  const dvec3 t = normalize_or_zero(dvec3(1e-200, 2e-200, 2e-200));
  EXPECT_TRUE(rel_near(t.x, 1.0 / 3.0, 1e-15));
  EXPECT_TRUE(rel_near(t.z, 2.0 / 3.0, 1e-15));
}

TEST(referenceCommon, HalfVectorAndReflect) {
  EXPECT_EQ(half_vector(dvec3(0, 0, 1), dvec3(0, 0, -1)), dvec3(0.0));  // L = -V
  const dvec3 H = half_vector(dvec3(1, 0, 0), dvec3(0, 1, 0));
  EXPECT_TRUE(rel_near(H.x, std::sqrt(0.5), 1e-15));
  const dvec3 R = reflect_about(test::sph(0.3, 0.0), dvec3(0, 0, 1));
  EXPECT_TRUE(rel_near(R.x, -std::sin(0.3), 1e-15));
  EXPECT_TRUE(rel_near(R.z, std::cos(0.3), 1e-15));
}

void expect_orthonormal(const dvec3& N, const Frame& f, double tol) {
  ASSERT_TRUE(std::isfinite(f.t1.x + f.t1.y + f.t1.z + f.t2.x + f.t2.y + f.t2.z));
  EXPECT_NEAR(glm::length(f.t1), 1.0, tol);
  EXPECT_NEAR(glm::length(f.t2), 1.0, tol);
  EXPECT_NEAR(glm::dot(f.t1, f.t2), 0.0, tol);
  EXPECT_NEAR(glm::dot(f.t1, N), 0.0, tol);
  EXPECT_NEAR(glm::dot(f.t2, N), 0.0, tol);
  EXPECT_NEAR(glm::length(glm::cross(f.t1, f.t2) - N), 0.0, tol);  // right-handed
}

// The singular point N* documented in common.h (and its antipode).
const dvec3 kSingular = glm::normalize(dvec3(0.9345585933296923, 0.3558092686168068, 0.0));

TEST(referenceFrame, LecturesFrameWhereNxAtMostThreshold) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    const dvec3 N = normalize_or_zero(dvec3(u(rng), u(rng), u(rng)));
    if (std::abs(N.x) > kFrameBlendStart) continue;
    const dvec3 t1 = glm::normalize(glm::cross(N, dvec3(1, 0, 0)));  // the lecture's
    const Frame f = tangent_frame(N);
    EXPECT_LT(glm::length(f.t1 - t1), 1e-15);
    EXPECT_LT(glm::length(f.t2 - glm::cross(N, t1)), 1e-15);
    ++checked;
  }
  EXPECT_GT(checked, 10000);
}

TEST(referenceFrame, OrthonormalOnDenseSphereAndAtSpecialNormals) {
  for (const dvec3& N : test::sphere_points(40000)) expect_orthonormal(N, tangent_frame(N), 1e-12);
  for (const dvec3& N : {dvec3(1, 0, 0), dvec3(-1, 0, 0), dvec3(0, 1, 0), dvec3(0, -1, 0),
                         dvec3(0, 0, 1), dvec3(0, 0, -1), kSingular, -kSingular})
    expect_orthonormal(N, tangent_frame(N), 1e-12);
}

TEST(referenceFrame, ValuesAtPlusMinusX) {
  const Frame p = tangent_frame(dvec3(1, 0, 0)), m = tangent_frame(dvec3(-1, 0, 0));
  EXPECT_LT(glm::length(p.t1 - dvec3(0, 0, 1)), 1e-15);
  EXPECT_LT(glm::length(p.t2 - dvec3(0, -1, 0)), 1e-15);
  EXPECT_LT(glm::length(m.t1 - dvec3(0, 0, -1)), 1e-15);
  EXPECT_LT(glm::length(m.t2 - dvec3(0, -1, 0)), 1e-15);
}

TEST(referenceFrame, ContinuousAroundPlusMinusX) {
  for (double sign : {1.0, -1.0}) {
    const dvec3 X(sign, 0, 0);
    const Frame f0 = tangent_frame(X);
    for (double eps : {1e-12, 1e-9, 1e-6, 1e-3}) {
      for (int k = 0; k < 64; ++k) {
        const double psi = 2.0 * kPi * k / 64;
        const dvec3 N = glm::normalize(X + eps * dvec3(0, std::cos(psi), std::sin(psi)));
        const Frame f = tangent_frame(N);
        EXPECT_LT(glm::length(f.t1 - f0.t1), 4.0 * eps + 1e-15) << sign << " " << eps << " " << psi;
        EXPECT_LT(glm::length(f.t2 - f0.t2), 4.0 * eps + 1e-15);
      }
    }
    // Paths straight through +-x in many
    // directions: neighbouring normals give neighbouring frames.
    for (int k = 0; k < 16; ++k) {
      const double psi = kPi * k / 16;
      const dvec3 dir(0, std::cos(psi), std::sin(psi));
      const double step = 1e-4;
      Frame prev = tangent_frame(glm::normalize(X - 0.3 * dir));  // 16.7 deg: short of N*
      for (double s = -0.3 + step; s <= 0.3; s += step) {
        const Frame f = tangent_frame(glm::normalize(X + s * dir));
        EXPECT_LT(glm::length(f.t1 - prev.t1), 50.0 * step) << "psi " << psi << " s " << s;
        EXPECT_LT(glm::length(f.t2 - prev.t2), 50.0 * step);
        prev = f;
      }
    }
  }
}

TEST(referenceFrame, ContinuousEverywhereAwayFromTheDocumentedSingularity) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  const double delta = 1e-7;
  for (int i = 0; i < 100000; ++i) {
    const dvec3 N = glm::normalize(dvec3(g(rng), g(rng), g(rng)));
    const double away = std::min(glm::length(N - kSingular), glm::length(N + kSingular));
    if (away < 0.02) continue;
    const dvec3 M = glm::normalize(N + delta * dvec3(g(rng), g(rng), g(rng)));
    const Frame a = tangent_frame(N), b = tangent_frame(M);
    EXPECT_LT(glm::length(a.t1 - b.t1), 1e-3) << N.x << " " << N.y << " " << N.z;
  }
}

TEST(referenceFrame, SingularityIsWhereDocumented) {
  // Around N* the frame turns once: opposite sides of N* give (nearly) opposite t1.
  const dvec3 side(-kSingular.y, kSingular.x, 0.0);  // in the xy plane, normal to N*
  const Frame a = tangent_frame(glm::normalize(kSingular + 1e-6 * side));
  const Frame b = tangent_frame(glm::normalize(kSingular - 1e-6 * side));
  EXPECT_GT(glm::length(a.t1 - b.t1), 1.9);
  // The blended axis is parallel to N* there: w / (1 - w) = N*.y / N*.x.
  const double w = smoothstep(kFrameBlendStart, 1.0, kSingular.x);
  EXPECT_NEAR(w / (1.0 - w), kSingular.y / kSingular.x, 1e-9);
  EXPECT_NEAR(std::acos(kSingular.x) * 180.0 / kPi, 20.84, 0.01);
}

TEST(referenceFrame, CallerSuppliedTangentIsGramSchmidted) {
  const dvec3 N(0, 0, 1);
  const Frame f = tangent_frame(N, dvec3(1, 1, 1));
  EXPECT_LT(glm::length(f.t1 - glm::normalize(dvec3(1, 1, 0))), 1e-15);
  EXPECT_LT(glm::length(f.t2 - glm::normalize(dvec3(-1, 1, 0))), 1e-15);
  // Unnormalized inputs are fine.
  const Frame g = tangent_frame(dvec3(0, 0, 5), dvec3(0, 3, 0));
  EXPECT_LT(glm::length(g.t1 - dvec3(0, 1, 0)), 1e-15);
  // A tangent along N or zero falls back to the default frame.
  const dvec3 M = glm::normalize(dvec3(0.2, 0.3, 0.9));
  for (const dvec3& t : {M, -2.0 * M, dvec3(0.0)}) {
    const Frame h = tangent_frame(M, t), d = tangent_frame(M);
    EXPECT_EQ(h.t1, d.t1);
    EXPECT_EQ(h.t2, d.t2);
  }
  for (const dvec3& N2 : test::sphere_points(2000))
    expect_orthonormal(N2, tangent_frame(N2, dvec3(0.3, -0.7, 0.2)), 1e-12);
}

}  // namespace
}  // namespace sk::ref
