// What the build writes for engines: byte-identical on a second run, every output named in
// the program's depfile, nothing written when Vulkan is asked without blocks, the header's
// constants agreeing with the reflection, loose uniforms kept on the targets without blocks.
#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "../foundation/test_util.h"
#include "engine_util.h"
#include "headers.h"

namespace sk::engine_test {
namespace {

const std::string kAll = "--uniform-blocks --reflect --header --vulkan --spirv --depfile --no-mesa";

TEST(engineOutputs, TwoBuildsWriteTheSameBytes) {
  ft::TempDir a, b;
  std::string m = ft::shell_quote((kRoot / "manifest.toml").string());
  for (const ft::TempDir* d : {&a, &b}) {
    ft::CliResult r = ft::run_cli(fmt::format("build --manifest {} --out {} --strip {}", m,
                                              ft::shell_quote((d->path() / "o").string()), kAll),
                                  d->path());
    ASSERT_EQ(r.code, 0) << r.err << r.out;
  }
  auto ta = ft::tree(a / "o"), tb = ft::tree(b / "o");
  ASSERT_EQ(ta.size(), tb.size());
  int headers = 0, reflections = 0, vulkan = 0;
  for (std::size_t i = 0; i < ta.size(); ++i) {
    EXPECT_EQ(ta[i].first, tb[i].first);
    if (ta[i].first.ends_with(".d")) continue;  // absolute paths of the two folders
    EXPECT_EQ(ta[i].second, tb[i].second) << ta[i].first;
    headers += ta[i].first.ends_with(".h");
    reflections += ta[i].first.ends_with(".reflect.json");
    vulkan += ta[i].first.ends_with(".vk.spv");
  }
  const int programs = static_cast<int>(bundled().programs.size());
  EXPECT_EQ(headers, programs);
  EXPECT_EQ(reflections, programs * static_cast<int>(bundled().targets.size()));
  EXPECT_EQ(vulkan, programs * 2) << "450 is the bundled target with Vulkan SPIR-V";
}

TEST(engineOutputs, TheProgramDepfileNamesEveryOutputAndInput) {
  std::string d = slurp(kOut / "lambert.d");
  for (const char* out : {"include/lambert.h", "450/lambert.reflect.json", "450/lambert.frag.vk.spv",
                          "330/lambert.frag.spv", "120/lambert.vert.map.json", "300es/lambert.frag"})
    EXPECT_NE(d.find((kOut / out).string()), std::string::npos) << out;
  EXPECT_NE(d.find("glsl/shadekit/lambert.glsl"), std::string::npos);
  EXPECT_NE(d.find("glsl/shadekit/common.glsl"), std::string::npos);
  EXPECT_EQ(d.find("cook_torrance.glsl"), std::string::npos) << "Lambert does not include it";
}

TEST(engineOutputs, VulkanWithoutBlocksIsAnErrorAndWritesNothing) {
  ft::TempDir t;
  const auto glsl = kRoot / "glsl";
  t.write("manifest.toml", fmt::format("[package]\nname = \"p\"\nversion = \"1\"\n[build]\ninclude_dirs = [\"{}\"]\n"
                                       "targets = [\"450\"]\nuniform_blocks = false\n[[program]]\nname = \"lambert\"\n"
                                       "vertex = \"{}\"\nfragment = \"{}\"\n",
                                       glsl.string(), (glsl / "programs/lambert/lambert.vert").string(),
                                       (glsl / "programs/lambert/lambert.frag").string()));
  ft::CliResult r = ft::run_cli("build --out out --vulkan --no-mesa", t.path());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("Vulkan SPIR-V needs the uniform-block build"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(t / "out"));
  ft::CliResult ok = ft::run_cli("build --out out --vulkan --uniform-blocks --no-mesa", t.path());
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(t / "out/450/lambert.frag.vk.spv"));
}

TEST(engineOutputs, TargetsWithoutBlocksKeepLooseUniformsAndBuiltIns) {
  nlohmann::json r120 = reflection("uber", "120"), r100 = reflection("uber", "100es"), r450 = reflection("uber", "450");
  EXPECT_TRUE(r120["blocks"].empty());
  EXPECT_TRUE(r100["blocks"].empty());
  EXPECT_TRUE(r120["attributes"].empty()) << "1.20 reads gl_Vertex and gl_Normal";
  auto has = [](const nlohmann::json& list, const std::string& n) {
    for (const auto& x : list)
      if (x["name"] == n) return true;
    return false;
  };
  EXPECT_TRUE(has(r120["uniforms"], "sk_diffuse_model"));
  EXPECT_TRUE(has(r100["uniforms"], "sk_LightSource[0].diffuse"));
  EXPECT_TRUE(r450["uniforms"].empty()) << "every uniform of the 4.50 block build is in a block";
  EXPECT_EQ(r450["version"], "#version 450 core");
  ASSERT_EQ(r450["selectors"].size(), 2u);
  EXPECT_EQ(r450["selectors"][0]["uniform"], "sk_diffuse_model");
  EXPECT_EQ(r450["selectors"][0]["values"][0]["name"], "lambert");
  EXPECT_EQ(r450["selectors"][0]["values"][0]["value"], 0);
  EXPECT_TRUE(has(r450["attributes"], "sk_Vertex"));
  EXPECT_EQ(r450["attributes"][0]["location"].is_number(), true);
}

TEST(engineOutputs, TheHeaderAgreesWithTheReflection) {
  namespace u = shadekit::uber;
  EXPECT_EQ(static_cast<int>(u::DiffuseModel::oren_nayar), 1);
  EXPECT_EQ(static_cast<int>(u::SpecularModel::cook_torrance), 5);
  EXPECT_EQ(u::glsl450::binding::sk_ParamBlock, 3u);
  EXPECT_TRUE(u::glsl450::bindings_in_source);
  EXPECT_FALSE(u::glsl330::bindings_in_source);
  EXPECT_EQ(u::glsl450::attribute::sk_Vertex, 0);
  EXPECT_EQ(u::glsl100es::attribute::sk_Normal, 1) << "ES 1.00 has no locations: the package's, to bind";
  EXPECT_EQ(u::source(u::Target::glsl450, u::Stage::fragment), slurp(kOut / "450/uber.frag"));
  EXPECT_EQ(u::source(u::Target::glsl120, u::Stage::vertex), slurp(kOut / "120/uber.vert"));
  EXPECT_EQ(u::glsl100es::uniforms.size(), reflection("uber", "100es")["uniforms"].size());
  std::string spv = slurp(kOut / "450/uber.frag.vk.spv");
  ASSERT_EQ(spv.size(), sizeof(u::glsl450::fragment_vulkan_spirv));
  EXPECT_EQ(std::memcmp(spv.data(), u::glsl450::fragment_vulkan_spirv, spv.size()), 0);
  EXPECT_EQ(u::glsl450::fragment_vulkan_spirv[0], 0x07230203u) << "the SPIR-V magic number";
}

}  // namespace
}  // namespace sk::engine_test

namespace sk::engine_test {
namespace {

TEST(engineOutputs, NoOptionsTurnTheManifestsOutputsOff) {
  ft::TempDir t;
  std::string m = ft::shell_quote((kRoot / "manifest.toml").string());
  ft::CliResult r = ft::run_cli(fmt::format("build --manifest {} --out out --no-mesa --target 450 --no-uniform-blocks "
                                            "--no-header",
                                            m),
                                t.path());
  ASSERT_EQ(r.code, 0) << r.err;
  std::string frag = ft::read_file(t / "out/450/lambert.frag");
  EXPECT_NE(frag.find("uniform sk_MaterialParameters sk_FrontMaterial;"), std::string::npos) << "loose uniforms";
  EXPECT_EQ(frag.find("uniform sk_MaterialBlock"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(t / "out/450/lambert.frag.vk.spv")) << "no Vulkan without blocks";
  EXPECT_FALSE(std::filesystem::exists(t / "out/include")) << "no header";
  EXPECT_TRUE(std::filesystem::exists(t / "out/450/lambert.reflect.json")) << "the manifest's reflection stays";
  ft::CliResult both = ft::run_cli(fmt::format("build --manifest {} --out out2 --strip --no-strip", m), t.path());
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("excludes"), std::string::npos) << both.err;
}

}  // namespace
}  // namespace sk::engine_test

namespace sk::engine_test {
namespace {

TEST(engineOutputs, ProgramOptionBuildsOnlyThePrograms) {
  ft::TempDir t;
  std::string m = ft::shell_quote((kRoot / "manifest.toml").string());
  ft::CliResult r = ft::run_cli(fmt::format("build --manifest {} --out out --no-mesa --depfile --program toon", m), t.path());
  ASSERT_EQ(r.code, 0) << r.err;
  int other = 0;
  for (const auto& [name, content] : ft::tree(t / "out"))
    other += name.find("toon") == std::string::npos;
  EXPECT_EQ(other, 0) << "only toon's files";
  EXPECT_TRUE(std::filesystem::exists(t / "out/include/toon.h"));
  EXPECT_TRUE(std::filesystem::exists(t / "out/toon.d"));
  ft::CliResult bad = ft::run_cli(fmt::format("build --manifest {} --out out2 --program nope", m), t.path());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("no program 'nope' in the manifest (its programs: lambert uber"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(t / "out2"));
}

}  // namespace
}  // namespace sk::engine_test
