// Every hard case of the spec, for every registered function: finite and non-negative.
// Plus the value at L = V = N for each model and a seeded random sweep.
#include <functional>
#include <limits>
#include <random>

#include "reference/registry.h"
#include "test_util.h"

namespace sk::ref {
namespace {

using test::sph;
using Value = std::vector<double>;  // one parameter's components

constexpr double kDenormMin = std::numeric_limits<double>::denorm_min();
constexpr double kFloatDenormMin = 1.40129846e-45;
constexpr double kFloatEps = 1.1920929e-7;
constexpr double kDblEps = std::numeric_limits<double>::epsilon();

// Directions in N's local frame (N = z): along/against N, grazing at exactly 0, +-1 ulp
// (double and float), +-1e-7 and +-eps, ordinary front and back directions.
std::vector<dvec3> local_directions() {
  std::vector<dvec3> d = {dvec3(0, 0, 1), dvec3(0, 0, -1), dvec3(1, 0, 0), dvec3(0, -1, 0)};
  for (double z : {kDenormMin, kFloatDenormMin, kDblEps, kFloatEps, 1e-7}) {
    d.emplace_back(1, 0, z);
    d.emplace_back(1, 0, -z);
    d.emplace_back(-std::sqrt(1 - z * z), 0, z);
  }
  for (auto [t, p] : {std::pair{0.3, 0.0}, {0.3, kPi}, {1.2, 2.0}, {2.5, 1.0}, {1e-7, 0.5},
                      {0.5 * kPi - 1e-7, kPi}, {kPi - 1e-9, 0.0}})
    d.push_back(sph(t, p));
  return d;
}

std::vector<dvec3> normals() {
  return {dvec3(0, 0, 1),  dvec3(0, 0, -1), dvec3(1, 0, 0), dvec3(-1, 0, 0), dvec3(0, 1, 0),
          glm::normalize(dvec3(1, 1e-9, -1e-9)),  // next to +x
          glm::normalize(dvec3(0.9345585933296923, 0.3558092686168068, 0.0)),  // frame zero
          glm::normalize(dvec3(1, 1, 1)), glm::normalize(dvec3(-0.3, 0.8, -0.5))};
}

// Endpoint and interior values of each scalar parameter, by name.
std::vector<double> scalar_values(const std::string& name) {
  if (name == "shininess") return {0.0, 1.0, 10000.0};
  if (name == "roughness") return {0.0, 1e-3, 0.3, 1.0};
  if (name == "nu" || name == "nv") return {0.0, 100.0, 10000.0};
  if (name == "ax" || name == "ay") return {0.0, 0.15, 1.0};
  if (name == "F0") return {0.0, 0.04, 1.0};
  // No interface, near it, glass and diamond, and from the dense side (the critical angles of
  // 1/1.5 and 0.75); 0 is outside the domain (F = 1). First and last: the sweep's range.
  if (name == "eta") return {0.0, 1e-7, 1.0 / 1.5, 0.75, 1.0, 1.0 + kFloatEps, 1.5, 2.4};
  if (name == "cos_theta")
    return {-1.0, -1e-7, 0.0, kDenormMin, 1e-7, 0.5, 1.0 - kDblEps, 1.0, 1.0 + kDblEps, 1.0 + 1e-7};
  ADD_FAILURE() << "no hard-case values for parameter " << name;
  return {0.0};
}

// Calls visit(args) for every combination of the parameters' candidate values.
void combinations(const std::vector<std::vector<Value>>& choices, size_t i, Value& args,
                  const std::function<void(const Value&)>& visit) {
  if (i == choices.size()) return visit(args);
  for (const Value& v : choices[i]) {
    const size_t mark = args.size();
    args.insert(args.end(), v.begin(), v.end());
    combinations(choices, i + 1, args, visit);
    args.resize(mark);
  }
}

Value vec(const dvec3& v) { return {v.x, v.y, v.z}; }

// The candidates of every parameter for normal N.
std::vector<std::vector<Value>> hard_choices(const RefFunction& f, const dvec3& N) {
  const test::Basis b = test::basis_for(N);
  std::vector<Value> dirs;
  for (const dvec3& d : local_directions()) dirs.push_back(vec(b(d)));
  std::vector<std::vector<Value>> choices;
  for (const Param& p : f.params) {
    if (p.name == "N") choices.push_back({vec(N)});
    else if (p.name == "L" || p.name == "V") choices.push_back(dirs);
    else if (p.name == "X") choices.push_back({vec(b.u), vec(b.v)});
    else if (p.name == "Y") choices.push_back({vec(b.v), vec(b.u)});
    else if (p.components == 3) {
      std::vector<Value> c;
      for (double x : scalar_values(p.name)) c.push_back({x, 1.0 - x, x});
      choices.push_back(c);
    } else {
      std::vector<Value> c;
      for (double x : scalar_values(p.name)) c.push_back({x});
      choices.push_back(c);
    }
  }
  return choices;
}

std::string describe(const RefFunction& f, const Value& a) {
  std::string s = f.glsl_name + "(";
  for (double x : a) s += std::to_string(x) + " ";
  return s + ")";
}

class referenceHardCases : public ::testing::TestWithParam<std::string> {};

TEST_P(referenceHardCases, FiniteAndNonNegativeEverywhere) {
  const RefFunction& f = *find_reference(GetParam());
  long evaluated = 0, failures = 0;
  auto check = [&](const Value& args) {
    double r[3] = {0, 0, 0};
    f.eval(args.data(), r);
    ++evaluated;
    for (int c = 0; c < f.result_components; ++c)
      if (!test::finite_nonneg(r[c]) && ++failures <= 5)
        ADD_FAILURE() << describe(f, args) << " = " << r[c];
  };
  for (const dvec3& N : normals()) {
    Value args;
    combinations(hard_choices(f, N), 0, args, check);
    // L = -V and L = V for every direction (the grid has them only for a few).
    const bool has_lv = f.params.size() > 2 && f.params[2].name == "V";
    if (!has_lv) continue;
    auto choices = hard_choices(f, N);
    for (const Value& l : choices[1]) {
      const Value minus_l = {-l[0], -l[1], -l[2]};
      for (const Value& v : {minus_l, l}) {
        auto c = choices;
        c[1] = {l};
        c[2] = {v};
        Value a;
        combinations(c, 0, a, check);
      }
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(evaluated, 100);
}

TEST_P(referenceHardCases, SeededRandomSweep) {
  const RefFunction& f = *find_reference(GetParam());
  std::mt19937_64 rng(0x5eed ^ std::hash<std::string>{}(f.glsl_name));
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto unit = [&] { return glm::normalize(dvec3(g(rng), g(rng), g(rng))); };
  auto range = [&](const std::string& name) {
    const std::vector<double> ends = scalar_values(name);
    const double lo = ends.front(), hi = ends.back();
    const double x = u(rng);
    return x < 0.05 ? lo : x < 0.1 ? hi : lo + (hi - lo) * u(rng);
  };
  long failures = 0;
  for (int i = 0; i < 50000; ++i) {
    const dvec3 N = unit();
    const test::Basis b = test::basis_for(N);
    Value args;
    for (const Param& p : f.params) {
      dvec3 v;
      if (p.name == "N") v = N;
      else if (p.name == "L" || p.name == "V") {
        // A third of the directions graze N within 1e-7 .. 1e-15.
        v = unit();
        if (u(rng) < 0.33) {
          v -= N * glm::dot(N, v);
          v = glm::normalize(v + N * ((u(rng) < 0.5 ? -1 : 1) * std::pow(10.0, -7 - 8 * u(rng))));
        }
      } else if (p.name == "X") v = b.u;
      else if (p.name == "Y") v = b.v;
      else if (p.components == 3) v = dvec3(range(p.name), range(p.name), range(p.name));
      else {
        args.push_back(range(p.name));
        continue;
      }
      args.insert(args.end(), {v.x, v.y, v.z});
    }
    double r[3] = {0, 0, 0};
    f.eval(args.data(), r);
    for (int c = 0; c < f.result_components; ++c)
      if (!test::finite_nonneg(r[c]) && ++failures <= 5)
        ADD_FAILURE() << describe(f, args) << " = " << r[c];
  }
  EXPECT_EQ(failures, 0);
}

std::vector<std::string> all_names() {
  std::vector<std::string> n;
  for (const RefFunction& f : all_references()) n.push_back(f.glsl_name);
  return n;
}

INSTANTIATE_TEST_SUITE_P(All, referenceHardCases, ::testing::ValuesIn(all_names()),
                         [](const auto& info) { return info.param; });

// Values at L = V = N (N = z, exact): each model's closed form there.
TEST(referenceSpecialValues, LightAndViewerAlongNormal) {
  const double r = 0.3, s = 0.09, F0 = 0.04;
  auto at = [&](const char* name, Value extra) {
    Value a = {0, 0, 1, 0, 0, 1};
    const RefFunction* f = find_reference(name);
    if (f->params.size() > 2 && f->params[2].name == "V") a.insert(a.end(), {0, 0, 1});
    a.insert(a.end(), extra.begin(), extra.end());
    double out[3];
    f->eval(a.data(), out);
    return out[0];
  };
  EXPECT_EQ(at("sk_lambert", {}), 1.0);
  EXPECT_EQ(at("sk_toon", {}), 1.0);
  EXPECT_EQ(at("sk_phong", {50}), 1.0);
  EXPECT_EQ(at("sk_blinn_phong", {50}), 1.0);
  EXPECT_EQ(at("sk_phong", {0}), 1.0);
  const double C1 = 1 - 0.5 * s / (s + 0.33);
  EXPECT_DOUBLE_EQ(at("sk_oren_nayar", {r}), C1);
  EXPECT_DOUBLE_EQ(at("sk_oren_nayar_paper", {r}), C1);
  EXPECT_DOUBLE_EQ(at("sk_oren_nayar_qualitative", {r}), C1);
  EXPECT_DOUBLE_EQ(at("sk_ashikhmin_shirley_diffuse", {F0}),
                   28 / (23 * kPi) * (1 - F0) * std::pow(31.0 / 32.0, 2.0));
  // H = N: (N.H)^E = 1, H.L = 1, F = F0.
  EXPECT_DOUBLE_EQ(at("sk_ashikhmin_shirley_specular", {100, 5000, F0}),
                   std::sqrt(101.0 * 5001.0) / (8 * kPi) * F0);
  EXPECT_DOUBLE_EQ(at("sk_ward", {r}), 1 / (4 * kPi * s));
  EXPECT_DOUBLE_EQ(at("sk_ward_anisotropic", {1, 0, 0, 0, 1, 0, 0.1, 0.4}), 1 / (4 * kPi * 0.04));
  // G = min(1, 2, 2) = 1, R = 1/r^2, F = F0.
  EXPECT_DOUBLE_EQ(at("sk_cook_torrance", {r, F0}), F0 / s);
  // r = 0 is the floor 1e-3: Ward's peak 1/(4 pi 1e-6), Cook-Torrance's F0 / 1e-6.
  EXPECT_DOUBLE_EQ(at("sk_ward", {0}), 1 / (4 * kPi * 1e-6));
  EXPECT_DOUBLE_EQ(at("sk_cook_torrance", {0, 1}), 1 / 1e-6);
}

}  // namespace
}  // namespace sk::ref
