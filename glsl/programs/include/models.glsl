// Program-level model selection, shared by the uber, specialized and Gouraud programs.
//
// Diffuse:  SK_DIFFUSE  = SK_DIFFUSE_LAMBERT | SK_DIFFUSE_OREN_NAYAR |
//                         SK_DIFFUSE_ASHIKHMIN_SHIRLEY | SK_DIFFUSE_TOON
// Specular: SK_SPECULAR = SK_SPECULAR_NONE | SK_SPECULAR_PHONG | SK_SPECULAR_BLINN_PHONG |
//                         SK_SPECULAR_ASHIKHMIN_SHIRLEY | SK_SPECULAR_WARD |
//                         SK_SPECULAR_COOK_TORRANCE
// Defined (e.g. -D SK_DIFFUSE=SK_DIFFUSE_OREN_NAYAR): the model is fixed at compile time,
// only its module is included, and the selector uniform does not exist. Undefined: the
// uniforms sk_diffuse_model / sk_specular_model choose at run time (the assignment's
// uber-shader). Parameters: sk_roughness (Oren-Nayar, Ward, Cook-Torrance), sk_nu, sk_nv
// (Ashikhmin-Shirley), sk_F0 (Fresnel F0; < 0 means "use M_s" as the notes do).
// Formulations (docs/scenes.md): SK_OREN_NAYAR_FORM = SK_FORM_EXACT (sk_oren_nayar) |
// SK_FORM_FAST (sk_oren_nayar_fast) | SK_FORM_QUALITATIVE | SK_FORM_PAPER; SK_WARD_FORM =
// SK_FORM_EXACT (sk_ward) | SK_FORM_FAST (sk_ward_fast, retired: sk_ward); SK_FRESNEL_FORM = SK_FORM_EXACT
// (sk_schlick, (1 - x)^5 by multiplication) | SK_FORM_POW (sk_schlick_pow). Baked parameters: -D
// SK_CONST_ROUGHNESS=0.3 (SK_CONST_F0, SK_CONST_NU, SK_CONST_NV) make the parameter a
// constant instead of a uniform.
#ifndef SK_PROGRAM_MODELS_GLSL
#define SK_PROGRAM_MODELS_GLSL

#include "model_ids.glsl"
#include "shadekit/geometry.glsl"
#define SK_FORM_EXACT 0
#define SK_FORM_FAST 1
#define SK_FORM_QUALITATIVE 2
#define SK_FORM_PAPER 3
#define SK_FORM_POW 4
#ifndef SK_OREN_NAYAR_FORM
#define SK_OREN_NAYAR_FORM SK_FORM_EXACT
#endif
#ifndef SK_WARD_FORM
#define SK_WARD_FORM SK_FORM_EXACT
#endif
// Each on the light's shared geometry (shadekit/geometry.glsl), computed once per light; named
// only in the programs that can call them.
#if !defined(SK_DIFFUSE) || SK_DIFFUSE == SK_DIFFUSE_OREN_NAYAR
#if SK_OREN_NAYAR_FORM == SK_FORM_QUALITATIVE
#define sk_program_oren_nayar(g, r) sk_oren_nayar_qualitative_g(g, r)
#elif SK_OREN_NAYAR_FORM == SK_FORM_PAPER
#define sk_program_oren_nayar(g, r) sk_oren_nayar_paper_g(g, r)
#else  // SK_FORM_EXACT, and SK_FORM_FAST (sk_oren_nayar_fast, retired: the same function)
#define sk_program_oren_nayar(g, r) sk_oren_nayar_g(g, r)
#endif
#endif
#if !defined(SK_SPECULAR) || SK_SPECULAR == SK_SPECULAR_WARD
#if SK_WARD_FORM == SK_FORM_FAST
#define sk_program_ward(g, r) sk_ward_fast(g.N, g.L, g.V, r)
#else
#define sk_program_ward(g, r) sk_ward_g(g, r)
#endif
#endif
// Read by shadekit/fresnel.glsl, which the modules below include.
#if defined(SK_FRESNEL_FORM) && SK_FRESNEL_FORM == SK_FORM_POW
#define SK_FRESNEL_FN sk_schlick_pow
#endif

// Which modules this program can call: all of them for the uber-program, one each when fixed.
#if !defined(SK_DIFFUSE) || SK_DIFFUSE == SK_DIFFUSE_LAMBERT
#define SK_USE_DIFFUSE_LAMBERT 1
#include "shadekit/lambert.glsl"
#endif
#if !defined(SK_DIFFUSE) || SK_DIFFUSE == SK_DIFFUSE_OREN_NAYAR
#define SK_USE_DIFFUSE_OREN_NAYAR 1
#include "shadekit/oren_nayar.glsl"
#endif
#if !defined(SK_DIFFUSE) || SK_DIFFUSE == SK_DIFFUSE_ASHIKHMIN_SHIRLEY
#define SK_USE_DIFFUSE_ASHIKHMIN_SHIRLEY 1
#include "shadekit/ashikhmin_shirley.glsl"
#endif
#if !defined(SK_DIFFUSE) || SK_DIFFUSE == SK_DIFFUSE_TOON
#define SK_USE_DIFFUSE_TOON 1
#include "shadekit/toon.glsl"
#endif
#if !defined(SK_SPECULAR) || SK_SPECULAR == SK_SPECULAR_PHONG
#define SK_USE_SPECULAR_PHONG 1
#include "shadekit/phong.glsl"
#endif
#if !defined(SK_SPECULAR) || SK_SPECULAR == SK_SPECULAR_BLINN_PHONG
#define SK_USE_SPECULAR_BLINN_PHONG 1
#include "shadekit/blinn_phong.glsl"
#endif
#if !defined(SK_SPECULAR) || SK_SPECULAR == SK_SPECULAR_ASHIKHMIN_SHIRLEY
#define SK_USE_SPECULAR_ASHIKHMIN_SHIRLEY 1
#include "shadekit/ashikhmin_shirley.glsl"
#endif
#if !defined(SK_SPECULAR) || SK_SPECULAR == SK_SPECULAR_WARD
#define SK_USE_SPECULAR_WARD 1
#include "shadekit/ward.glsl"
#endif
#if !defined(SK_SPECULAR) || SK_SPECULAR == SK_SPECULAR_COOK_TORRANCE
#define SK_USE_SPECULAR_COOK_TORRANCE 1
#include "shadekit/cook_torrance.glsl"
#endif

// Which of the package's own uniforms this program reads: a selector for a model not fixed
// by -D, a parameter that some included model uses and no SK_CONST_ bakes.
#ifndef SK_DIFFUSE
#define SK_HAS_DIFFUSE_SELECTOR 1
#endif
#ifndef SK_SPECULAR
#define SK_HAS_SPECULAR_SELECTOR 1
#endif
#if defined(SK_USE_DIFFUSE_OREN_NAYAR) || defined(SK_USE_SPECULAR_WARD) || defined(SK_USE_SPECULAR_COOK_TORRANCE)
#define SK_NEEDS_ROUGHNESS 1
#endif
#if defined(SK_USE_DIFFUSE_ASHIKHMIN_SHIRLEY) || defined(SK_USE_SPECULAR_ASHIKHMIN_SHIRLEY) || defined(SK_USE_SPECULAR_COOK_TORRANCE)
#define SK_NEEDS_F0 1
#endif
#if defined(SK_USE_SPECULAR_ASHIKHMIN_SHIRLEY)
#define SK_NEEDS_NU_NV 1
#endif
#if defined(SK_NEEDS_ROUGHNESS) && !defined(SK_CONST_ROUGHNESS)
#define SK_UNIFORM_ROUGHNESS 1
#endif
#if defined(SK_NEEDS_F0) && !defined(SK_CONST_F0)
#define SK_UNIFORM_F0 1
#endif
#if defined(SK_NEEDS_NU_NV) && !defined(SK_CONST_NU)
#define SK_UNIFORM_NU 1
#endif
#if defined(SK_NEEDS_NU_NV) && !defined(SK_CONST_NV)
#define SK_UNIFORM_NV 1
#endif

// The uniforms themselves: loose, or one std140 block (binding 3, common/uniform_blocks.h)
// when the target has blocks and the build asks for them. A block needs a member, so it is
// declared only when some parameter is a uniform.
#if defined(SK_HAS_DIFFUSE_SELECTOR) || defined(SK_HAS_SPECULAR_SELECTOR) || defined(SK_UNIFORM_ROUGHNESS)
#define SK_HAS_PARAM_UNIFORMS 1
#elif defined(SK_UNIFORM_F0) || defined(SK_UNIFORM_NU) || defined(SK_UNIFORM_NV)
#define SK_HAS_PARAM_UNIFORMS 1
#endif
#if SK_UNIFORM_BLOCKS && defined(SK_HAS_PARAM_UNIFORMS)
#define SK_PARAM_BLOCK 1
#define SK_PARAM
SK_STD140(3) uniform sk_ParamBlock {
#else
#define SK_PARAM uniform
#endif
#ifdef SK_HAS_DIFFUSE_SELECTOR
  SK_PARAM int sk_diffuse_model;
#endif
#ifdef SK_HAS_SPECULAR_SELECTOR
  SK_PARAM int sk_specular_model;
#endif
#ifdef SK_UNIFORM_ROUGHNESS
  SK_PARAM float sk_roughness;
#endif
#ifdef SK_UNIFORM_F0
  SK_PARAM float sk_F0;
#endif
#ifdef SK_UNIFORM_NU
  SK_PARAM float sk_nu;
#endif
#ifdef SK_UNIFORM_NV
  SK_PARAM float sk_nv;
#endif
#ifdef SK_PARAM_BLOCK
};
#endif

#ifdef SK_DIFFUSE
#define SK_DIFFUSE_MODEL SK_DIFFUSE
#else
#define SK_DIFFUSE_MODEL sk_diffuse_model
#endif
#ifdef SK_SPECULAR
#define SK_SPECULAR_MODEL SK_SPECULAR
#else
#define SK_SPECULAR_MODEL sk_specular_model
#endif
#ifdef SK_CONST_ROUGHNESS
const float sk_roughness = SK_CONST_ROUGHNESS;
#endif
#ifdef SK_CONST_F0
const float sk_F0 = SK_CONST_F0;
#endif
#ifdef SK_CONST_NU
const float sk_nu = SK_CONST_NU;
#endif
#ifdef SK_CONST_NV
const float sk_nv = SK_CONST_NV;
#endif
#ifdef SK_NEEDS_F0
// The notes bind F0 to M_s (a colour); the scalar models take its mean.
float sk_program_F0(vec3 Ms) { return sk_F0 >= 0.0 ? sk_F0 : (Ms.r + Ms.g + Ms.b) / 3.0; }
#endif

// Geometric diffuse factor of the selected model (everything but M_d rho_d), on the light's
// geometry g = sk_make_geometry(N, L, V), shared with the specular term.
float sk_program_diffuse(sk_geometry g, vec3 Ms) {
  float d = 0.0;
#ifdef SK_USE_DIFFUSE_LAMBERT
  if (SK_DIFFUSE_MODEL == SK_DIFFUSE_LAMBERT) d = sk_lambert_g(g);
#endif
#ifdef SK_USE_DIFFUSE_OREN_NAYAR
  if (SK_DIFFUSE_MODEL == SK_DIFFUSE_OREN_NAYAR) d = sk_program_oren_nayar(g, sk_roughness);
#endif
#ifdef SK_USE_DIFFUSE_ASHIKHMIN_SHIRLEY
  if (SK_DIFFUSE_MODEL == SK_DIFFUSE_ASHIKHMIN_SHIRLEY) d = sk_ashikhmin_shirley_diffuse_g(g, sk_program_F0(Ms));
#endif
#ifdef SK_USE_DIFFUSE_TOON
  if (SK_DIFFUSE_MODEL == SK_DIFFUSE_TOON) d = sk_toon_g(g);
#endif
  return d;
}

// Geometric specular factor of the selected model (everything but M_s rho_s), on the same g.
float sk_program_specular(sk_geometry g, vec3 Ms, float shininess) {
  float s = 0.0;
#ifdef SK_USE_SPECULAR_PHONG
  if (SK_SPECULAR_MODEL == SK_SPECULAR_PHONG) s = sk_phong_g(g, shininess);
#endif
#ifdef SK_USE_SPECULAR_BLINN_PHONG
  if (SK_SPECULAR_MODEL == SK_SPECULAR_BLINN_PHONG) s = sk_blinn_phong_g(g, shininess);
#endif
#ifdef SK_USE_SPECULAR_ASHIKHMIN_SHIRLEY
  if (SK_SPECULAR_MODEL == SK_SPECULAR_ASHIKHMIN_SHIRLEY) s = sk_ashikhmin_shirley_specular_g(g, sk_nu, sk_nv, sk_program_F0(Ms));
#endif
#ifdef SK_USE_SPECULAR_WARD
  if (SK_SPECULAR_MODEL == SK_SPECULAR_WARD) s = sk_program_ward(g, sk_roughness);
#endif
#ifdef SK_USE_SPECULAR_COOK_TORRANCE
  if (SK_SPECULAR_MODEL == SK_SPECULAR_COOK_TORRANCE) s = sk_cook_torrance_g(g, sk_roughness, sk_program_F0(Ms));
#endif
  return s;
}

#endif  // SK_PROGRAM_MODELS_GLSL
