// `shadekit render` as a user runs it: exit codes (0 written, 1 diagnostics: compile errors,
// NaN; 2 usage/input: unknown uniform, wrong arity, bad config, bad OBJ, no GL context),
// messages that name the culprit, and the PNG it writes.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "render/png_writer.h"

namespace sk {
namespace {

const std::filesystem::path kRoot = SHADEKIT_SOURCE_DIR;
const std::filesystem::path kOut = std::filesystem::path(SHADEKIT_BINARY_DIR) / "render-cli-test";

struct CliRun {
  int code = -1;
  std::string err;
};

// Runs shadekit from the package root (so manifest.toml is found) with args.
CliRun shadekit(const std::string& args, const std::string& tag) {
  std::filesystem::create_directories(kOut);
  std::filesystem::path err = kOut / (tag + ".stderr");
  std::string cmd = "cd '" + kRoot.string() + "' && '" SHADEKIT_CLI "' " + args + " >/dev/null 2>'" + err.string() + "'";
  int st = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

std::string out(const std::string& name) { return (kOut / name).string(); }

// The run exited 0 and wrote out(png), a width x height PNG.
void expect_png(const CliRun& r, const std::string& png, int width, int height) {
  ASSERT_EQ(r.code, 0) << r.err;
  Image img;
  std::string e;
  ASSERT_TRUE(read_png(out(png), &img, &e)) << e;
  EXPECT_EQ(img.width, width);
  EXPECT_EQ(img.height, height);
}

// The run exited with `code` and its stderr has each of `needles`.
void expect_exit(const CliRun& r, int code, std::initializer_list<const char*> needles) {
  EXPECT_EQ(r.code, code);
  for (const char* n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << r.err;
}

TEST(renderCli, WritesAPng) {
  std::filesystem::remove(out("ok.png"));
  CliRun r = shadekit("render --program uber --size 40x30 --samples 2 --uniform roughness=0.3 --uniform "
                   "sk_diffuse_model=1 --shininess 20 -o " + out("ok.png"), "ok");
  expect_png(r, "ok.png", 40, 30);
}

TEST(renderCli, UnknownUniformIsAnInputErrorNamingIt) {
  CliRun r = shadekit("render --program uber --size 16x16 --uniform sk_rougness=0.3 -o " + out("x.png"), "badname");
  expect_exit(r, 2, {"sk_rougness", "no active uniform"});
}

TEST(renderCli, WrongArityOrTypeIsAnInputError) {
  CliRun a = shadekit("render --program uber --size 16x16 --uniform sk_roughness=0.3,0.5 -o " + out("x.png"), "arity");
  expect_exit(a, 2, {"'sk_roughness' (float) takes 1 value, got 2"});
  CliRun t = shadekit("render --program uber --size 16x16 --uniform sk_specular_model=2.5 -o " + out("x.png"), "type");
  expect_exit(t, 2, {"sk_specular_model"});
  CliRun s = shadekit("render --program uber --size 16x16 --uniform sk_roughness=abc -o " + out("x.png"), "syntax");
  expect_exit(s, 2, {"sk_roughness"});
}

TEST(renderCli, ConfigFileErrorsNameFileLineColumn) {
  CliRun r = shadekit("render --program uber --config tests/render/data/bad_config.toml -o " + out("x.png"), "config");
  expect_exit(r, 2, {"bad_config.toml:4:1:", "shine"});
  CliRun g = shadekit("render --program uber --config tests/render/data/good_config.toml -o " + out("cfg.png"), "goodconfig");
  expect_png(g, "cfg.png", 48, 32);
}

TEST(renderCli, ObjErrorsAndMeshes) {
  CliRun bad = shadekit("render --program lambert --mesh tests/render/data/bad_number.obj -o " + out("x.png"), "obj");
  expect_exit(bad, 2, {"bad_number.obj:3:"});
  CliRun cube = shadekit("render --program lambert --size 24x24 --mesh tests/render/data/cube.obj --rotate 30,20 -o " +
                      out("cube.png"), "cube");
  EXPECT_EQ(cube.code, 0) << cube.err;
  CliRun mesh = shadekit("render --program lambert --mesh cylinder -o " + out("x.png"), "nomesh");
  EXPECT_EQ(mesh.code, 2);
}

TEST(renderCli, UsageErrors) {
  EXPECT_EQ(shadekit("render --program nosuch -o " + out("x.png"), "prog").code, 2);
  EXPECT_EQ(shadekit("render -o " + out("x.png"), "noprog").code, 2);
  EXPECT_EQ(shadekit("render --program uber --size 0x4 -o " + out("x.png"), "size").code, 2);
  EXPECT_EQ(shadekit("render --program uber --sheet roughness=0:1 -o " + out("x.png"), "sheet").code, 2);
  EXPECT_EQ(shadekit("render --program uber --light-position 1,2,3 -o " + out("x.png"), "light").code, 2);
  EXPECT_EQ(shadekit("render --program uber --target 999 -o " + out("x.png"), "target").code, 2);
}

TEST(renderCli, NoGlContextIsOneMessageAndExit2) {
  CliRun r = shadekit("render --program uber --backend egl --device 999 -o " + out("x.png"), "noctx");
  expect_exit(r, 2, {"no GL context"});
}

TEST(renderCli, CompileErrorsAndNanAreDiagnostics) {
  CliRun c = shadekit("render --vertex tests/render/data/nan.vert --fragment tests/render/data/broken.frag -o " +
                   out("x.png"), "compile");
  expect_exit(c, 1, {"broken.frag:3:"});
  std::filesystem::remove(out("nan.png"));
  CliRun n = shadekit("render --vertex tests/render/data/nan.vert --fragment tests/render/data/nan.frag --size 16x16 "
                   "--uniform u_value=-1 -o " + out("nan.png"), "nan");
  expect_exit(n, 1, {"NaN"});
  EXPECT_FALSE(std::filesystem::exists(out("nan.png")));  // nothing written
  CliRun f = shadekit("render --vertex tests/render/data/nan.vert --fragment tests/render/data/nan.frag --size 16x16 "
                   "--uniform u_value=0.5 -o " + out("finite.png"), "finite");
  EXPECT_EQ(f.code, 0) << f.err;
}

TEST(renderCli, ContactSheetHasOneCellPerValue) {
  CliRun r = shadekit("render --program uber --size 20x20 --samples 0 --uniform sk_specular_model=5 "
                   "--sheet roughness=0.1:0.9:3,shininess=8:64:2 -o " + out("sheet.png"), "sheet2");
  expect_png(r, "sheet.png", 3 * 20 + 4 * 2,          // cells and 2-pixel gaps
             14 + 2 * (20 + 12) + 3 * 2);             // title, cells with label strips, gaps
}

}  // namespace
}  // namespace sk
