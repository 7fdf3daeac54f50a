// Program-level lighting: ambient + for each light M_d rho_d diffuse + M_s rho_s specular,
// the same for every model (the spec's convention: library functions return the geometric
// factor). Reads the light and material state through the SK_ macros, so the 1.20 variant
// reads gl_LightSource / gl_FrontMaterial and the core ones the mirrored uniforms.
#ifndef SK_PROGRAM_LIGHTING_GLSL
#define SK_PROGRAM_LIGHTING_GLSL

#include "light_vector.glsl"
#include "models.glsl"

// The ambient term: the light model's and each light's (as the fixed pipeline adds them).
vec3 sk_program_ambient() {
  vec3 a = SK_LIGHT_MODEL.ambient.rgb * SK_FRONT_MATERIAL.ambient.rgb + SK_FRONT_MATERIAL.emission.rgb;
  for (int i = 0; i < SK_NUM_LIGHTS; ++i)
    a += SK_LIGHT_SOURCE(i).ambient.rgb * SK_FRONT_MATERIAL.ambient.rgb;
  return a;
}

// One light's contribution for unit N, L, V; Md and Ms are the light's diffuse and specular
// colours. The caller reads them inside its light loop: a fragment shader may index the light
// array only with a loop index or a constant (GLSL ES 1.00, Appendix A.5), never with a
// function parameter, and WebGL 1 holds ES 1.00 shaders to that.
vec3 sk_program_light(vec3 Md, vec3 Ms, vec3 N, vec3 L, vec3 V) {
  sk_geometry g = sk_make_geometry(N, L, V);  // N.L, N.V, h once for both terms
  float d = sk_program_diffuse(g, Ms);
  float s = sk_program_specular(g, Ms, SK_FRONT_MATERIAL.shininess);
  return Md * SK_FRONT_MATERIAL.diffuse.rgb * d + Ms * SK_FRONT_MATERIAL.specular.rgb * s;
}

#endif  // SK_PROGRAM_LIGHTING_GLSL
