// The direction to each light, and what the program knows about the lights' kinds.
//
// SK_LIGHT_KIND = SK_LIGHTS_MIXED (default: each light's position.w decides at run time, the
// fixed pipeline's convention w = 0 directional, else point) | SK_LIGHTS_DIRECTIONAL (every
// light is directional) | SK_LIGHTS_POINT (every light is a point light). A scene fixes it
// (docs/scenes.md): with directional lights only, L is the same at every surface point, so the
// fragment stage reads it from the light state and the per-light varyings are gone.
#ifndef SK_PROGRAM_LIGHT_VECTOR_GLSL
#define SK_PROGRAM_LIGHT_VECTOR_GLSL

#define SK_LIGHTS_MIXED 0
#define SK_LIGHTS_DIRECTIONAL 1
#define SK_LIGHTS_POINT 2
#ifndef SK_LIGHT_KIND
#define SK_LIGHT_KIND SK_LIGHTS_MIXED
#endif
#if SK_LIGHT_KIND == SK_LIGHTS_DIRECTIONAL
#define SK_PROGRAM_NO_LIGHT_VARYINGS 1
#endif

#ifndef SK_NUM_LIGHTS
#define SK_NUM_LIGHTS 1
#endif

// Direction (not normalized) from the surface point at eye-space position P to the light at
// lp (its eye-space position, SK_LIGHT_SOURCE(i).position). It takes the position, not the
// index i: the fragment stage calls it too, and there GLSL ES 1.00 (Appendix A.5) allows only
// loop indices and constants as indices into the light array.
vec3 sk_program_light_vector(vec4 lp, vec3 P) {
#if SK_LIGHT_KIND == SK_LIGHTS_DIRECTIONAL
  return lp.xyz;
#elif SK_LIGHT_KIND == SK_LIGHTS_POINT
  return lp.xyz - P;
#else
  return lp.w == 0.0 ? lp.xyz : lp.xyz - P;
#endif
}

#endif  // SK_PROGRAM_LIGHT_VECTOR_GLSL
