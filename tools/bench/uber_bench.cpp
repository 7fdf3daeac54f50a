#include "bench/uber_bench.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "run/function_eval.h"

namespace sk {
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int index_of(const std::vector<std::string>& v, const std::string& s) {
  return static_cast<int>(std::find(v.begin(), v.end(), s) - v.begin());
}

// The shading state both programs get; only uniforms that exist in `program` are named.
ShadingState state_for(const std::string& d, const std::string& s, bool uber) {
  ShadingState st;
  st.lights[0].position = {0.3f, 0.4f, 0.866f, 0.0f};
  st.material.specular = {0.5f, 0.5f, 0.5f, 1.0f};
  st.material.shininess = 32.0f;
  bool rough = uber || d == "OREN_NAYAR" || s == "WARD" || s == "COOK_TORRANCE";
  bool f0 = uber || d == "ASHIKHMIN_SHIRLEY" || s == "ASHIKHMIN_SHIRLEY" || s == "COOK_TORRANCE";
  bool nunv = uber || s == "ASHIKHMIN_SHIRLEY";
  if (rough) st.uniforms_f["sk_roughness"] = {0.3f};
  if (f0) st.uniforms_f["sk_F0"] = {0.04f};
  if (nunv) {
    st.uniforms_f["sk_nu"] = {100.0f};
    st.uniforms_f["sk_nv"] = {100.0f};
  }
  if (uber) {
    st.uniforms_i["sk_diffuse_model"] = {index_of(uber_diffuse_models(), d)};
    st.uniforms_i["sk_specular_model"] = {index_of(uber_specular_models(), s)};
  }
  return st;
}

std::size_t count_lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

const std::vector<std::string>& uber_diffuse_models() {
  static const std::vector<std::string> v = {"LAMBERT", "OREN_NAYAR", "ASHIKHMIN_SHIRLEY", "TOON"};
  return v;
}
const std::vector<std::string>& uber_specular_models() {
  static const std::vector<std::string> v = {"NONE", "PHONG", "BLINN_PHONG", "ASHIKHMIN_SHIRLEY", "WARD", "COOK_TORRANCE"};
  return v;
}

std::vector<UberRow> run_uber_bench(const ModelBenchOptions& o, const std::string& program_dir,
                                    std::vector<Diagnostic>* diags, std::string* renderer) {
  std::vector<UberRow> rows;
  fs::path vert = fs::absolute(fs::path(program_dir) / "uber" / "uber.vert");
  fs::path frag = fs::absolute(fs::path(program_dir) / "uber" / "uber.frag");
  std::string vtext = read_text(vert), ftext = read_text(frag);
  for (const Target& t : o.targets) {
    std::vector<TimedDraw> draws;
    std::vector<UberRow> trows;
    std::string uv, uf;
    bool uber_ok = generate_stage("uber", Stage::Vertex, vtext, t, o.include_dirs, o.defines, &uv, diags, vert) &&
                   generate_stage("uber", Stage::Fragment, ftext, t, o.include_dirs, o.defines, &uf, diags, frag);
    for (const auto& d : uber_diffuse_models())
      for (const auto& s : uber_specular_models()) {
        UberRow r;
        r.target = t;
        r.diffuse = d;
        r.specular = s;
        Defines defs = o.defines;
        defs.emplace_back("SK_DIFFUSE", "SK_DIFFUSE_" + d);
        defs.emplace_back("SK_SPECULAR", "SK_SPECULAR_" + s);
        std::string sv, sf;
        bool ok = uber_ok && generate_stage("special", Stage::Vertex, vtext, t, o.include_dirs, defs, &sv, diags, vert) &&
                  generate_stage("special", Stage::Fragment, ftext, t, o.include_dirs, defs, &sf, diags, frag);
        if (!ok) {
          r.error = "shader generation failed (see diagnostics)";
          trows.push_back(r);
          continue;
        }
        r.ok = true;
        r.uber_bytes = uf.size();
        r.uber_lines = count_lines(uf);
        r.special_bytes = sf.size();
        r.special_lines = count_lines(sf);
        for (int u = 0; u < 2; ++u) {
          TimedDraw td;
          td.name = fmt::format("{} {} x {} on {}", u ? "specialized" : "uber", d, s, t.name());
          td.vertex = u ? sv : uv;
          td.fragment = u ? sf : uf;
          td.width = td.height = o.size;
          td.sphere = true;
          td.legacy = t.legacy_builtins();
          td.state = state_for(d, s, u == 0);
          draws.push_back(std::move(td));
        }
        trows.push_back(r);
      }
    TimingOptions to;
    to.context = context_for(t, o.backend, o.device);
    to.warmup = o.warmup;
    to.frames = o.frames;
    to.clock = o.clock;
    to.timeout_seconds = o.timeout_seconds;
    TimingRun tr = run_timed_draws(draws, to);
    if (renderer && renderer->empty()) *renderer = tr.renderer;
    std::size_t k = 0;
    for (auto& r : trows) {
      if (!r.ok) {
        rows.push_back(r);
        continue;
      }
      const TimedDraw& u = draws[k++];
      const TimedDraw& s = draws[k++];
      if (!tr.context_ok || !u.ok || !s.ok) {
        r.ok = false;
        r.error = !tr.context_ok ? tr.context_error : (u.ok ? s.error : u.error);
      } else {
        r.covered = s.covered;
        std::vector<double> a, b;
        for (double ns : u.frame_ns) a.push_back(ns / static_cast<double>(std::max(1LL, u.covered)));
        for (double ns : s.frame_ns) b.push_back(ns / static_cast<double>(std::max(1LL, s.covered)));
        r.uber_ns = spread_of(a);
        r.special_ns = spread_of(b);
      }
      rows.push_back(r);
    }
  }
  return rows;
}

}  // namespace sk
