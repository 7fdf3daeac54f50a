#include "scene/scene_build.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "bench/timing_child.h"
#include "build/output_folder.h"
#include "run/function_eval.h"
#include "scene/report.h"

namespace sk {
namespace fs = std::filesystem;

namespace {

std::uint64_t hash_text(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

bool make_stages(const SceneBuildOptions& o, const Scene& sc, const Target& t, const Defines& d, bool gouraud,
                 ProgramBuild* pb, std::vector<Diagnostic>* diags) {
  const char* dir = gouraud ? "glsl/programs/gouraud/gouraud" : "glsl/programs/uber/uber";
  for (Stage st : {Stage::Vertex, Stage::Fragment}) {
    VariantRequest rq;
    rq.source = o.root / fmt::format("{}.{}", dir, st == Stage::Vertex ? "vert" : "frag");
    rq.stage = st;
    rq.target = t;
    rq.include_dirs = {o.root / "glsl"};
    rq.defines = d;
    rq.max_lights = static_cast<int>(sc.lights.size());
    Variant v = generate_variant(rq);
    diags->insert(diags->end(), v.diags.begin(), v.diags.end());
    if (!v.ok()) return false;
    pb->stages.push_back(std::move(v));
  }
  return true;
}

ProgramFigures static_figures(const ProgramBuild& pb, std::size_t uniforms) {
  ProgramFigures f;
  if (pb.nir_instructions.size() == pb.stages.size()) {
    f.nir_instructions = 0;
    for (long n : pb.nir_instructions) f.nir_instructions = n < 0 || f.nir_instructions < 0 ? -1 : f.nir_instructions + n;
  }
  for (const auto& v : pb.stages) f.flat_bytes += v.text.size();
  f.uniforms = uniforms;
  if (!pb.spirv.empty()) {
    f.spirv_instructions = 0;
    for (const auto& w : pb.spirv) f.spirv_instructions += spirv_instruction_count(w);
  }
  return f;
}

}  // namespace

ShadingState scene_state(const Scene& sc) {
  ShadingState s;
  s.lights.clear();
  for (const auto& l : sc.lights) {
    LightState ls;
    ls.ambient = {0.02f, 0.02f, 0.02f, 1};
    ls.diffuse = ls.specular = {l.color[0], l.color[1], l.color[2], 1};
    ls.position = {l.position[0], l.position[1], l.position[2], l.point ? 1.0f : 0.0f};
    s.lights.push_back(ls);
  }
  s.material.specular = {0.5f, 0.5f, 0.5f, 1};
  s.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3.2f));
  s.projection = glm::perspective(glm::radians(40.0f), 1.0f, 0.5f, 10.0f);
  return s;
}


void set_material_uniforms(const SceneMaterial& m, const std::vector<UniformInfo>& active, ShadingState* s) {
  auto has = [&](const std::string& n) {
    return std::any_of(active.begin(), active.end(), [&](const UniformInfo& u) { return u.name == n; });
  };
  for (const ParamRange& r : m.params) {
    float mid = static_cast<float>(0.5 * (r.lo + r.hi));
    if (r.name == "shininess") s->material.shininess = mid;
    std::string u = param_uniform(r.name);
    if (!u.empty() && has(u)) s->uniforms_f[u] = {mid};
  }
  const ModelInfo* d = find_model(diffuse_models(), m.diffuse);
  const ModelInfo* sp = find_model(specular_models(), m.specular);
  if (has("sk_diffuse_model")) s->uniforms_i["sk_diffuse_model"] = {static_cast<int>(d - diffuse_models().data())};
  if (has("sk_specular_model")) s->uniforms_i["sk_specular_model"] = {static_cast<int>(sp - specular_models().data())};
  for (const char* u : {"sk_roughness", "sk_F0", "sk_nu", "sk_nv"})
    if (has(u) && !s->uniforms_f.count(u)) s->uniforms_f[u] = {std::string(u) == "sk_F0" ? -1.0f : 100.0f};
}

namespace {

// ns/pixel of every program (and its uber twin) on one core target, cached by shader text.
// The program with every model for one target (the uber-program, or Gouraud with every model):
// what each specialized program of that target is compared with. Built once per target.
struct Twin {
  ProgramBuild build;
  std::vector<UniformInfo> uniforms, varyings;
  ProgramFigures fig;
};

// twin_of[i]: the index in `twins` of b.programs[i]'s target.
void measure_programs(SceneBuild& b, FiguresCache& cache, const std::vector<Twin>& twins,
                      const std::vector<std::size_t>& twin_of) {
  std::vector<TimedDraw> draws;
  std::vector<std::pair<ProgramFigures*, std::string>> slots;
  std::vector<bool> done(b.plan.programs.size(), false);
  for (std::size_t i = 0; i < b.programs.size(); ++i) {
    SceneProgramBuild& p = b.programs[i];
    const Target& t = p.build.target;
    if (t.es || t.version < 330 || t.legacy_builtins() || done[p.plan_index]) continue;
    done[p.plan_index] = true;  // one core target per program is enough for the report
    const SceneMaterial* m = nullptr;
    for (const auto& mm : b.scene.materials)
      if (mm.name == b.plan.programs[p.plan_index].materials.front()) m = &mm;
    struct Side {
      const ProgramBuild* pb;
      const std::vector<UniformInfo>* u;
      ProgramFigures* fig;
    };
    const Twin& tw = twins[twin_of[i]];
    for (Side side : {Side{&p.build, &p.uniforms, &p.fig}, Side{&tw.build, &tw.uniforms, &p.uber}}) {
      std::string key = fmt::format("draw|{}|{}|{:016x}", t.name(), m->name,
                                    hash_text(side.pb->stages[0].text + side.pb->stages[1].text));
      if (const Figures* f = cache.find(key)) {
        side.fig->ns_per_pixel = f->ns;
        ++b.cache_hits;
        continue;
      }
      ++b.cache_misses;
      TimedDraw d;
      d.name = key;
      d.vertex = side.pb->stages[0].text_plain;
      d.fragment = side.pb->stages[1].text_plain;
      d.width = d.height = 256;
      d.sphere = true;
      d.state = scene_state(b.scene);
      set_material_uniforms(*m, *side.u, &d.state);
      draws.push_back(std::move(d));
      slots.emplace_back(side.fig, key);
    }
  }
  if (draws.empty()) return;
  TimingOptions to;
  to.context = context_for(*parse_target("450"), gl::Backend::OSMesa, -1);
  to.warmup = 4;
  to.frames = 7;
  TimingRun tr = run_timed_draws(draws, to);
  for (std::size_t i = 0; i < draws.size(); ++i) {
    if (!tr.context_ok || !draws[i].ok || draws[i].covered <= 0) {
      b.diags.push_back({"", 0, 0, Severity::Warning,
                         fmt::format("timing {}: {}", draws[i].name, tr.context_ok ? draws[i].error : tr.context_error),
                         "scene"});
      continue;
    }
    double ns = spread_of(draws[i].frame_ns).median / static_cast<double>(draws[i].covered);
    slots[i].first->ns_per_pixel = ns;
    cache.put(slots[i].second, Figures{0, 0, ns});
  }
}

}  // namespace

SceneBuild build_scene(const fs::path& scene_file, const SceneBuildOptions& o) {
  SceneBuild b;
  try {
    b.scene = load_scene(scene_file);
  } catch (const InputError& e) {
    b.diags.push_back(e.diag);
    return b;
  }
  FiguresCache cache;
  std::string err;
  if (!cache.load(o.out / ".shadekit-cache/figures.json", &err)) {
    b.diags.push_back({"", 0, 0, Severity::Error, err, "scene"});
    return b;
  }
  ChoiceOptions co;
  co.root = o.root;
  co.target = *parse_target("450");
  co.seed = o.seed;
  co.size = o.figure_size;
  co.cache = &cache;
  co.cost = o.cost;
  co.shadekit = o.shadekit;
  std::vector<std::vector<FormChoice>> choices;
  for (const auto& m : b.scene.materials) {
    choices.emplace_back();
    if (!choose_forms(b.scene, m, co, &choices.back(), &b.diags)) return b;
  }
  b.cache_hits = cache.hits;
  b.cache_misses = cache.misses;
  b.plan = plan_scene(b.scene, choices, o.bake_constants);
  std::vector<Twin> twins;
  for (const Target& t : b.scene.targets) {
    Twin tw;
    tw.build.program = b.scene.per_vertex ? "gouraud" : "uber";
    tw.build.target = t;
    if (!make_stages(o, b.scene, t, uber_defines(b.scene), b.scene.per_vertex, &tw.build, &b.diags)) return b;
    validate_program(tw.build, !t.es && t.version >= 330, o.mesa, &b.diags);
    tw.uniforms = reflect_uniforms(t, tw.build.stages);
    tw.varyings = reflect_varyings(t, tw.build.stages[1]);
    tw.fig = static_figures(tw.build, tw.uniforms.size());
    twins.push_back(std::move(tw));
  }
  std::vector<std::size_t> twin_of;
  for (std::size_t pi = 0; pi < b.plan.programs.size(); ++pi) {
    const PlannedProgram& pp = b.plan.programs[pi];
    for (std::size_t ti = 0; ti < b.scene.targets.size(); ++ti) {
      const Target& t = b.scene.targets[ti];
      auto t0 = std::chrono::steady_clock::now();
      SceneProgramBuild sp;
      sp.plan_index = pi;
      sp.build.program = pp.name;
      sp.build.target = t;
      if (!make_stages(o, b.scene, t, pp.defines, b.scene.per_vertex, &sp.build, &b.diags)) return b;
      bool spirv = !t.es && t.version >= 330;
      validate_program(sp.build, spirv, o.mesa, &b.diags);
      sp.uniforms = reflect_uniforms(t, sp.build.stages);
      sp.varyings = reflect_varyings(t, sp.build.stages[1]);
      sp.fig = static_figures(sp.build, sp.uniforms.size());
      sp.uber = twins[ti].fig;
      sp.uber_varyings = twins[ti].varyings;
      twin_of.push_back(ti);
      sp.build.milliseconds =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      b.programs.push_back(std::move(sp));
    }
  }
  if (!b.ok()) return b;
  if (o.measure_programs) measure_programs(b, cache, twins, twin_of);
  b.cache_json = cache.to_json();
  return b;
}

bool write_scene(const SceneBuild& b, const fs::path& out, std::string* err) {
  if (!b.ok()) {
    *err = "the scene build has errors: nothing was written";
    return false;
  }
  OutputFiles files;
  for (const auto& p : b.programs) {
    fs::path dir = out / p.build.target.name();
    for (std::size_t s = 0; s < p.build.stages.size(); ++s) {
      const Variant& v = p.build.stages[s];
      std::string base = fmt::format("{}.{}", p.build.program, stage_extension(v.stage));
      files.emplace_back(dir / base, v.text);
      if (s < p.build.spirv.size()) {
        const auto& w = p.build.spirv[s];
        files.emplace_back(dir / (base + ".spv"), std::string(reinterpret_cast<const char*>(w.data()), w.size() * 4));
      }
    }
  }
  files.emplace_back(out / "scene-manifest.json", scene_manifest_json(b));
  files.emplace_back(out / "scene-report.md", report_markdown(b));
  files.emplace_back(out / ".shadekit-cache/figures.json", b.cache_json);
  return write_output_folder(out, files, 1, err);  // one transaction, as shadekit build's
}

}  // namespace sk
