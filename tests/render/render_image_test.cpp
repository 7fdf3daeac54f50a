// Rendered images: the 1.20 and 4.50 variants of every manifest program draw the same image
// (within 1/255 per channel); one golden image per model (64x64 PNG under
// tests/render/golden/, llvmpipe through OSMesa); a NaN anywhere in a render is caught.
//
// Golden tolerance: every channel within 3/255 of the golden, except at most 1% of the
// pixels (rasterization of the silhouette may move by a pixel between Mesa versions), and
// none of those beyond 48/255. On failure the test writes the render and a difference image
// (|render - golden| x 8) to <build>/render-golden-diff/. SHADEKIT_UPDATE_GOLDEN=1 rewrites
// the goldens instead of comparing.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "generate/variant.h"
#include "manifest/manifest.h"
#include "render/camera.h"
#include "render/png_writer.h"
#include "render/render_job.h"
#include "run/function_eval.h"

namespace sk {
namespace {

const std::filesystem::path kRoot = SHADEKIT_SOURCE_DIR;
const std::filesystem::path kBuild = SHADEKIT_BINARY_DIR;

const Manifest& manifest() {
  static Manifest m = load_manifest(kRoot / "manifest.toml");
  return m;
}

const ProgramSpec& program(const std::string& name) {
  for (const auto& p : manifest().programs)
    if (p.name == name) return p;
  throw std::runtime_error("no program " + name);
}

std::string variant(const std::filesystem::path& file, Stage st, const Target& t, const Defines& d) {
  VariantRequest rq;
  rq.source = file;
  rq.stage = st;
  rq.target = t;
  rq.include_dirs = manifest().include_dirs;
  rq.defines = d;
  Variant v = generate_variant(rq);
  EXPECT_TRUE(v.ok()) << (v.diags.empty() ? "" : format_gcc(v.diags.front()));
  return v.text_plain;
}

// A job for a manifest program on a sphere, one frame per uniform set.
RenderJob job_for(const std::string& name, const std::string& target, int size,
                  const std::vector<std::vector<UniformArg>>& frames, const Mesh& mesh = make_sphere(48, 24)) {
  const ProgramSpec& p = program(name);
  Target t = *parse_target(target);
  Defines d = manifest().defines;
  d.insert(d.end(), p.defines.begin(), p.defines.end());
  RenderJob j;
  j.vertex = variant(p.vertex, Stage::Vertex, t, d);
  j.fragment = variant(p.fragment, Stage::Fragment, t, d);
  j.legacy_builtins = t.legacy_builtins();
  j.mesh = mesh;
  j.target.width = j.target.height = size;
  j.target.samples = 0;
  j.target.background = {0.1f, 0.1f, 0.12f, 1};
  j.context = context_for(t, gl::Backend::OSMesa, -1);
  j.isolate = false;  // the forked path is covered by the CLI tests
  RenderFrame base;
  apply_settings(RenderSettings{}, base.state);
  set_camera(base.state, Camera{}, fit_model(j.mesh), 1.0f);
  for (const auto& u : frames) {
    RenderFrame f = base;
    f.uniforms = u;
    j.frames.push_back(f);
  }
  return j;
}

UniformArg U(const std::string& n, double v) { return {n, {v}, "test"}; }

TEST(renderVariants, Glsl120And450RenderTheSameImage) {
  for (const auto& p : manifest().programs) {
    SCOPED_TRACE(p.name);
    std::vector<std::vector<UniformArg>> frames;
    if (p.name == "uber") {
      for (int d = 0; d < 4; ++d)
        for (int s = 0; s < 6; ++s)
          // F0 0.1: with the notes' F0 = M_s (white light) the Ashikhmin-Shirley
          // diffuse term is 0 and the sphere would be dark with no specular model.
          frames.push_back({U("sk_diffuse_model", d), U("sk_specular_model", s), U("sk_nv", 1000), U("sk_F0", 0.1)});
    } else {
      frames.push_back({});
    }
    RenderResult a = run_render(job_for(p.name, "120", 64, frames));
    RenderResult b = run_render(job_for(p.name, "450", 64, frames));
    ASSERT_EQ(a.status, RenderStatus::Ok) << a.message;
    ASSERT_EQ(b.status, RenderStatus::Ok) << b.message;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      SCOPED_TRACE(fmt::format("frame {}", i));
      EXPECT_FALSE(has_nan(a.images[i]));
      EXPECT_FALSE(has_nan(b.images[i]));
      EXPECT_LE(max_channel_difference(a.images[i], b.images[i]), 1.0 / 255.0);
      float brightest = 0;
      for (std::size_t k = 0; k < a.images[i].rgba.size(); k += 4) brightest = std::max(brightest, a.images[i].rgba[k]);
      EXPECT_GT(brightest, 0.2f);  // lit, not just the background and the ambient term
    }
  }
}

struct GoldenCase {
  const char* model;
  const char* program;
  std::vector<UniformArg> uniforms;
};

std::vector<GoldenCase> golden_cases() {
  return {
      {"lambert", "lambert", {}},
      {"phong", "uber", {U("sk_diffuse_model", 0), U("sk_specular_model", 1)}},
      {"blinn_phong", "uber", {U("sk_diffuse_model", 0), U("sk_specular_model", 2)}},
      {"oren_nayar", "uber", {U("sk_diffuse_model", 1), U("sk_specular_model", 0), U("sk_roughness", 0.3)}},
      {"ashikhmin_shirley", "uber",
       {U("sk_diffuse_model", 2), U("sk_specular_model", 3), U("sk_nu", 100), U("sk_nv", 5000), U("sk_F0", 0.1)}},
      {"ward", "uber", {U("sk_diffuse_model", 0), U("sk_specular_model", 4), U("sk_roughness", 0.3)}},
      {"cook_torrance", "uber", {U("sk_diffuse_model", 0), U("sk_specular_model", 5), U("sk_roughness", 0.3)}},
      {"toon", "toon", {}},
      {"gouraud", "gouraud", {}},
  };
}

class renderGolden : public ::testing::TestWithParam<std::size_t> {};

TEST_P(renderGolden, MatchesTheGoldenImage) {
  GoldenCase c = golden_cases()[GetParam()];
  RenderResult r = run_render(job_for(c.program, "450", 64, {c.uniforms}));
  ASSERT_EQ(r.status, RenderStatus::Ok) << r.message;
  Image got = quantize8(r.images[0]);
  std::filesystem::path golden = kRoot / "tests/render/golden" / (std::string(c.model) + ".png");
  std::string err;
  if (std::getenv("SHADEKIT_UPDATE_GOLDEN")) {
    ASSERT_TRUE(write_png(golden, r.images[0], &err)) << err;
    GTEST_SKIP() << "golden rewritten: " << golden;
  }
  Image want;
  ASSERT_TRUE(read_png(golden, &want, &err)) << golden << ": " << err;
  ASSERT_EQ(want.width, got.width);
  ASSERT_EQ(want.height, got.height);
  int outside = 0;
  double worst = 0;
  Image diff = got;
  for (std::size_t p = 0; p * 4 < got.rgba.size(); ++p) {
    double d = 0;
    for (int ch = 0; ch < 3; ++ch) {
      double e = std::fabs(got.rgba[p * 4 + ch] - want.rgba[p * 4 + ch]);
      d = std::max(d, e);
      diff.rgba[p * 4 + ch] = static_cast<float>(std::min(1.0, e * 8));
    }
    worst = std::max(worst, d);
    outside += d > 3.0 / 255.0 + 1e-6;
  }
  int pixels = got.width * got.height;
  bool ok = outside <= pixels / 100 && worst <= 48.0 / 255.0 + 1e-6;
  if (!ok) {
    std::filesystem::path dir = kBuild / "render-golden-diff";
    write_png(dir / (std::string(c.model) + ".render.png"), r.images[0], &err);
    write_png(dir / (std::string(c.model) + ".diff.png"), diff, &err);
  }
  EXPECT_TRUE(ok) << c.model << ": " << outside << " of " << pixels << " pixels beyond 3/255, worst "
                  << worst * 255 << "/255; render and diff in " << (kBuild / "render-golden-diff").string();
}

INSTANTIATE_TEST_SUITE_P(render, renderGolden, ::testing::Range<std::size_t>(0, 9),
                         [](const ::testing::TestParamInfo<std::size_t>& i) {
                           return std::string(golden_cases()[i.param].model);
                         });

TEST(renderNan, HasNanFindsOnePlantedPixel) {
  Image img;
  img.width = img.height = 4;
  img.rgba.assign(64, 0.5f);
  EXPECT_FALSE(has_nan(img));
  EXPECT_EQ(describe_nan(img), "");
  img.rgba[4 * 6 + 2] = std::nanf("");  // x 2, y 1 from the bottom -> y 2 from the top
  EXPECT_TRUE(has_nan(img));
  EXPECT_EQ(describe_nan(img), "1 pixel is NaN (first at x 2, y 2 from the top-left)");
}

TEST(renderNan, ANanProducingShaderIsCaught) {
  auto read = [](const char* f) {
    Diagnostic err;
    auto s = read_source(kRoot / "tests/render/data" / f, &err);
    EXPECT_TRUE(s) << format_gcc(err);
    return s ? s->text : std::string();
  };
  RenderJob j;
  j.vertex = read("nan.vert");
  j.fragment = read("nan.frag");
  j.mesh = make_sphere(24, 12);
  j.target.width = j.target.height = 32;
  j.context = context_for(*parse_target("450"), gl::Backend::OSMesa, -1);
  j.isolate = false;
  RenderFrame f;
  set_camera(f.state, Camera{}, fit_model(j.mesh), 1.0f);
  f.uniforms = {U("u_value", -1.0)};
  j.frames.push_back(f);
  f.uniforms = {U("u_value", 0.25)};
  j.frames.push_back(f);
  RenderResult r = run_render(j);
  ASSERT_EQ(r.status, RenderStatus::Ok) << r.message;
  EXPECT_TRUE(has_nan(r.images[0]));
  EXPECT_NE(describe_nan(r.images[0]), "");
  EXPECT_FALSE(has_nan(r.images[1]));  // the same shader with a valid input is finite
}

TEST(renderUniforms, TypeAndArityAreCheckedAgainstTheProgram) {
  struct Case {
    std::vector<UniformArg> u;
    const char* words;
  };
  const Case cases[] = {
      {{U("sk_rougness", 0.3)}, "no active uniform 'sk_rougness'"},
      {{{"sk_roughness", {0.3, 0.4}, "test"}}, "'sk_roughness' (float) takes 1 value, got 2"},
      {{U("sk_diffuse_model", 1.5)}, "'sk_diffuse_model' (int): 1.5 is not an integer"},
  };
  for (const auto& c : cases) {
    RenderResult r = run_render(job_for("uber", "450", 16, {c.u}));
    EXPECT_EQ(r.status, RenderStatus::BadUniform);
    EXPECT_NE(r.message.find(c.words), std::string::npos) << r.message;
  }
  // "roughness" finds sk_roughness; a selector is an int.
  RenderResult ok = run_render(job_for("uber", "450", 16, {{U("roughness", 0.5), U("sk_diffuse_model", 1)}}));
  EXPECT_EQ(ok.status, RenderStatus::Ok) << ok.message;
  // A specialized program has no selector uniform.
  RenderResult sp = run_render(job_for("uber-oren-nayar-cook-torrance", "450", 16, {{U("sk_diffuse_model", 1)}}));
  EXPECT_EQ(sp.status, RenderStatus::BadUniform);
}

}  // namespace
}  // namespace sk
