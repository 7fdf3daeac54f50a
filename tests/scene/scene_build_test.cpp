// shadekit build --scene end to end (in process): specialized programs contain only their
// models, validate on every target, render like the uber-program; budgets pick formulations
// from measured figures; an impossible budget names its line; two runs are byte-identical.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <regex>
#include <set>

#include "render/draw.h"
#include "render/mesh.h"
#include "scene/report.h"
#include "scene/scene_build.h"

namespace sk {
namespace {
namespace fs = std::filesystem;
const fs::path kRoot = SHADEKIT_SOURCE_DIR;

fs::path scene_file(const std::string& name, const std::string& text) {
  fs::path dir = fs::temp_directory_path() / "sk-scene-build";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

const char* kTwoModels = R"([scene]
targets = ["120", "330", "450", "100es", "300es"]
[[light]]
direction = [0.4, 0.6, 1.0]
[[light]]
type = "point"
position = [-2.0, 1.0, 2.0]
color = [0.5, 0.5, 0.6]
[[material]]
name = "clay"
diffuse = "oren_nayar"
roughness = [0.2, 0.5]
[[material]]
name = "plastic"
diffuse = "lambert"
specular = "ward"
roughness = 0.3
)";

SceneBuildOptions options(const fs::path& out) {
  SceneBuildOptions o;
  o.root = kRoot;
  o.out = out;
  o.measure_programs = false;
  return o;
}

// Every sk_ function defined by a module.
std::set<std::string> functions_of(const fs::path& module) {
  std::set<std::string> out;
  std::ifstream in(module);
  std::string line;
  std::regex def(R"(^(?:float|vec3|vec4|bool|void) (sk_\w+)\()");
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, def)) out.insert(m[1]);
  return out;
}

TEST(sceneBuild, ProgramsContainOnlyTheirModelsAndValidateEverywhere) {
  SceneBuild b = build_scene(scene_file("two.toml", kTwoModels), options(fs::temp_directory_path() / "sk-scene-out0"));
  ASSERT_TRUE(b.ok()) << (b.diags.empty() ? "" : format_gcc(b.diags.front()));
  ASSERT_EQ(b.plan.programs.size(), 2u);
  ASSERT_EQ(b.programs.size(), 10u);
  std::map<std::string, std::set<std::string>> allowed = {{"oren_nayar-none", {"oren_nayar.glsl", "common.glsl"}},
                                                          {"lambert-ward", {"lambert.glsl", "ward.glsl", "common.glsl"}}};
  for (const auto& p : b.programs) {
    SCOPED_TRACE(p.build.program + " on " + p.build.target.name());
    EXPECT_EQ(p.build.glslang, Check::Pass);
    ASSERT_TRUE(allowed.count(p.build.program));
    std::string text = p.build.stages[0].text + p.build.stages[1].text;
    for (const auto& e : fs::directory_iterator(kRoot / "glsl/shadekit")) {
      if (allowed[p.build.program].count(e.path().filename().string())) continue;
      for (const auto& fn : functions_of(e.path())) EXPECT_EQ(text.find(fn + "("), std::string::npos) << fn;
    }
    EXPECT_EQ(text.find("uniform int sk_diffuse_model"), std::string::npos);
    EXPECT_EQ(text.find("uniform int sk_specular_model"), std::string::npos);
    EXPECT_NE(text.find("SK_NUM_LIGHTS 2"), std::string::npos);
    std::set<std::string> names;
    for (const auto& u : p.uniforms) names.insert(u.name);
    EXPECT_EQ(names.count("sk_roughness"), 1u);
    EXPECT_FALSE(names.count("sk_F0"));
    EXPECT_FALSE(names.count("sk_nu"));
    if (!p.build.target.es && p.build.target.version >= 330) {
      EXPECT_GT(p.fig.spirv_instructions, 0);
    }
    EXPECT_LT(p.fig.flat_bytes, p.uber.flat_bytes);
  }
  // oren_nayar-none: no specular, still needs the view vector; lambert-none would not.
  std::string report = report_markdown(b);
  EXPECT_NE(report.find("| lambert-ward | plastic | 450 |"), std::string::npos) << report;
}

TEST(sceneBuild, SpecializedProgramsRenderLikeTheUberProgram) {
  SceneBuild b = build_scene(scene_file("two.toml", kTwoModels), options(fs::temp_directory_path() / "sk-scene-out1"));
  ASSERT_TRUE(b.ok());
  Mesh sphere = make_sphere(40, 20);
  RenderTarget rt;
  rt.width = rt.height = 96;
  for (const char* tn : {"120", "450"}) {
    const Target t = *parse_target(tn);
    std::string err;
    gl::ContextRequest rq;
    rq.profile = t.legacy_builtins() ? gl::Profile::Compatibility : gl::Profile::Core;
    auto ctx = gl::create_context(rq, &err);
    ASSERT_TRUE(ctx) << err;
    for (const auto& p : b.programs) {
      if (p.build.target.name() != tn) continue;
      SCOPED_TRACE(p.build.program + " on " + tn);
      const SceneMaterial* m = nullptr;
      for (const auto& mm : b.scene.materials)
        if (b.plan.program_of.at(mm.name) == p.plan_index) m = &mm;
      ShadingState base;
      base.lights.clear();
      for (const auto& l : b.scene.lights) {
        LightState ls;
        ls.diffuse = ls.specular = {l.color[0], l.color[1], l.color[2], 1};
        ls.position = {l.position[0], l.position[1], l.position[2], l.point ? 1.0f : 0.0f};
        base.lights.push_back(ls);
      }
      base.material.specular = {0.5f, 0.5f, 0.5f, 1};
      base.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3.2f));
      base.projection = glm::perspective(glm::radians(40.0f), 1.0f, 0.5f, 10.0f);
      ShadingState ss = base, su = base;
      set_material_uniforms(*m, p.uniforms, &ss);
      // The uber-program of the same target and light count, selectors set.
      ProgramBuild ub;
      for (Stage st : {Stage::Vertex, Stage::Fragment}) {
        VariantRequest vr;
        vr.source = kRoot / (st == Stage::Vertex ? "glsl/programs/uber/uber.vert" : "glsl/programs/uber/uber.frag");
        vr.stage = st;
        vr.target = t;
        vr.include_dirs = {kRoot / "glsl"};
        vr.defines = uber_defines(b.scene);
        vr.max_lights = 2;
        ub.stages.push_back(generate_variant(vr));
        ASSERT_TRUE(ub.stages.back().ok());
      }
      set_material_uniforms(*m, reflect_uniforms(t, ub.stages), &su);
      Image a, c;
      ASSERT_TRUE(render_with_program(*ctx, p.build.stages[0].text_plain, p.build.stages[1].text_plain,
                                      t.legacy_builtins(), sphere, ss, rt, &a, &err))
          << err;
      ASSERT_TRUE(render_with_program(*ctx, ub.stages[0].text_plain, ub.stages[1].text_plain, t.legacy_builtins(),
                                      sphere, su, rt, &c, &err))
          << err;
      EXPECT_FALSE(has_nan(a));
      EXPECT_LE(max_channel_difference(a, c), 1e-5);
      float bright = 0;
      for (std::size_t i = 0; i < a.rgba.size(); i += 4) bright = std::max(bright, a.rgba[i]);
      EXPECT_GT(bright, 0.1f);
    }
  }
}

std::string budget_scene(const std::string& model_key, double budget, const char* range = "[0.2, 0.5]") {
  return std::string("[scene]\ntargets = [\"450\"]\n[[light]]\ndirection = [0, 0, 1]\n[[material]]\nname = \"m\"\n") +
         model_key + "\nroughness = " + range + "\nmax_rel_error = " + fmt::format("{}", budget) + "\n";
}

const FormChoice* choice(const SceneBuild& b) {
  for (const auto& w : b.plan.why) std::cout << w << "\n";
  return nullptr;
}

fs::path budget_dir() { return fs::temp_directory_path() / "sk-scene-budget"; }

TEST(sceneBudget, TightBudgetSelectsExactLooseSelectsFast) {
  SceneBuild tight = build_scene(scene_file("tight.toml", budget_scene("specular = \"ward\"", 1e-3, "[0.001, 0.05]")), options(budget_dir()));
  ASSERT_TRUE(tight.ok()) << (tight.diags.empty() ? "" : format_gcc(tight.diags.front()));
  choice(tight);
  EXPECT_EQ(tight.plan.programs[0].forms, (std::vector<std::string>{"ward=exact"}));
  SceneBuild loose = build_scene(scene_file("loose.toml", budget_scene("diffuse = \"oren_nayar\"", 1.0)), options(budget_dir()));
  ASSERT_TRUE(loose.ok());
  choice(loose);
  EXPECT_NE(loose.plan.programs[0].forms, (std::vector<std::string>{"oren_nayar=exact"}));
  EXPECT_NE(loose.plan.programs[0].name, "oren_nayar-none");
}

TEST(sceneBudget, ImpossibleBudgetNamesTheSceneLine) {
  SceneBuild b = build_scene(scene_file("impossible.toml", budget_scene("specular = \"ward\"", 1e-12)),
                             options(budget_dir()));
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.diags.front().line, 9);
  EXPECT_EQ(b.diags.front().column, 17);
  EXPECT_NE(b.diags.front().message.find("no formulation of ward meets max_rel_error = 1e-12"), std::string::npos)
      << b.diags.front().message;
  std::string err;
  EXPECT_FALSE(write_scene(b, budget_dir() / "never", &err));
  EXPECT_FALSE(fs::exists(budget_dir() / "never"));
}

std::map<std::string, std::string> files_under(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      out[fs::relative(e.path(), dir).string()] = std::string(std::istreambuf_iterator<char>(in), {});
    }
  return out;
}

TEST(sceneDeterminism, TwoRunsWriteByteIdenticalOutputs) {
  fs::path out = fs::temp_directory_path() / "sk-scene-det";
  fs::remove_all(out);
  std::string text = std::string(kTwoModels) + "max_rel_error = 1e-2\n";
  SceneBuildOptions o = options(out);
  std::string err;
  SceneBuild first = build_scene(scene_file("det.toml", text), o);
  ASSERT_TRUE(first.ok()) << (first.diags.empty() ? "" : format_gcc(first.diags.front()));
  ASSERT_TRUE(write_scene(first, out, &err)) << err;
  auto a = files_under(out);
  SceneBuild second = build_scene(scene_file("det.toml", text), o);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second.cache_misses, 0u);
  ASSERT_TRUE(write_scene(second, out, &err)) << err;
  auto b = files_under(out);
  EXPECT_EQ(a.size(), b.size());
  for (const auto& [k, v] : a) EXPECT_TRUE(b[k] == v) << k;
  EXPECT_TRUE(a.count("scene-manifest.json"));
  EXPECT_TRUE(a.count(".shadekit-cache/figures.json"));
  EXPECT_TRUE(a.count("450/lambert-ward_fast.frag.spv") || a.count("450/lambert-ward.frag.spv"));
  std::cout << report_table(second);
}

}  // namespace
}  // namespace sk
