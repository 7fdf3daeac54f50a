// The runner's E: S from the double reference at neighbouring floats, its floor, E's special
// values, poles next to a gate and where the value has no limit, and that neither threads nor
// repetition change S.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "run/compare.h"
#include "run/reference_eval.h"

namespace sk {
namespace {

FunctionSig lambert_sig() {
  FunctionSig fn;
  fn.name = "sk_lambert";
  fn.result = {'f', 1};
  fn.params = {{"N", {'f', 3}, false}, {"L", {'f', 3}, false}};
  return fn;
}

RefValues run(const std::vector<float>& in, int cases) {
  RefBinding b;
  std::string err;
  FunctionSig fn = lambert_sig();
  EXPECT_TRUE(bind_reference("sk_lambert", fn, &b, &err)) << err;
  RefValues v;
  eval_reference(b, fn, in, cases, true, &v);
  return v;
}

TEST(runnerE, UlpFloor) {
  EXPECT_EQ(ulp_floor(1.0), std::ldexp(1.0, -23));   // the spacing above 1
  EXPECT_EQ(ulp_floor(0.75), std::ldexp(1.0, -24));  // [0.5, 1)
  EXPECT_EQ(ulp_floor(-3.0), std::ldexp(1.0, -22));
  EXPECT_EQ(ulp_floor(0.0), FLT_MIN);                // a reference of 0
  EXPECT_EQ(ulp_floor(1e-40), FLT_MIN);              // denormal: GLSL may flush it
  EXPECT_EQ(ulp_floor(1e-35), FLT_MIN);              // its ulp would be below FLT_MIN
}

TEST(runnerE, ErrorInS) {
  EXPECT_EQ(error_in_s(1.0f, 1.0, 1e-7), 0);
  EXPECT_DOUBLE_EQ(error_in_s(1.5f, 1.0, 0.25), 2.0);
  EXPECT_EQ(error_in_s(INFINITY, INFINITY, INFINITY), 0);
  EXPECT_EQ(error_in_s(NAN, 1.0, INFINITY), INFINITY);
  EXPECT_EQ(error_in_s(1.0f, NAN, 1.0), INFINITY);
  EXPECT_EQ(error_in_s(INFINITY, 1.0, 1.0), INFINITY);
  EXPECT_EQ(error_in_s(1.0f, INFINITY, INFINITY), INFINITY);  // the reference is a pole
  EXPECT_EQ(error_in_s(INFINITY, 1.0, INFINITY), 0);          // a pole one ulp away
  EXPECT_EQ(error_in_s(5.0f, 1.0, INFINITY), 0);
}

TEST(runnerE, WellConditionedCaseIsAboutOneUlp) {
  RefValues v = run({0, 0, 1, 0.6f, 0, 0.8f}, 1);
  EXPECT_NEAR(v.exact[0], 0.8f, 1e-7);
  EXPECT_GE(v.S[0], ulp_floor(v.exact[0]));
  EXPECT_LT(v.S[0], 4 * ulp_floor(v.exact[0]));
}

// The grazing sk_lambert case: N.L = 1e-4 as the difference of products of order 0.5, whose
// inputs' rounding (6e-8 each) moves the result by ~1e-8, a relative 1e-4: S is that, far
// above one ulp of the result. (With N on an axis, N.L is one component with its own fine
// ulp, and the case is well conditioned.)
TEST(runnerE, GrazingCaseIsIllConditioned) {
  const double n[3] = {1 / std::sqrt(14.0), 2 / std::sqrt(14.0), 3 / std::sqrt(14.0)};
  const double t[3] = {2 / std::sqrt(5.0), -1 / std::sqrt(5.0), 0};  // orthogonal to n
  const double c = 1e-4, s = std::sqrt(1 - c * c);
  std::vector<float> in;
  for (double x : n) in.push_back(static_cast<float>(x));
  for (int i = 0; i < 3; ++i) in.push_back(static_cast<float>(c * n[i] + s * t[i]));
  RefValues v = run(in, 1);
  EXPECT_NEAR(v.exact[0], 1e-4, 1e-6);
  EXPECT_GT(v.S[0], 1000 * ulp_floor(v.exact[0]));
  EXPECT_LT(v.S[0], 1e-6);
}

// A light exactly on the horizon: 0, and within one ulp the value stays ~0 (S = the floor).
TEST(runnerE, GateAtZero) {
  RefValues v = run({0, 0, 1, 1, 0, 0}, 1);
  EXPECT_EQ(v.exact[0], 0);
  EXPECT_EQ(v.S[0], FLT_MIN);
}

// One case of a registry function whose parameters are N, L, V and then floats.
RefValues run_nlv(const char* name, const std::vector<const char*>& floats, const std::vector<float>& in) {
  FunctionSig fn;
  fn.name = name;
  fn.result = {'f', 1};
  fn.params = {{"N", {'f', 3}, false}, {"L", {'f', 3}, false}, {"V", {'f', 3}, false}};
  for (const char* f : floats) fn.params.push_back({f, {'f', 1}, false});
  RefBinding b;
  std::string err;
  EXPECT_TRUE(bind_reference(name, fn, &b, &err)) << err;
  RefValues v;
  eval_reference(b, fn, in, 1, true, &v);
  return v;
}

// N = (1,2,3)/sqrt(14) and a direction at cosine c from it (in the plane of N and t), floats.
std::vector<float> off_axis(double c, const double* t) {
  const double n[3] = {1 / std::sqrt(14.0), 2 / std::sqrt(14.0), 3 / std::sqrt(14.0)};
  const double s = std::sqrt(1 - c * c);
  std::vector<float> v;
  for (int i = 0; i < 3; ++i) v.push_back(static_cast<float>(c * n[i] + s * t[i]));
  return v;
}

// sk_ward's 1/sqrt((N.L)(N.V)) with V 1e-9 above the horizon: one step of an input puts N.V
// below 0 (value 0), and the points on the way there go up the pole. S sees them (bisection to
// the gate, down to the double N.V's own resolution, ~1e-17: a factor sqrt(1e-9/1e-17) ~ 1e4),
// far above the value itself; the corners alone gave S of about the value.
TEST(runnerE, PoleAtTheGateEdgeIsFoundByBisection) {
  const double t[3] = {2 / std::sqrt(5.0), -1 / std::sqrt(5.0), 0};
  std::vector<float> in = off_axis(1, t);  // N
  for (float x : off_axis(0.8, t)) in.push_back(x);
  for (float x : off_axis(1e-9, t)) in.push_back(x);
  in.push_back(0.3f);
  RefValues v = run_nlv("sk_ward", {"roughness"}, in);
  ASSERT_GT(v.exact[0], 0);
  EXPECT_TRUE(std::isfinite(v.S[0]));
  EXPECT_GT(v.S[0], 1e3 * v.exact[0]) << v.exact[0];
  // Lambert at the same cosine: a finite jump, S stays at its size.
  RefValues l = run({in[0], in[1], in[2], in[6], in[7], in[8]}, 1);
  EXPECT_LT(l.S[0], 1e-6);
}

// The spec's hard case L = (0,-3,2)/sqrt(13), V = -L around N = (1,2,3)/sqrt(14): both on the
// horizon, H undefined. Cook-Torrance has no limit there (S infinite); Blinn-Phong is bounded by
// N.L there and keeps a finite S; a case a step away from it in direction keeps a finite S.
TEST(runnerE, NoLimitAtTheBackscatterHorizon) {
  const float l[3] = {0, static_cast<float>(-3 / std::sqrt(13.0)), static_cast<float>(2 / std::sqrt(13.0))};
  std::vector<float> in = {static_cast<float>(1 / std::sqrt(14.0)), static_cast<float>(2 / std::sqrt(14.0)),
                           static_cast<float>(3 / std::sqrt(14.0)), l[0], l[1], l[2], -l[0], -l[1], -l[2]};
  std::vector<float> ct = in;
  ct.insert(ct.end(), {0.3f, 0.04f});
  EXPECT_EQ(run_nlv("sk_cook_torrance", {"roughness", "F0"}, ct).S[0], INFINITY);
  std::vector<float> bp = in;
  bp.push_back(50.0f);
  EXPECT_TRUE(std::isfinite(run_nlv("sk_blinn_phong", {"shininess"}, bp).S[0]));
  ct[7] = std::nextafter(std::nextafter(std::nextafter(ct[7], 1.0f), 1.0f), 1.0f);  // V three steps off -L
  EXPECT_TRUE(std::isfinite(run_nlv("sk_cook_torrance", {"roughness", "F0"}, ct).S[0]));
}

TEST(runnerE, SameValuesForAnySplitAndRun) {
  const int n = 50000;  // enough work for threads
  std::vector<float> in;
  for (int c = 0; c < n; ++c) {
    float t = static_cast<float>(c) / n * 3.0f;
    for (float x : {0.0f, std::sin(t), std::cos(t), std::cos(0.5f * t), 0.0f, std::sin(0.5f * t)}) in.push_back(x);
  }
  RefValues all = run(in, n), again = run(in, n);
  EXPECT_EQ(all.exact, again.exact);
  EXPECT_EQ(all.S, again.S);
  RefValues few = run(std::vector<float>(in.begin(), in.begin() + 600), 100);  // one thread
  for (int c = 0; c < 100; ++c) {
    EXPECT_EQ(few.exact[c], all.exact[c]);
    EXPECT_EQ(few.S[c], all.S[c]) << c;
  }
}

TEST(runnerE, BindingNamesTheMissingParameter) {
  FunctionSig fn = lambert_sig();
  fn.params[1].name = "light";
  RefBinding b;
  std::string err;
  EXPECT_FALSE(bind_reference("sk_lambert", fn, &b, &err));
  EXPECT_NE(err.find("'L'"), std::string::npos) << err;
  EXPECT_FALSE(bind_reference("sk_no_such_function", fn, &b, &err));
  EXPECT_NE(err.find("no built-in reference"), std::string::npos) << err;
}

}  // namespace
}  // namespace sk
