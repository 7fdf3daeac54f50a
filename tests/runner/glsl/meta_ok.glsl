// The planted models with no defect: every metamorphic property must pass them.
#include "meta_bodies.glsl"
