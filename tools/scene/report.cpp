#include "scene/report.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace sk {

namespace {

std::string ns(double v) { return v < 0 ? "-" : fmt::format("{:.2f}", v); }
std::string ins(long v) { return v < 0 ? "-" : std::to_string(v); }

// What each specialized program is compared with: the program with every model.
const char* twin(const SceneBuild& b) {
  return b.scene.per_vertex ? "Gouraud program with every model" : "uber-program";
}

std::string materials_of(const SceneBuild& b, const SceneProgramBuild& p) {
  std::string s;
  for (const auto& m : b.plan.programs[p.plan_index].materials) s += (s.empty() ? "" : ",") + m;
  return s;
}

struct Row {
  std::string program, materials, target, bytes, uniforms, spirv, nir, nsp;
};

std::vector<Row> rows(const SceneBuild& b) {
  std::vector<Row> out;
  for (const auto& p : b.programs)
    out.push_back({p.build.program, materials_of(b, p), p.build.target.name(),
                   fmt::format("{} / {}", p.fig.flat_bytes, p.uber.flat_bytes),
                   fmt::format("{} / {}", p.fig.uniforms, p.uber.uniforms),
                   fmt::format("{} / {}", ins(p.fig.spirv_instructions), ins(p.uber.spirv_instructions)),
                   fmt::format("{} / {}", ins(p.fig.nir_instructions), ins(p.uber.nir_instructions)),
                   fmt::format("{} / {}", ns(p.fig.ns_per_pixel), ns(p.uber.ns_per_pixel))});
  return out;
}

}  // namespace

std::string report_table(const SceneBuild& b) {
  std::string s;
  for (const auto& w : b.plan.why) s += w + "\n";
  std::vector<Row> rs = rows(b);
  Row head{"program", "materials", "target", "bytes", "uniforms", "SPIR-V ins", "NIR ins", "ns/pixel"};
  std::size_t w[8] = {0};
  auto fit = [&](const Row& r) {
    const std::string* c[] = {&r.program, &r.materials, &r.target, &r.bytes, &r.uniforms, &r.spirv, &r.nir, &r.nsp};
    for (int i = 0; i < 8; ++i) w[i] = std::max(w[i], c[i]->size() + 2);
  };
  fit(head);
  for (const auto& r : rs) fit(r);
  auto line = [&](const Row& r) {
    return fmt::format("{:<{}}{:<{}}{:<{}}{:<{}}{:<{}}{:<{}}{:<{}}{}\n", r.program, w[0], r.materials, w[1], r.target,
                       w[2], r.bytes, w[3], r.uniforms, w[4], r.spirv, w[5], r.nir, w[6], r.nsp);
  };
  s += line(head);
  for (const auto& r : rs) s += line(r);
  s += fmt::format("(cells: specialized / {} for the same material; ns/pixel: a lit sphere drawn with the first "
                   "core target's shaders)\n",
                   twin(b));
  return s;
}

std::string report_markdown(const SceneBuild& b) {
  std::string s = "# Scene report\n\n";
  s += fmt::format("Scene: `{}`, {} light(s), {} shading, {} material(s) -> {} program(s).\n\n",
                   b.scene.path.filename().string(), b.scene.lights.size(),
                   b.scene.per_vertex ? "per-vertex (Gouraud)" : "per-pixel", b.scene.materials.size(),
                   b.plan.programs.size());
  if (!b.plan.why.empty()) {
    s += "## Formulations\n\n";
    for (const auto& w : b.plan.why) s += "- " + w + "\n";
    s += "\n";
  }
  s += fmt::format("## Programs\n\nEach cell: specialized / {} (selector uniforms) for the same material.\n\n",
                   twin(b));
  s += "| program | materials | target | flattened bytes | active uniforms | SPIR-V instructions | Mesa NIR "
       "instructions | ns/pixel |\n";
  s += "|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows(b))
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", r.program, r.materials, r.target, r.bytes,
                     r.uniforms, r.spirv, r.nir, r.nsp);
  s += "\nns/pixel: median of 7 timed frames (after 4 warm-up frames) of a 256x256 lit sphere / covered pixels, "
       "llvmpipe (OSMesa, GL 4.5 core), drawn with each program's first core target's shaders; cached in "
       ".shadekit-cache/figures.json. SPIR-V: instructions of both stages' modules (core "
       "targets). Mesa NIR: instructions of both stages as Mesa hands them to the driver (ST_DEBUG=nir), \"-\" "
       "where Mesa did not validate (--no-mesa, targets above 4.50).\n";
  return s;
}

std::string scene_manifest_json(const SceneBuild& b) {
  nlohmann::ordered_json j;
  j["scene"] = b.scene.path.filename().string();
  j["shading"] = b.scene.per_vertex ? "per_vertex" : "per_pixel";
  j["lights"] = b.scene.lights.size();
  auto mats = nlohmann::ordered_json::object();
  for (const auto& m : b.scene.materials) {
    nlohmann::ordered_json mj;
    mj["program"] = b.plan.programs[b.plan.program_of.at(m.name)].name;
    mj["diffuse"] = m.diffuse;
    mj["specular"] = m.specular;
    auto params = nlohmann::ordered_json::object();
    for (const auto& p : m.params) {
      std::string u = param_uniform(p.name);
      params[p.name] = {{"uniform", u.empty() ? "sk_FrontMaterial.shininess" : u},
                        {"range", {p.lo, p.hi}}};
    }
    mj["parameters"] = params;
    mats[m.name] = mj;
  }
  j["materials"] = mats;
  auto progs = nlohmann::ordered_json::array();
  for (const auto& p : b.programs) {
    const PlannedProgram& pp = b.plan.programs[p.plan_index];
    nlohmann::ordered_json pj;
    pj["program"] = p.build.program;
    pj["materials"] = pp.materials;
    pj["target"] = p.build.target.name();
    pj["forms"] = pp.forms;
    auto defs = nlohmann::ordered_json::object();
    for (const auto& [k, v] : pp.defines) defs[k] = v;
    pj["defines"] = defs;
    auto files = nlohmann::ordered_json::object();
    for (std::size_t s = 0; s < p.build.stages.size(); ++s) {
      const char* ext = stage_extension(p.build.stages[s].stage);
      std::string f = fmt::format("{}/{}.{}", p.build.target.name(), p.build.program, ext);
      files[ext] = f;
      if (s < p.build.spirv.size()) files[std::string(ext) + "_spv"] = f + ".spv";
    }
    pj["files"] = files;
    auto us = nlohmann::ordered_json::array();
    for (const auto& u : p.uniforms) us.push_back({{"name", u.name}, {"type", u.type}});
    pj["uniforms"] = us;
    auto vs = nlohmann::ordered_json::array();
    for (const auto& v : p.varyings) vs.push_back({{"name", v.name}, {"type", v.type}});
    pj["varyings"] = vs;
    progs.push_back(pj);
  }
  j["programs"] = progs;
  return j.dump(2) + "\n";
}

}  // namespace sk
