// scene.toml parsing: errors name FILE:LINE:COL; materials -> programs (sharing, baking).
#include <gtest/gtest.h>

#include <fstream>

#include "scene/plan.h"
#include "scene/scene.h"
#include "scene/variant_choice.h"

namespace sk {
namespace {

std::filesystem::path write_scene(const std::string& name, const std::string& text) {
  auto dir = std::filesystem::temp_directory_path() / "sk-scene-parse";
  std::filesystem::create_directories(dir);
  auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

const char* kHead = "[scene]\ntargets = [\"450\"]\n[[light]]\ndirection = [0, 0, 1]\n";

Diagnostic error_of(const std::string& body) {
  try {
    load_scene(write_scene("bad.toml", std::string(kHead) + body));
  } catch (const InputError& e) {
    return e.diag;
  }
  ADD_FAILURE() << "no error for:\n" << body;
  return {};
}

TEST(sceneParse, ErrorsNameLineAndColumn) {
  // line 5 is the first line of the body
  Diagnostic d = error_of("[[material]]\nname = \"a\"\ndiffuse = \"lambertt\"\n");
  EXPECT_EQ(d.line, 7);
  EXPECT_EQ(d.column, 11);
  EXPECT_NE(d.message.find("unknown diffuse model 'lambertt'"), std::string::npos) << d.message;
  EXPECT_NE(d.file.find("bad.toml"), std::string::npos);

  d = error_of("[[material]]\nname = \"a\"\ndiffuse = \"oren_nayar\"\nroughness = 1.5\n");
  EXPECT_EQ(d.line, 8);
  EXPECT_NE(d.message.find("outside its documented range [0, 1]"), std::string::npos) << d.message;

  d = error_of("[[material]]\nname = \"a\"\ncolour = 1\n");
  EXPECT_EQ(d.line, 7);
  EXPECT_EQ(d.column, 1);
  EXPECT_NE(d.message.find("unknown key 'colour'"), std::string::npos) << d.message;

  d = error_of("[[material]]\nname = \"a\"\ndiffuse = \"oren_nayar\"\nroughness = \"rough\"\n");
  EXPECT_EQ(d.line, 8);
  EXPECT_NE(d.message.find("must be a number"), std::string::npos) << d.message;

  d = error_of("[[material]]\nname = \"a\"\nroughness = 0.3\n");
  EXPECT_EQ(d.line, 7);
  EXPECT_NE(d.message.find("not a parameter of lambert + none"), std::string::npos) << d.message;

  d = error_of("[[material]]\nname = \"a\"\ndiffuse = \"oren_nayar\"\nroughness = [0.6, 0.2]\n");
  EXPECT_NE(d.message.find("is empty"), std::string::npos) << d.message;
}

TEST(sceneParse, ReadsLightsMaterialsAndRanges) {
  Scene s = load_scene(write_scene("ok.toml", std::string(kHead) +
                                                   "[[light]]\ntype = \"point\"\nposition = [1, 2, 3]\n"
                                                   "[[material]]\nname = \"clay\"\ndiffuse = \"oren_nayar\"\n"
                                                   "roughness = [0.2, 0.5]\nmax_rel_error = 1e-3\n"));
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_TRUE(s.lights[1].point);
  ASSERT_EQ(s.materials.size(), 1u);
  const ParamRange* r = s.materials[0].param("roughness");
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->lo, 0.2);
  EXPECT_DOUBLE_EQ(r->hi, 0.5);
  EXPECT_DOUBLE_EQ(*s.materials[0].max_rel_error, 1e-3);
  EXPECT_EQ(s.materials[0].budget_line, 12);
}

TEST(scenePlan, ParameterValuesShareAProgramUnlessBaked) {
  Scene s = load_scene(write_scene("plan.toml", std::string(kHead) +
                                                     "[[material]]\nname = \"a\"\ndiffuse = \"oren_nayar\"\nroughness = 0.2\n"
                                                     "[[material]]\nname = \"b\"\ndiffuse = \"oren_nayar\"\nroughness = 0.7\n"
                                                     "[[material]]\nname = \"c\"\nspecular = \"phong\"\n"));
  std::vector<std::vector<FormChoice>> ch(3);
  ch[0] = ch[1] = {FormChoice{"oren_nayar", "SK_OREN_NAYAR_FORM", {}, 0, ""}};
  ScenePlan p = plan_scene(s, ch, false);
  ASSERT_EQ(p.programs.size(), 2u);
  EXPECT_EQ(p.programs[0].name, "oren_nayar-none");
  EXPECT_EQ(p.programs[0].materials, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(p.programs[0].uniforms, (std::vector<std::string>{"sk_roughness"}));
  ScenePlan baked = plan_scene(s, ch, true);
  ASSERT_EQ(baked.programs.size(), 3u);
  EXPECT_EQ(baked.programs[0].name, "oren_nayar-none-a");
  EXPECT_TRUE(baked.programs[0].uniforms.empty());
  bool has_const = false;
  for (const auto& [k, v] : baked.programs[1].defines) has_const |= k == "SK_CONST_ROUGHNESS" && v == "0.7";
  EXPECT_TRUE(has_const);
}

TEST(sceneBudget, CheapestCandidateThatMeetsTheBudget) {
  std::vector<Candidate> c = {{"exact", "SK_FORM_EXACT", "e", {1e-6, 0, 5.0}, false},
                              {"fast", "SK_FORM_FAST", "f", {1e-4, 0, 3.0}, false},
                              {"qualitative", "SK_FORM_QUALITATIVE", "q", {0.2, 0, 2.0}, false}};
  EXPECT_EQ(pick_cheapest(c, 1e-5), 0);
  EXPECT_EQ(pick_cheapest(c, 1e-3), 1);
  EXPECT_EQ(pick_cheapest(c, 1.0), 2);
  EXPECT_EQ(pick_cheapest(c, 1e-12), -1);
}

}  // namespace
}  // namespace sk
