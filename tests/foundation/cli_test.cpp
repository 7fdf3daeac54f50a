// The shadekit binary: exit codes, JSON output, atomic output, depfiles, preprocess, validate.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using ft::run_cli;
using ft::shell_quote;

// A copy of the bundled package (manifest + glsl/) in a temp folder, targets 120 and 450.
struct Package {
  ft::TempDir dir;
  Package() {
    fs::copy(fs::path(ft::source_dir()) / "glsl", dir / "glsl", fs::copy_options::recursive);
    dir.write("manifest.toml",
              "[package]\nname = \"t\"\nversion = \"1\"\n[build]\ninclude_dirs = [\"glsl\"]\n"
              "targets = [\"120\", \"450\"]\n[[program]]\nname = \"lambert\"\n"
              "vertex = \"glsl/programs/lambert/lambert.vert\"\n"
              "fragment = \"glsl/programs/lambert/lambert.frag\"\n");
  }
  // Plants an undeclared identifier at line 13 of glsl/shadekit/common.glsl.
  void break_common() {
    fs::path p = dir / "glsl/shadekit/common.glsl";
    std::string s = ft::read_file(p);
    std::size_t pos = 0;
    for (int i = 1; i < 13; ++i) pos = s.find('\n', pos) + 1;
    std::size_t end = s.find('\n', pos);
    s.replace(pos, end - pos, "float sk_saturate(float x) { return clamp(x, 0.0, sk_broken13); }");
    dir.write("glsl/shadekit/common.glsl", s);
  }
};

TEST(foundationCli, ExitCodes) {
  Package p;
  auto ok = run_cli("build --out out", p.dir.path());
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(ok.err.empty()) << ok.err;
  EXPECT_NE(ok.out.find("wrote out/"), std::string::npos) << ok.out;
  EXPECT_TRUE(fs::exists(p.dir / "out/120/lambert.frag"));
  EXPECT_TRUE(fs::exists(p.dir / "out/450/lambert.vert.map.json"));

  auto sub = run_cli("frobnicate", p.dir.path());
  EXPECT_EQ(sub.code, 2);
  auto tgt = run_cli("build --target 999 --out out2", p.dir.path());
  EXPECT_EQ(tgt.code, 2);
  EXPECT_NE(tgt.err.find("unknown target '999'"), std::string::npos) << tgt.err;
  EXPECT_FALSE(fs::exists(p.dir / "out2"));
  auto nomf = run_cli("build --manifest none.toml --out out3", p.dir.path());
  EXPECT_EQ(nomf.code, 2);
  EXPECT_NE(nomf.err.find("none.toml: error: no such file"), std::string::npos) << nomf.err;
  p.dir.write("broken.toml", "[package]\nname = \"x\"\nversion = 1 2\n");
  auto broken = run_cli("build --manifest broken.toml --out out4", p.dir.path());
  EXPECT_EQ(broken.code, 2);
  EXPECT_NE(broken.err.find("broken.toml:3:"), std::string::npos) << broken.err;
  auto baddef = run_cli("build -D 9x=1 --out out5", p.dir.path());
  EXPECT_EQ(baddef.code, 2);

  p.break_common();
  auto bad = run_cli("build --no-mesa --out out6", p.dir.path());
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("glsl/shadekit/common.glsl:13:"), std::string::npos) << bad.err;
  EXPECT_NE(bad.out.find("nothing written"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(p.dir / "out6"));
}

TEST(foundationCli, JsonOutputParses) {
  Package p;
  p.break_common();
  for (const char* args : {"--format json build --out out", "build --format json --out out"}) {
    auto r = run_cli(args, p.dir.path());
    EXPECT_EQ(r.code, 1) << args;
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out;
    ASSERT_TRUE(j.contains("diagnostics"));
    EXPECT_EQ(j["written"], false);
    int glslang = 0, mesa = 0;
    for (const auto& d : j["diagnostics"]) {
      if (d["file"] == "glsl/shadekit/common.glsl" && d["line"] == 13 && d["severity"] == "error" &&
          d["message"].get<std::string>().find("sk_broken13") != std::string::npos) {
        if (d["origin"] == "glslang") ++glslang;
        if (d["origin"] == "mesa") ++mesa;
      }
    }
    EXPECT_GE(glslang, 2) << r.out;  // both targets, both stages that include it
    EXPECT_GE(mesa, 1) << r.out;
    ASSERT_TRUE(j["results"].is_array());
    EXPECT_EQ(j["results"].size(), 2u);
    EXPECT_EQ(j["results"][0]["glslang"], "FAIL");
  }
  // preprocess and validate in JSON mode print JSON only.
  auto pre = run_cli("--format json preprocess -I glsl glsl/programs/lambert/lambert.frag", p.dir.path());
  EXPECT_EQ(pre.code, 0);
  auto val = run_cli("--format json validate --no-mesa --target 120 -I glsl "
                     "glsl/programs/lambert/lambert.vert glsl/programs/lambert/lambert.frag",
                     p.dir.path());
  EXPECT_EQ(val.code, 1);
  nlohmann::json jv;
  ASSERT_NO_THROW(jv = nlohmann::json::parse(val.out)) << val.out;
  ASSERT_EQ(jv["results"].size(), 1u) << val.out;
  EXPECT_EQ(jv["results"][0]["program"], "lambert.vert + lambert.frag");
  EXPECT_EQ(jv["results"][0]["glslang"], "FAIL");
  bool found = false;
  for (const auto& d : jv["diagnostics"])
    found = found || (d["file"] == "glsl/shadekit/common.glsl" && d["line"] == 13);
  EXPECT_TRUE(found) << val.out;
}

TEST(foundationCli, FailingBuildLeavesOutputUntouched) {
  Package p;
  auto good = run_cli("build --depfile --out out", p.dir.path());
  ASSERT_EQ(good.code, 0) << good.err;
  auto before = ft::tree(p.dir / "out");
  ASSERT_EQ(before.size(), 2u * 2u * 3u + 1u);  // 2 targets x 2 stages x (source, map, .d), lambert.d
  auto stamp = fs::last_write_time(p.dir / "out/450/lambert.frag");
  p.break_common();
  auto bad = run_cli("build --depfile --out out", p.dir.path());
  EXPECT_EQ(bad.code, 1);
  EXPECT_EQ(ft::tree(p.dir / "out"), before);
  EXPECT_EQ(fs::last_write_time(p.dir / "out/450/lambert.frag"), stamp);
  for (const auto& e : fs::recursive_directory_iterator(p.dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(foundationCli, DepfileListsIncludedModules) {
  Package p;
  auto r = run_cli("build --depfile --out out", p.dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  std::string frag = ft::read_file(p.dir / "out/120/lambert.frag.d");
  EXPECT_EQ(frag,
            "out/120/lambert.frag: glsl/programs/lambert/lambert.frag glsl/shadekit/lambert.glsl "
            "glsl/shadekit/common.glsl glsl/shadekit/geometry.glsl\n");
  std::string vert = ft::read_file(p.dir / "out/450/lambert.vert.d");
  EXPECT_EQ(vert, "out/450/lambert.vert: glsl/programs/lambert/lambert.vert\n");
  auto nodep = run_cli("build --out out-nodep", p.dir.path());
  EXPECT_FALSE(fs::exists(p.dir / "out-nodep/120/lambert.frag.d"));
}

TEST(foundationCli, PreprocessPrintsFlattenedSource) {
  Package p;
  auto r = run_cli("preprocess --target 450 -I glsl glsl/programs/lambert/lambert.frag", p.dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("#version 450 core\n", 0), 0u);
  EXPECT_NE(r.out.find("float sk_lambert(vec3 N, vec3 L)"), std::string::npos);
  EXPECT_NE(r.out.find("float sk_safe_acos(float x)"), std::string::npos);
  EXPECT_NE(r.out.find("void main() {"), std::string::npos);
  EXPECT_EQ(r.out.find("#include"), std::string::npos);
  EXPECT_LT(r.out.find("float sk_safe_acos"), r.out.find("float sk_lambert"));
  auto r120 = run_cli("preprocess --target 120 -I glsl glsl/programs/lambert/lambert.frag", p.dir.path());
  EXPECT_EQ(r120.out.rfind("#version 120\n", 0), 0u);
  EXPECT_NE(r120.out.find("#define SK_FRAG_COLOR gl_FragColor"), std::string::npos);
  auto lm = run_cli("preprocess --line-map -I glsl glsl/programs/lambert/lambert.frag", p.dir.path());
  nlohmann::json j = nlohmann::json::parse(lm.out);
  EXPECT_EQ(j["output"], "lambert.frag");
  EXPECT_EQ(j["files"][1], "glsl/programs/lambert/lambert.frag");
  auto missing = run_cli("preprocess nothere.frag", p.dir.path());
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.err.find("nothere.frag"), std::string::npos);
}

TEST(foundationCli, ValidateLinksVertexFragmentPair) {
  Package p;
  auto r = run_cli("validate -I glsl glsl/programs/lambert/lambert.vert "
                   "glsl/programs/lambert/lambert.frag",
                   p.dir.path());
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  for (const char* t : {"120 ", "330 ", "450 "}) {
    std::size_t at = r.out.find(std::string(t));
    ASSERT_NE(at, std::string::npos) << r.out;
    std::string line = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_NE(line.find("lambert.vert + lambert.frag"), std::string::npos) << line;
    EXPECT_NE(line.find("glslang pass, Mesa pass"), std::string::npos) << line;
  }
  // A varying the vertex stage does not write is a link error (Mesa links the pair).
  p.dir.write("v.vert", "SK_VARYING vec3 v_a;\nvoid main() { v_a = vec3(1.0); gl_Position = vec4(0.0); }\n");
  p.dir.write("f.frag", "SK_VARYING vec3 v_b;\nvoid main() { SK_FRAG_COLOR = vec4(v_b, 1.0); }\n");
  auto bad = run_cli("validate --target 450 v.vert f.frag", p.dir.path());
  EXPECT_EQ(bad.code, 1) << bad.out << bad.err;
  EXPECT_NE(bad.err.find("link"), std::string::npos) << bad.err;
}

}  // namespace
