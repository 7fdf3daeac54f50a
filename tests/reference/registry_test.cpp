// The registry: the exact GLSL names and parameter lists (the contract), and that eval
// forwards to the functions.
#include "reference/ashikhmin_shirley.h"
#include "reference/cook_torrance.h"
#include "reference/energy.h"
#include "reference/fresnel.h"
#include "reference/lambert_phong.h"
#include "reference/oren_nayar.h"
#include "reference/registry.h"
#include "reference/toon.h"
#include "reference/ward.h"
#include "test_util.h"

namespace sk::ref {
namespace {

std::string signature(const RefFunction& f) {
  std::string s = f.glsl_name + "(";
  for (size_t i = 0; i < f.params.size(); ++i)
    s += (i ? ", " : "") + std::string(f.params[i].components == 3 ? "vec3 " : "float ") +
         f.params[i].name;
  return s + ") -> " + (f.result_components == 3 ? "vec3" : "float");
}

TEST(referenceRegistry, ExactContract) {
  const std::vector<std::string> want = {
      "sk_lambert(vec3 N, vec3 L) -> float",
      "sk_phong(vec3 N, vec3 L, vec3 V, float shininess) -> float",
      "sk_blinn_phong(vec3 N, vec3 L, vec3 V, float shininess) -> float",
      "sk_phong_normalized(vec3 N, vec3 L, vec3 V, float shininess) -> float",
      "sk_blinn_phong_normalized(vec3 N, vec3 L, vec3 V, float shininess) -> float",
      "sk_blinn_phong_normalized_approx(vec3 N, vec3 L, vec3 V, float shininess) -> float",
      "sk_toon(vec3 N, vec3 L) -> float",
      "sk_schlick(float cos_theta, float F0) -> float",
      "sk_schlick3(float cos_theta, vec3 F0) -> vec3",
      "sk_fresnel_dielectric(float cos_theta, float eta) -> float",
      "sk_fresnel_dielectric_f0(float cos_theta, float F0) -> float",
      "sk_oren_nayar(vec3 N, vec3 L, vec3 V, float roughness) -> float",
      "sk_oren_nayar_paper(vec3 N, vec3 L, vec3 V, float roughness) -> float",
      "sk_oren_nayar_qualitative(vec3 N, vec3 L, vec3 V, float roughness) -> float",
      "sk_ashikhmin_shirley_diffuse(vec3 N, vec3 L, vec3 V, float F0) -> float",
      "sk_ashikhmin_shirley_specular(vec3 N, vec3 L, vec3 V, float nu, float nv, float F0) -> float",
      "sk_ward(vec3 N, vec3 L, vec3 V, float roughness) -> float",
      "sk_ward_anisotropic(vec3 N, vec3 L, vec3 V, vec3 X, vec3 Y, float ax, float ay) -> float",
      "sk_cook_torrance(vec3 N, vec3 L, vec3 V, float roughness, float F0) -> float",
      "sk_cook_torrance_walter(vec3 N, vec3 L, vec3 V, float roughness, float F0) -> float",
      "sk_ward_normalized(vec3 N, vec3 L, vec3 V, float roughness) -> float",
  };
  std::vector<std::string> got;
  for (const RefFunction& f : all_references()) got.push_back(signature(f));
  EXPECT_EQ(got, want);
}

TEST(referenceRegistry, FindByName) {
  for (const RefFunction& f : all_references()) {
    EXPECT_EQ(find_reference(f.glsl_name), &f);
    EXPECT_TRUE(static_cast<bool>(f.eval));
  }
  EXPECT_EQ(find_reference("sk_nope"), nullptr);
  EXPECT_EQ(find_reference(""), nullptr);
  EXPECT_EQ(arg_count(*find_reference("sk_ward_anisotropic")), 17);
  EXPECT_EQ(arg_count(*find_reference("sk_schlick3")), 4);
}

double call(const char* name, std::vector<double> args) {
  const RefFunction* f = find_reference(name);
  EXPECT_NE(f, nullptr);
  EXPECT_EQ(static_cast<int>(args.size()), arg_count(*f));
  double r[3] = {-1, -1, -1};
  f->eval(args.data(), r);
  return r[0];
}

TEST(referenceRegistry, EvalForwardsArgumentsInOrder) {
  const dvec3 N = glm::normalize(dvec3(0.1, 0.2, 0.9)), L = glm::normalize(dvec3(0.5, 0.1, 0.7)),
              V = glm::normalize(dvec3(-0.4, 0.3, 0.8));
  const std::vector<double> nlv = {N.x, N.y, N.z, L.x, L.y, L.z, V.x, V.y, V.z};
  auto with = [&](std::vector<double> extra) {
    std::vector<double> a = nlv;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  EXPECT_EQ(call("sk_lambert", {N.x, N.y, N.z, L.x, L.y, L.z}), lambert(N, L));
  EXPECT_EQ(call("sk_toon", {N.x, N.y, N.z, L.x, L.y, L.z}), toon(N, L));
  EXPECT_EQ(call("sk_phong", with({12})), phong(N, L, V, 12));
  EXPECT_EQ(call("sk_blinn_phong", with({12})), blinn_phong(N, L, V, 12));
  EXPECT_EQ(call("sk_schlick", {0.3, 0.04}), schlick(0.3, 0.04));
  EXPECT_EQ(call("sk_fresnel_dielectric", {0.3, 1.5}), fresnel_dielectric(0.3, 1.5));
  EXPECT_EQ(call("sk_fresnel_dielectric_f0", {0.3, 0.04}), fresnel_dielectric_f0(0.3, 0.04));
  EXPECT_EQ(call("sk_oren_nayar", with({0.3})), oren_nayar(N, L, V, 0.3));
  EXPECT_EQ(call("sk_oren_nayar_paper", with({0.3})), oren_nayar_paper(N, L, V, 0.3));
  EXPECT_EQ(call("sk_oren_nayar_qualitative", with({0.3})), oren_nayar_qualitative(N, L, V, 0.3));
  EXPECT_EQ(call("sk_ashikhmin_shirley_diffuse", with({0.2})), ashikhmin_shirley_diffuse(N, L, V, 0.2));
  EXPECT_EQ(call("sk_ashikhmin_shirley_specular", with({100, 5000, 0.2})),
            ashikhmin_shirley_specular(N, L, V, 100, 5000, 0.2));
  EXPECT_EQ(call("sk_ward", with({0.2})), ward(N, L, V, 0.2));
  EXPECT_EQ(call("sk_ward_anisotropic", with({1, 0, 0, 0, 1, 0, 0.1, 0.4})),
            ward_anisotropic(N, L, V, dvec3(1, 0, 0), dvec3(0, 1, 0), 0.1, 0.4));
  EXPECT_EQ(call("sk_cook_torrance", with({0.3, 0.9})), cook_torrance(N, L, V, 0.3, 0.9));
  EXPECT_EQ(call("sk_cook_torrance_walter", with({0.3, 0.9})), cook_torrance_walter(N, L, V, 0.3, 0.9));
  EXPECT_EQ(call("sk_ward_normalized", with({0.2})), ward_normalized(N, L, V, 0.2));
  EXPECT_EQ(call("sk_phong_normalized", with({12})), phong_normalized(N, L, V, 12));
  EXPECT_EQ(call("sk_blinn_phong_normalized", with({12})), blinn_phong_normalized(N, L, V, 12));
  EXPECT_EQ(call("sk_blinn_phong_normalized_approx", with({12})), blinn_phong_normalized_approx(N, L, V, 12));

  const RefFunction* s3 = find_reference("sk_schlick3");
  const double args[] = {0.5, 0.0, 0.04, 1.0};
  double r[3];
  s3->eval(args, r);
  const dvec3 e = schlick(0.5, dvec3(0.0, 0.04, 1.0));
  EXPECT_EQ(r[0], e.x);
  EXPECT_EQ(r[1], e.y);
  EXPECT_EQ(r[2], e.z);
}

}  // namespace
}  // namespace sk::ref
