// The model numbers of SK_DIFFUSE / SK_SPECULAR (models.glsl), and whether the selected
// models read the view vector (a vertex stage that includes only this file can drop v_view).
#ifndef SK_PROGRAM_MODEL_IDS_GLSL
#define SK_PROGRAM_MODEL_IDS_GLSL

#define SK_DIFFUSE_LAMBERT 0
#define SK_DIFFUSE_OREN_NAYAR 1
#define SK_DIFFUSE_ASHIKHMIN_SHIRLEY 2
#define SK_DIFFUSE_TOON 3
#define SK_SPECULAR_NONE 0
#define SK_SPECULAR_PHONG 1
#define SK_SPECULAR_BLINN_PHONG 2
#define SK_SPECULAR_ASHIKHMIN_SHIRLEY 3
#define SK_SPECULAR_WARD 4
#define SK_SPECULAR_COOK_TORRANCE 5

// Lambert and toon ignore V; with no specular term neither does the program.
#if defined(SK_DIFFUSE) && defined(SK_SPECULAR)
#if (SK_DIFFUSE == SK_DIFFUSE_LAMBERT || SK_DIFFUSE == SK_DIFFUSE_TOON) && SK_SPECULAR == SK_SPECULAR_NONE
#define SK_PROGRAM_NO_VIEW 1
#endif
#endif

#endif  // SK_PROGRAM_MODEL_IDS_GLSL
