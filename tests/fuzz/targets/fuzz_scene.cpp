// scene.toml (scene/scene.h), read from a file in the private temporary folder, then planned
// (scene/plan.h) with no measured formulations, baked and not: the part of
// `shadekit build --scene` that runs before anything is compiled or timed.
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "fuzz_support.h"
#include "scene/plan.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (64u << 10)) return 0;
  std::filesystem::path p = skfuzz::write_temp("scene.toml", skfuzz::as_text(data, size));
  sk::Scene scene;
  try {
    scene = sk::load_scene(p);
  } catch (const sk::InputError& e) {
    SKFUZZ_CHECK(!e.diag.message.empty(), "InputError without a message");
    SKFUZZ_CHECK(e.diag.line >= 0 && e.diag.column >= 0, sk::format_gcc(e.diag));
    return 0;
  }
  SKFUZZ_CHECK(!scene.lights.empty() && scene.lights.size() <= 8, "light count");
  SKFUZZ_CHECK(!scene.materials.empty() && !scene.targets.empty(), "no materials or targets");
  for (const auto& m : scene.materials) {
    SKFUZZ_CHECK(sk::find_model(sk::diffuse_models(), m.diffuse), "diffuse " + m.diffuse);
    SKFUZZ_CHECK(sk::find_model(sk::specular_models(), m.specular), "specular " + m.specular);
    for (const auto& r : m.params) {
      auto [lo, hi] = sk::documented_range(r.name);
      SKFUZZ_CHECK(r.lo <= r.hi && r.lo >= lo && r.hi <= hi, m.name + "." + r.name + " out of range");
    }
    if (m.max_rel_error) SKFUZZ_CHECK(*m.max_rel_error > 0, m.name + ": max_rel_error");
  }
  std::vector<std::vector<sk::FormChoice>> choices(scene.materials.size());
  for (bool bake : {false, true}) {
    sk::ScenePlan plan = sk::plan_scene(scene, choices, bake);
    SKFUZZ_CHECK(!plan.programs.empty() && plan.programs.size() <= scene.materials.size(), "plan size");
    for (const auto& m : scene.materials) {
      auto it = plan.program_of.find(m.name);
      SKFUZZ_CHECK(it != plan.program_of.end() && it->second < plan.programs.size(),
                   "material " + m.name + " has no program");
    }
  }
  sk::Defines uber = sk::uber_defines(scene);
  SKFUZZ_CHECK(!uber.empty() && uber[0].first == "SK_NUM_LIGHTS", "uber_defines");
  sk::light_kind_macro(scene);
  return 0;
}
