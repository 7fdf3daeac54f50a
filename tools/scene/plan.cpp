#include "scene/plan.h"

#include <fmt/format.h>

namespace sk {

Defines uber_defines(const Scene& scene) {
  Defines d = {{"SK_NUM_LIGHTS", std::to_string(scene.lights.size())}};
  if (scene.per_vertex) d.emplace_back("SK_SELECT_AT_RUNTIME", "1");  // gouraud.vert keeps every model
  return d;
}

std::string light_kind_macro(const Scene& scene) {
  std::size_t points = 0;
  for (const auto& l : scene.lights) points += l.point ? 1 : 0;
  if (points == 0) return "SK_LIGHTS_DIRECTIONAL";
  if (points == scene.lights.size()) return "SK_LIGHTS_POINT";
  return "";  // mixed: position.w decides at run time
}

ScenePlan plan_scene(const Scene& scene, const std::vector<std::vector<FormChoice>>& choices, bool bake) {
  ScenePlan plan;
  std::map<std::string, std::size_t> by_key;
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const SceneMaterial& m = scene.materials[i];
    PlannedProgram p;
    p.diffuse = m.diffuse;
    p.specular = m.specular;
    const ModelInfo* d = find_model(diffuse_models(), m.diffuse);
    const ModelInfo* s = find_model(specular_models(), m.specular);
    p.defines = {{"SK_DIFFUSE", d->macro}, {"SK_SPECULAR", s->macro},
                 {"SK_NUM_LIGHTS", std::to_string(scene.lights.size())}};
    if (std::string k = light_kind_macro(scene); !k.empty()) p.defines.emplace_back("SK_LIGHT_KIND", k);
    std::string dname = m.diffuse, sname = m.specular;
    for (const FormChoice& fc : choices[i]) {
      p.defines.emplace_back(fc.define, fc.macro());
      p.forms.push_back(fmt::format("{}={}", fc.model, fc.form()));
      std::string suffix = fc.form() == "exact" ? "" : "_" + fc.form();
      if (fc.model == m.diffuse) dname += suffix;
      if (fc.model == m.specular) sname += suffix;
      if (fc.model == "fresnel") sname += suffix.empty() ? "" : "_fresnel" + suffix;
      plan.why.push_back(fc.why);
    }
    p.name = dname + "-" + sname;
    bool baked = false;
    for (const ParamRange& r : m.params) {
      std::string u = param_uniform(r.name);
      if (u.empty()) continue;  // shininess: the material state
      if (bake && r.given && r.fixed()) {
        std::string macro = "SK_CONST_" + r.name;
        for (auto& c : macro) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        std::string v = fmt::format("{}", r.lo);
        if (v.find_first_of(".e") == std::string::npos) v += ".0";  // a float literal
        p.defines.emplace_back(macro, v);
        baked = true;
      } else {
        p.uniforms.push_back(u);
      }
    }
    if (baked) p.name += "-" + m.name;
    std::string key;
    for (const auto& [k, v] : p.defines) key += k + "=" + v + ";";
    auto it = by_key.find(key);
    if (it == by_key.end()) {
      it = by_key.emplace(key, plan.programs.size()).first;
      plan.programs.push_back(p);
    }
    plan.programs[it->second].materials.push_back(m.name);
    plan.program_of[m.name] = it->second;
  }
  return plan;
}

}  // namespace sk
