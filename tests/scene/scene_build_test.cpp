// shadekit build --scene end to end (in process): specialized programs contain only their
// models, validate on every target, render like the uber-program; budgets pick formulations
// from measured figures; an impossible budget names its line; two runs are byte-identical.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <regex>
#include <set>

#include "render/draw.h"
#include "render/mesh.h"
#include "scene/report.h"
#include "scene/scene_build.h"
#include "validate/mesa_check.h"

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
  o.cost = CostMeasure::Wall;  // callgrind has its own test (sceneCost)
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
  // geometry.glsl: the per-light geometry every model's entry points share
  std::map<std::string, std::set<std::string>> allowed = {
      {"oren_nayar-none", {"oren_nayar.glsl", "common.glsl", "geometry.glsl"}},
      {"lambert-ward", {"lambert.glsl", "ward.glsl", "common.glsl", "geometry.glsl"}}};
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

// Renders every program of the scene on 120 and 450 next to the program with every model
// (the uber-program; per-vertex: Gouraud with SK_SELECT_AT_RUNTIME) with the selectors set.
void expect_renders_like_the_program_with_every_model(const char* scene_text, const char* name) {
  SceneBuild b = build_scene(scene_file(name, scene_text), options(fs::temp_directory_path() / "sk-scene-out1"));
  ASSERT_TRUE(b.ok()) << (b.diags.empty() ? "" : format_gcc(b.diags.front()));
  Mesh sphere = make_sphere(40, 20);
  RenderTarget rt;
  rt.width = rt.height = 96;
  int compared = 0;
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
      ShadingState ss = scene_state(b.scene), su = ss;
      set_material_uniforms(*m, p.uniforms, &ss);
      ProgramBuild ub;
      const char* dir = b.scene.per_vertex ? "glsl/programs/gouraud/gouraud" : "glsl/programs/uber/uber";
      for (Stage st : {Stage::Vertex, Stage::Fragment}) {
        VariantRequest vr;
        vr.source = kRoot / fmt::format("{}.{}", dir, st == Stage::Vertex ? "vert" : "frag");
        vr.stage = st;
        vr.target = t;
        vr.include_dirs = {kRoot / "glsl"};
        vr.defines = uber_defines(b.scene);
        vr.max_lights = static_cast<int>(b.scene.lights.size());
        ub.stages.push_back(generate_variant(vr));
        ASSERT_TRUE(ub.stages.back().ok());
      }
      std::vector<UniformInfo> uu = reflect_uniforms(t, ub.stages);
      EXPECT_TRUE(std::any_of(uu.begin(), uu.end(), [](const UniformInfo& u) { return u.name == "sk_diffuse_model"; }));
      set_material_uniforms(*m, uu, &su);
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
      ++compared;
    }
  }
  EXPECT_EQ(compared, static_cast<int>(2 * b.plan.programs.size()));
}

TEST(sceneBuild, SpecializedProgramsRenderLikeTheUberProgram) {
  expect_renders_like_the_program_with_every_model(kTwoModels, "two.toml");  // a directional and a point light
}

const char* kDirectional = R"([scene]
targets = ["120", "450", "300es"]
[[light]]
direction = [0.4, 0.6, 1.0]
[[light]]
direction = [-0.5, 0.1, 1.0]
color = [0.4, 0.4, 0.5]
[[material]]
name = "metal"
diffuse = "lambert"
specular = "cook_torrance"
roughness = 0.3
F0 = 0.5
[[material]]
name = "satin"
diffuse = "ashikhmin_shirley"
specular = "ashikhmin_shirley"
nu = 20
nv = 200
F0 = 0.1
)";

const char* kPoint = R"([scene]
targets = ["120", "450"]
[[light]]
type = "point"
position = [2.0, 1.5, 1.0]
[[material]]
name = "clay"
diffuse = "oren_nayar"
specular = "blinn_phong"
roughness = 0.4
shininess = 32
)";

const char* kPerVertex = R"([scene]
shading = "per_vertex"
targets = ["120", "450"]
[[light]]
direction = [0.0, 0.5, 1.0]
[[light]]
type = "point"
position = [-2.0, 1.0, 2.0]
[[material]]
name = "matte"
diffuse = "lambert"
specular = "blinn_phong"
shininess = 24
[[material]]
name = "rough"
diffuse = "oren_nayar"
specular = "ward"
roughness = 0.35
)";

TEST(sceneBuild, DirectionalLightsOnlyRenderLikeTheUberProgram) {
  expect_renders_like_the_program_with_every_model(kDirectional, "directional.toml");
}

TEST(sceneBuild, PointLightsOnlyRenderLikeTheUberProgram) {
  expect_renders_like_the_program_with_every_model(kPoint, "point.toml");
}

TEST(sceneBuild, PerVertexProgramsRenderLikeTheGouraudProgramWithEveryModel) {
  expect_renders_like_the_program_with_every_model(kPerVertex, "per_vertex.toml");
}

TEST(sceneBuild, LightKindsAreFixedAtCompileTime) {
  struct Case {
    const char* text;
    const char* define;  // SK_LIGHT_KIND, "" when mixed
  };
  for (Case c : {Case{kDirectional, "SK_LIGHTS_DIRECTIONAL"}, Case{kPoint, "SK_LIGHTS_POINT"}, Case{kTwoModels, ""}}) {
    SceneBuild b = build_scene(scene_file("kinds.toml", c.text), options(fs::temp_directory_path() / "sk-scene-kinds"));
    ASSERT_TRUE(b.ok()) << (b.diags.empty() ? "" : format_gcc(b.diags.front()));
    for (const auto& p : b.programs) {
      SCOPED_TRACE(p.build.program + " on " + p.build.target.name() + " " + c.define);
      std::string vert = p.build.stages[0].text, frag = p.build.stages[1].text;
      bool runtime_test = frag.find("lp.w == 0.0") != std::string::npos || vert.find("lp.w == 0.0") != std::string::npos;
      EXPECT_EQ(runtime_test, std::string(c.define).empty());
      if (!std::string(c.define).empty()) {
        EXPECT_NE(vert.find(std::string("#define SK_LIGHT_KIND ") + c.define), std::string::npos);
      }
      // Directional lights only: L is uniform over the surface, no per-light varyings
      // (glslang reflection of the fragment stage; the uber-program keeps them).
      auto names = [](const std::vector<UniformInfo>& v) {
        std::set<std::string> s;
        for (const auto& x : v) s.insert(x.name.substr(0, x.name.find('[')));
        return s;
      };
      std::set<std::string> mine = names(p.varyings), uber = names(p.uber_varyings);
      EXPECT_EQ(mine.count("v_light"), std::string(c.define) == "SK_LIGHTS_DIRECTIONAL" ? 0u : 1u);
      EXPECT_EQ(uber.count("v_light"), 1u);
      EXPECT_EQ(mine.count("v_normal"), 1u);
      EXPECT_EQ(mine.count("v_view"), 1u);  // every material here reads V
    }
  }
}

TEST(sceneBuild, UnusedVaryingsAreGone) {
  const char* text = R"([scene]
targets = ["120", "450", "100es"]
[[light]]
direction = [0.4, 0.6, 1.0]
[[material]]
name = "flat"
diffuse = "lambert"
)";
  SceneBuild b = build_scene(scene_file("flat.toml", text), options(fs::temp_directory_path() / "sk-scene-flat"));
  ASSERT_TRUE(b.ok()) << (b.diags.empty() ? "" : format_gcc(b.diags.front()));
  ASSERT_EQ(b.programs.size(), 3u);
  for (const auto& p : b.programs) {
    SCOPED_TRACE(p.build.target.name());
    // Lambert under one directional light reads neither V nor a per-light vector.
    ASSERT_EQ(p.varyings.size(), 1u);
    EXPECT_EQ(p.varyings[0].name, "v_normal");
    EXPECT_EQ(p.varyings[0].type, "vec3");
    EXPECT_GE(p.uber_varyings.size(), 3u);  // v_normal, v_view, v_light
  }
  EXPECT_NE(scene_manifest_json(b).find("\"varyings\": [\n        {\n          \"name\": \"v_normal\""), std::string::npos)
      << scene_manifest_json(b);
}

TEST(sceneBuild, PerVertexProgramsAreComparedWithTheGouraudProgram) {
  SceneBuildOptions o = options(fs::temp_directory_path() / "sk-scene-pv");
  SceneBuild b = build_scene(scene_file("pv.toml", kPerVertex), o);
  ASSERT_TRUE(b.ok()) << (b.diags.empty() ? "" : format_gcc(b.diags.front()));
  ASSERT_EQ(b.programs.size(), 4u);
  for (const auto& p : b.programs) {
    SCOPED_TRACE(p.build.program + " on " + p.build.target.name());
    EXPECT_NE(p.build.stages[0].text.find("v_color ="), std::string::npos);  // lit per vertex
    EXPECT_LT(p.fig.flat_bytes, p.uber.flat_bytes);
    EXPECT_LT(p.fig.uniforms, p.uber.uniforms);
  }
  std::string report = report_markdown(b);
  EXPECT_NE(report.find("Gouraud program with every model"), std::string::npos) << report;
}

TEST(sceneBuild, ReportCountsMesaNirInstructions) {
  MesaOptions mo;
  mo.count_nir = true;
  MesaValidator mesa(mo);
  SceneBuildOptions o = options(fs::temp_directory_path() / "sk-scene-nir");
  o.mesa = &mesa;
  SceneBuild b = build_scene(scene_file("nir.toml", kTwoModels), o);
  ASSERT_TRUE(b.ok()) << (b.diags.empty() ? "" : format_gcc(b.diags.front()));
  for (const auto& p : b.programs) {
    SCOPED_TRACE(p.build.program + " on " + p.build.target.name());
    EXPECT_EQ(p.build.mesa, Check::Pass);
    EXPECT_GT(p.fig.nir_instructions, 50);
    EXPECT_LT(p.fig.nir_instructions, p.uber.nir_instructions / 2);  // one model of ten
  }
  EXPECT_NE(report_markdown(b).find("Mesa NIR instructions"), std::string::npos);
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

TEST(sceneBudget, TightBudgetSelectsExactLooseSelectsTheCheapestThatMeetsIt) {
  // 1e-2: the full model meets it (max rel 6e-4), the qualitative one (2.46) does not.
  SceneBuild tight = build_scene(scene_file("tight.toml", budget_scene("diffuse = \"oren_nayar\"", 1e-2)), options(budget_dir()));
  ASSERT_TRUE(tight.ok()) << (tight.diags.empty() ? "" : format_gcc(tight.diags.front()));
  choice(tight);
  EXPECT_EQ(tight.plan.programs[0].forms, (std::vector<std::string>{"oren_nayar=exact"}));
  // A budget every form meets (qualitative: max rel 2.46 against the full model): the pick is
  // the cheapest by the measured cost, whichever that is on this machine (the forms cost about
  // the same on llvmpipe, so a fixed answer would test the clock's noise).
  Scene loose = load_scene(scene_file("loose.toml", budget_scene("diffuse = \"oren_nayar\"", 10.0)));
  FiguresCache cache;
  ChoiceOptions co;
  co.root = kRoot;
  co.target = *parse_target("450");
  co.size = 32;
  co.cache = &cache;
  co.cost = CostMeasure::Wall;
  std::vector<FormChoice> fc;
  std::vector<Diagnostic> diags;
  ASSERT_TRUE(choose_forms(loose, loose.materials[0], co, &fc, &diags)) << (diags.empty() ? "" : format_gcc(diags.front()));
  ASSERT_EQ(fc.size(), 1u);
  ASSERT_EQ(fc[0].candidates.size(), 2u) << fc[0].why;
  const Candidate& picked = fc[0].candidates[fc[0].pick];
  EXPECT_TRUE(picked.meets) << fc[0].why;
  for (const auto& c : fc[0].candidates) {
    if (c.meets) {
      EXPECT_LE(picked.fig.ns, c.fig.ns) << fc[0].why;
    }
  }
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

TEST(sceneBudget, FresnelFormIsMeasuredForTheModelsThatCallIt) {
  std::string text = std::string("[scene]\ntargets = [\"450\"]\n[[light]]\ndirection = [0, 0, 1]\n") +
                     "[[material]]\nname = \"metal\"\nspecular = \"cook_torrance\"\nroughness = 0.3\n" +
                     "F0 = [0.02, 0.9]\nmax_rel_error = 1e-3\n" +
                     "[[material]]\nname = \"matte\"\nspecular = \"phong\"\nmax_rel_error = 1e-3\n";
  SceneBuild b = build_scene(scene_file("fresnel.toml", text), options(budget_dir()));
  ASSERT_TRUE(b.ok()) << (b.diags.empty() ? "" : format_gcc(b.diags.front()));
  std::vector<std::string> fresnel_lines;
  for (const auto& w : b.plan.why)
    if (w.find(": fresnel (") != std::string::npos) fresnel_lines.push_back(w);
  ASSERT_EQ(fresnel_lines.size(), 1u);  // metal only: Phong has no Fresnel factor
  EXPECT_EQ(fresnel_lines[0].rfind("metal: fresnel (budget 0.001, F0 [0.02, 0.9], 450)", 0), 0u) << fresnel_lines[0];
  EXPECT_NE(fresnel_lines[0].find("exact sk_schlick (max rel"), std::string::npos);
  EXPECT_NE(fresnel_lines[0].find("pow sk_schlick_pow (max rel"), std::string::npos);
  const PlannedProgram& metal = b.plan.programs[b.plan.program_of.at("metal")];
  bool has_define = false;
  for (const auto& [k, v] : metal.defines) has_define |= k == "SK_FRESNEL_FORM";
  EXPECT_TRUE(has_define);
  EXPECT_TRUE(metal.forms == std::vector<std::string>{"fresnel=exact"} ||
              metal.forms == std::vector<std::string>{"fresnel=pow"});
}

TEST(scenePlan, FresnelPowFormReachesTheModels) {
  std::string text = std::string("[scene]\ntargets = [\"450\"]\n[[light]]\ndirection = [0, 0, 1]\n") +
                     "[[material]]\nname = \"metal\"\nspecular = \"cook_torrance\"\nroughness = 0.3\n";
  Scene sc = load_scene(scene_file("fresnel_plan.toml", text));
  FormChoice fc;
  fc.model = "fresnel";
  fc.define = "SK_FRESNEL_FORM";
  fc.candidates = {{"exact", "SK_FORM_EXACT", "sk_schlick", {}, true}, {"pow", "SK_FORM_POW", "sk_schlick_pow", {}, true}};
  fc.pick = 1;
  ScenePlan plan = plan_scene(sc, {{fc}}, false);
  ASSERT_EQ(plan.programs.size(), 1u);
  EXPECT_EQ(plan.programs[0].name, "lambert-cook_torrance_fresnel_pow");
  VariantRequest vr;
  vr.source = kRoot / "glsl/programs/uber/uber.frag";
  vr.stage = Stage::Fragment;
  vr.target = *parse_target("450");
  vr.include_dirs = {kRoot / "glsl"};
  vr.defines = plan.programs[0].defines;
  Variant v = generate_variant(vr);
  ASSERT_TRUE(v.ok());
  // The resolver leaves inactive text out: the hook's define is in the output only when taken.
  EXPECT_NE(v.text.find("#define SK_FRESNEL_FN sk_schlick_pow"), std::string::npos);
  EXPECT_NE(v.text.find("SK_FRESNEL_FN(h_dot_v, F0)"), std::string::npos);
}

TEST(sceneCost, CallgrindCostIsDeterministic) {
  if (!callgrind_usable()) GTEST_SKIP() << "no callgrind here (valgrind missing or a sanitizer build)";
  Scene sc = load_scene(scene_file("cg.toml", budget_scene("diffuse = \"oren_nayar\"", 10.0, "0.3")));
  std::vector<std::vector<FormChoice>> runs;
  for (int i = 0; i < 2; ++i) {
    FiguresCache cache;  // empty: everything measured again
    ChoiceOptions co;
    co.root = kRoot;
    co.target = *parse_target("450");
    co.size = 32;
    co.cache = &cache;
    co.cost = CostMeasure::Callgrind;
    co.callgrind_size = 64;  // the default: run-to-run noise is a few dozen instructions in all
    co.shadekit = fs::path(SHADEKIT_BINARY_DIR) / "tools/cli/shadekit";
    std::vector<Diagnostic> diags;
    runs.emplace_back();
    ASSERT_TRUE(choose_forms(sc, sc.materials[0], co, &runs.back(), &diags))
        << (diags.empty() ? "" : format_gcc(diags.front()));
    ASSERT_EQ(runs.back().size(), 1u);
    EXPECT_NE(runs.back()[0].why.find("cheapest by callgrind Ir"), std::string::npos) << runs.back()[0].why;
  }
  ASSERT_EQ(runs[0][0].candidates.size(), 2u);
  // Measured: two runs agree to 0.05 % at 32x32 (a few dozen instructions of 10^5 per draw);
  // the formulations (sk_oren_nayar and its qualitative form, which skips C3 and the sign test
  // of gamma) differ by 2.3 % (50.9 against 49.8 Ir/eval), 46 times that, so the pick cannot flip.
  for (std::size_t i = 0; i < 2; ++i) {
    double a = runs[0][0].candidates[i].fig.ir, b = runs[1][0].candidates[i].fig.ir;
    EXPECT_GT(a, 1.0);
    EXPECT_NEAR(a, b, 1e-3 * a) << runs[0][0].candidates[i].function;
  }
  double gap = std::fabs(runs[0][0].candidates[0].fig.ir - runs[0][0].candidates[1].fig.ir);
  std::cout << "Ir " << runs[0][0].candidates[0].fig.ir << " / " << runs[0][0].candidates[1].fig.ir << "\n";
  EXPECT_GT(gap, 0.005 * runs[0][0].candidates[0].fig.ir);
  EXPECT_EQ(runs[0][0].pick, runs[1][0].pick);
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
