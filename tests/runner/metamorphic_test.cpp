// The runner's metamorphic transforms and their verdict (run/metamorphic.h): what each
// transform keeps, that it is deterministic, and the bound's special values.
#include <gtest/gtest.h>

#include <cmath>

#include "run/metamorphic.h"

namespace sk {
namespace {

FunctionSig nlv_sig() {
  FunctionSig fn;
  fn.name = "sk_oren_nayar";
  fn.result = {'f', 1};
  fn.params = {{"N", {'f', 3}, false}, {"L", {'f', 3}, false}, {"V", {'f', 3}, false}, {"roughness", {'f', 1}, false}};
  return fn;
}

double dot3(const float* a, const float* b) {
  return static_cast<double>(a[0]) * b[0] + static_cast<double>(a[1]) * b[1] + static_cast<double>(a[2]) * b[2];
}

// Two cases with unit vectors rounded to float.
std::vector<float> two_cases() {
  const double s = 1 / std::sqrt(14.0);
  return {static_cast<float>(s), static_cast<float>(2 * s), static_cast<float>(3 * s), 0.6f, 0.0f, 0.8f,
          0.0f, 0.6f, 0.8f, 0.5f,
          0.0f, 0.0f, 1.0f, 0.28f, 0.96f, 0.0f, -0.6f, 0.0f, 0.8f, 0.25f};
}

TEST(runnerMetamorphic, Names) {
  for (const char* p : {"swap", "swap_brdf", "rotation_about_n", "mirror", "mirror_tangent", "normalization"})
    EXPECT_TRUE(is_metamorphic(p)) << p;
  EXPECT_FALSE(is_metamorphic("reciprocity"));  // the older abs/rel form, judged elsewhere
  EXPECT_FALSE(is_metamorphic("rotation"));
}

// Rotation and mirror keep N, the scalars, every cosine with N and the angle between L and
// V, to float rounding; the mirror is an involution up to rounding too.
TEST(runnerMetamorphic, RotationAndMirrorKeepTheGeometry) {
  const FunctionSig fn = nlv_sig();
  const std::vector<float> in = two_cases();
  for (const char* p : {"rotation_about_n", "mirror", "mirror_tangent"}) {
    std::vector<float> out;
    std::string err;
    ASSERT_TRUE(metamorphic_transform(p, fn, 3, in, 2, &out, &err)) << err;
    for (int c = 0; c < 2; ++c) {
      const float* x = &in[c * 10];
      const float* y = &out[c * 10];
      for (int i = 0; i < 3; ++i) EXPECT_EQ(x[i], y[i]) << p;  // N stays
      EXPECT_EQ(x[9], y[9]) << p;
      EXPECT_NEAR(dot3(x, x + 3), dot3(y, y + 3), 3e-7) << p;
      EXPECT_NEAR(dot3(x, x + 6), dot3(y, y + 6), 3e-7) << p;
      EXPECT_NEAR(dot3(x + 3, x + 6), dot3(y + 3, y + 6), 3e-7) << p;
      EXPECT_NEAR(dot3(y + 3, y + 3), 1.0, 3e-7) << p;
    }
    // Not the identity: the transform moves L somewhere.
    EXPECT_NE(std::vector<float>(in.begin() + 3, in.begin() + 6), std::vector<float>(out.begin() + 3, out.begin() + 6)) << p;
    std::vector<float> again;
    ASSERT_TRUE(metamorphic_transform(p, fn, 3, in, 2, &again, &err));
    EXPECT_EQ(out, again) << p;  // deterministic for a seed
  }
}

// Normalization changes only lengths, by at most 2^-23 plus the rounding.
TEST(runnerMetamorphic, NormalizationChangesOnlyLengths) {
  const FunctionSig fn = nlv_sig();
  const std::vector<float> in = two_cases();
  std::vector<float> out;
  std::string err;
  ASSERT_TRUE(metamorphic_transform("normalization", fn, 1, in, 2, &out, &err)) << err;
  for (int c = 0; c < 2; ++c)
    for (int v = 0; v < 3; ++v) {
      const float* x = &in[c * 10 + v * 3];
      const float* y = &out[c * 10 + v * 3];
      const double lx = std::sqrt(dot3(x, x)), ly = std::sqrt(dot3(y, y));
      EXPECT_NEAR(lx, ly, 3e-7);
      EXPECT_NEAR(dot3(x, y) / (lx * ly), 1.0, 1e-13);  // the same direction
    }
}

TEST(runnerMetamorphic, SwapExchangesLAndV) {
  const FunctionSig fn = nlv_sig();
  const std::vector<float> in = two_cases();
  std::vector<float> out;
  std::string err;
  ASSERT_TRUE(metamorphic_transform("swap", fn, 1, in, 2, &out, &err));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(out[3 + i], in[6 + i]);
    EXPECT_EQ(out[6 + i], in[3 + i]);
  }
}

TEST(runnerMetamorphic, MissingParametersAreNamed) {
  FunctionSig fn;
  fn.name = "sk_schlick";
  fn.result = {'f', 1};
  fn.params = {{"cos_theta", {'f', 1}, false}, {"F0", {'f', 1}, false}};
  std::vector<float> out;
  std::string err;
  EXPECT_FALSE(metamorphic_transform("rotation_about_n", fn, 1, {0.5f, 0.04f}, 1, &out, &err));
  EXPECT_NE(err.find("needs vec3 parameters N and L"), std::string::npos) << err;
  err.clear();
  EXPECT_FALSE(metamorphic_transform("swap", fn, 1, {0.5f, 0.04f}, 1, &out, &err));
  EXPECT_NE(err.find("L and V"), std::string::npos) << err;
}

// The verdict: |f(x) - f(Tx)| / (K (S(x) + S(Tx))); equal values and two NaNs are 0, one NaN
// is infinite, an infinite S (a pole one ulp away) acquits.
TEST(runnerMetamorphic, Bound) {
  const FunctionSig fn = nlv_sig();
  const std::vector<float> x = two_cases();
  std::vector<float> gt = {1.0f, NAN};
  RefValues ref;
  ref.exact = {1.0, 0.5};
  ref.S = {1e-7, 1e-7};
  MetamorphicBatch b{"rotation_about_n", &x, &gt, &ref};
  MetamorphicStats st;
  EXPECT_EQ(judge_metamorphic(b, fn, x.data(), 0, 0, 1, 1.0f, 1.0, 1e-7, &st), 0);
  const float off = 1.0f + 0x1.0p-20f;  // 2^-20 away: 2^-20 / (17 * 2e-7) = 0.28
  EXPECT_NEAR(judge_metamorphic(b, fn, x.data(), 0, 0, 1, off, 1.0, 1e-7, &st), 0x1.0p-20 / (kMetamorphicK * 2e-7), 1e-12);
  EXPECT_EQ(st.failures, 0);
  EXPECT_EQ(judge_metamorphic(b, fn, x.data(), 1, 0, 1, 0.5f, 0.5, 1e-7, &st), INFINITY);
  EXPECT_EQ(st.failures, 1);
  EXPECT_EQ(judge_metamorphic(b, fn, x.data(), 1, 0, 1, NAN, 0.5, 1e-7, &st), 0);
  ref.S[0] = INFINITY;
  EXPECT_EQ(judge_metamorphic(b, fn, x.data(), 0, 0, 1, 5.0f, 1.0, 1e-7, &st), 0);
  // Far outside: 1e-4 against a bound of 3.4e-6.
  ref.S[0] = 1e-7;
  gt[0] = 1.0001f;
  EXPECT_GT(judge_metamorphic(b, fn, x.data(), 0, 0, 1, 1.0f, 1.0, 1e-7, &st), 25);
  EXPECT_EQ(st.failures, 2);
}

}  // namespace
}  // namespace sk
