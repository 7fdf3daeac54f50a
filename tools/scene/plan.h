// Materials -> distinct programs. Materials that differ only in parameter values share a
// program (the values are uniforms); with bake_constants each fixed value is folded in as a
// #define (SK_CONST_ROUGHNESS, ...: a const in models.glsl), so such materials get their own.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "manifest/manifest.h"
#include "scene/scene.h"
#include "scene/variant_choice.h"

namespace sk {

struct PlannedProgram {
  std::string name;                    // "oren_nayar_fast-ward", "+ -<material>" when baked
  std::string diffuse, specular;       // scene model names
  Defines defines;                     // SK_DIFFUSE, SK_SPECULAR, SK_NUM_LIGHTS, forms, consts
  std::vector<std::string> materials;  // in scene order
  std::vector<std::string> forms;      // "oren_nayar=fast", ...
  std::vector<std::string> uniforms;   // model parameters left as uniforms (sk_roughness, ...)
};

struct ScenePlan {
  std::vector<PlannedProgram> programs;
  std::map<std::string, std::size_t> program_of;  // material -> index in programs
  std::vector<std::string> why;                   // one line per material and model with forms
};

// choices[i]: the formulations of scene.materials[i] (choose_forms).
ScenePlan plan_scene(const Scene& scene, const std::vector<std::vector<FormChoice>>& choices, bool bake_constants);

// The uber-program's defines for the same scene: only the light count fixed (per-vertex
// scenes: the Gouraud program with every model, SK_SELECT_AT_RUNTIME).
Defines uber_defines(const Scene& scene);

// SK_LIGHTS_DIRECTIONAL / SK_LIGHTS_POINT when every light is of that kind, "" when mixed.
std::string light_kind_macro(const Scene& scene);

}  // namespace sk
