#include "reference/registry.h"

#include "reference/ashikhmin_shirley.h"
#include "reference/cook_torrance.h"
#include "reference/energy.h"
#include "reference/fresnel.h"
#include "reference/lambert_phong.h"
#include "reference/oren_nayar.h"
#include "reference/toon.h"
#include "reference/ward.h"

namespace sk::ref {
namespace {

dvec3 vec_at(const double* a) { return dvec3(a[0], a[1], a[2]); }

const Param kN{"N", 3}, kL{"L", 3}, kV{"V", 3};

std::vector<RefFunction> build() {
  std::vector<RefFunction> fs;
  fs.push_back({"sk_lambert", {kN, kL}, 1, [](const double* a, double* r) {
                  r[0] = lambert(vec_at(a), vec_at(a + 3));
                }});
  fs.push_back({"sk_phong", {kN, kL, kV, {"shininess", 1}}, 1, [](const double* a, double* r) {
                  r[0] = phong(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9]);
                }});
  fs.push_back({"sk_blinn_phong", {kN, kL, kV, {"shininess", 1}}, 1,
                [](const double* a, double* r) {
                  r[0] = blinn_phong(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9]);
                }});
  fs.push_back({"sk_phong_normalized", {kN, kL, kV, {"shininess", 1}}, 1, [](const double* a, double* r) {
                  r[0] = phong_normalized(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9]);
                }});
  fs.push_back({"sk_blinn_phong_normalized", {kN, kL, kV, {"shininess", 1}}, 1, [](const double* a, double* r) {
                  r[0] = blinn_phong_normalized(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9]);
                }});
  fs.push_back({"sk_blinn_phong_normalized_approx", {kN, kL, kV, {"shininess", 1}}, 1, [](const double* a, double* r) {
                  r[0] = blinn_phong_normalized_approx(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9]);
                }});
  fs.push_back({"sk_toon", {kN, kL}, 1, [](const double* a, double* r) {
                  r[0] = toon(vec_at(a), vec_at(a + 3));
                }});
  fs.push_back({"sk_schlick", {{"cos_theta", 1}, {"F0", 1}}, 1, [](const double* a, double* r) {
                  r[0] = schlick(a[0], a[1]);
                }});
  fs.push_back({"sk_schlick3", {{"cos_theta", 1}, {"F0", 3}}, 3,
                [](const double* a, double* r) {
                  const dvec3 f = schlick(a[0], vec_at(a + 1));
                  r[0] = f.x, r[1] = f.y, r[2] = f.z;
                }});
  fs.push_back({"sk_fresnel_dielectric", {{"cos_theta", 1}, {"eta", 1}}, 1, [](const double* a, double* r) {
                  r[0] = fresnel_dielectric(a[0], a[1]);
                }});
  fs.push_back({"sk_fresnel_dielectric_f0", {{"cos_theta", 1}, {"F0", 1}}, 1, [](const double* a, double* r) {
                  r[0] = fresnel_dielectric_f0(a[0], a[1]);
                }});
  fs.push_back({"sk_oren_nayar", {kN, kL, kV, {"roughness", 1}}, 1,
                [](const double* a, double* r) {
                  r[0] = oren_nayar(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9]);
                }});
  fs.push_back({"sk_oren_nayar_paper", {kN, kL, kV, {"roughness", 1}}, 1,
                [](const double* a, double* r) {
                  r[0] = oren_nayar_paper(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9]);
                }});
  fs.push_back({"sk_oren_nayar_qualitative", {kN, kL, kV, {"roughness", 1}}, 1,
                [](const double* a, double* r) {
                  r[0] = oren_nayar_qualitative(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9]);
                }});
  fs.push_back({"sk_ashikhmin_shirley_diffuse", {kN, kL, kV, {"F0", 1}}, 1,
                [](const double* a, double* r) {
                  r[0] = ashikhmin_shirley_diffuse(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9]);
                }});
  fs.push_back({"sk_ashikhmin_shirley_specular",
                {kN, kL, kV, {"nu", 1}, {"nv", 1}, {"F0", 1}},
                1,
                [](const double* a, double* r) {
                  r[0] = ashikhmin_shirley_specular(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9],
                                                    a[10], a[11]);
                }});
  fs.push_back({"sk_ward", {kN, kL, kV, {"roughness", 1}}, 1, [](const double* a, double* r) {
                  r[0] = ward(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9]);
                }});
  fs.push_back({"sk_ward_anisotropic",
                {kN, kL, kV, {"X", 3}, {"Y", 3}, {"ax", 1}, {"ay", 1}},
                1,
                [](const double* a, double* r) {
                  r[0] = ward_anisotropic(vec_at(a), vec_at(a + 3), vec_at(a + 6), vec_at(a + 9),
                                          vec_at(a + 12), a[15], a[16]);
                }});
  fs.push_back({"sk_cook_torrance", {kN, kL, kV, {"roughness", 1}, {"F0", 1}}, 1,
                [](const double* a, double* r) {
                  r[0] = cook_torrance(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9], a[10]);
                }});
  fs.push_back({"sk_cook_torrance_walter", {kN, kL, kV, {"roughness", 1}, {"F0", 1}}, 1,
                [](const double* a, double* r) {
                  r[0] = cook_torrance_walter(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9], a[10]);
                }});
  fs.push_back({"sk_ward_normalized", {kN, kL, kV, {"roughness", 1}}, 1, [](const double* a, double* r) {
                  r[0] = ward_normalized(vec_at(a), vec_at(a + 3), vec_at(a + 6), a[9]);
                }});
  // CT and Walter: D F G / ((N.L)(N.V)) with G = 1 where H.V << N.V; Ashikhmin-Shirley: 1/((H.L)
  // max(N.L, N.V)); the Wards: 1/sqrt((N.L)(N.V)) times a lobe of H that H's freedom there can
  // put at its peak. (Blinn-Phong and Phong are bounded by N.L, Lambert-type terms have no H.)
  for (RefFunction& f : fs)
    for (const char* name : {"sk_cook_torrance", "sk_cook_torrance_walter", "sk_ashikhmin_shirley_specular",
                             "sk_ward", "sk_ward_anisotropic", "sk_ward_normalized"})
      if (f.glsl_name == name) f.backscatter_horizon_pole = true;
  return fs;
}

}  // namespace

const std::vector<RefFunction>& all_references() {
  static const std::vector<RefFunction> fs = build();
  return fs;
}

const RefFunction* find_reference(std::string_view glsl_name) {
  for (const RefFunction& f : all_references())
    if (f.glsl_name == glsl_name) return &f;
  return nullptr;
}

int arg_count(const RefFunction& f) {
  int n = 0;
  for (const Param& p : f.params) n += p.components;
  return n;
}

}  // namespace sk::ref
