#include "bench/peers.h"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "bench/peer_references.h"
#include "reference/registry.h"

namespace sk {
namespace fs = std::filesystem;

namespace {

struct PeerSpec {
  std::string family, package, name;  // name: sk_peer_<name>, peer_reference(name)
  std::string entry;                  // stackgl: file in the package; lygia: include path
  std::string params, body;           // adapter signature (our model's order) and body
  std::string ours;                   // our model of the same name ("" none)
  std::string test_stem, test_function;
  std::string notes;
};

const std::vector<PeerSpec>& specs() {
  static const std::vector<PeerSpec> s = {
      {"stackgl", "glsl-diffuse-lambert", "stackgl_lambert", "index.glsl", "vec3 N, vec3 L",
       "return lambertDiffuse(L, N);", "sk_lambert", "lambert", "sk_lambert", "same formula: max(0, N.L)"},
      {"stackgl", "glsl-diffuse-oren-nayar", "stackgl_oren_nayar", "index.glsl", "vec3 N, vec3 L, vec3 V, float roughness",
       "return orenNayarDiffuse(L, V, N, roughness, 1.0);", "sk_oren_nayar", "oren_nayar", "sk_oren_nayar",
       "s/t form (s = L.V - N.L N.V, t = max(N.L, N.V) if s >= 0), A = 1 + r2 (albedo/(r2+0.13) + 0.5/(r2+0.33)) "
       "(ours: 1 - 0.5 r2/(r2+0.33)), times albedo/pi (albedo = 1; ours: no 1/pi), no C3 term, no gate on N.V"},
      {"stackgl", "glsl-specular-phong", "stackgl_phong", "index.glsl", "vec3 N, vec3 L, vec3 V, float shininess",
       "return phongSpecular(L, V, N, shininess);", "sk_phong", "phong", "sk_phong",
       "same lobe pow(max(0, R.V), s); no N.L > 0 gate (lit from below the horizon); pow(0, 0) at s = 0 is undefined"},
      {"stackgl", "glsl-specular-blinn-phong", "stackgl_blinn_phong", "index.glsl", "vec3 N, vec3 L, vec3 V, float shininess",
       "return blinnPhongSpecular(L, V, N, shininess);", "sk_blinn_phong", "blinn_phong", "sk_blinn_phong",
       "same lobe pow(max(0, N.H), s); no N.L gate; normalize(L + V) is NaN at L = -V; pow(0, 0) at s = 0"},
      {"stackgl", "glsl-specular-beckmann", "stackgl_beckmann", "index.glsl", "vec3 N, vec3 L, vec3 V, float roughness",
       "return beckmannSpecular(L, V, N, roughness);", "", "cook_torrance", "sk_cook_torrance",
       "Beckmann D alone, exp(-tan^2/m^2) / (pi m^2 cos^4), N.H clamped to 1e-4; no shadekit model of that name "
       "(sk_cook_torrance's R is this D without the 1/pi)"},
      {"stackgl", "glsl-specular-cook-torrance", "stackgl_cook_torrance", "index.glsl",
       "vec3 N, vec3 L, vec3 V, float roughness, float F0", "return cookTorranceSpecular(L, V, N, roughness, 5.0);",
       "sk_cook_torrance", "cook_torrance", "sk_cook_torrance",
       "F = (1 - N.V)^fresnel, an exponent (adapter: 5; F0 unused) instead of Schlick F(H.V, F0); D with 1/pi; "
       "divides by pi N.V (ours: G/(N.V), D without pi)"},
      {"lygia", "lygia", "lygia_lambert", "lygia/lighting/diffuse/lambert.glsl", "vec3 N, vec3 L",
       "return diffuseLambert(L, N);", "sk_lambert", "lambert", "sk_lambert", "same formula: max(0, N.L)"},
      {"lygia", "lygia", "lygia_oren_nayar", "lygia/lighting/diffuse/orenNayar.glsl", "vec3 N, vec3 L, vec3 V, float roughness",
       "return diffuseOrenNayar(L, N, V, dot(N, V), dot(N, L), roughness);", "sk_oren_nayar", "oren_nayar", "sk_oren_nayar",
       "stackgl's s/t form with A = 1 + r2 (1/(r2+0.13) + 0.5/(r2+0.33)) and no 1/pi (= pi x stackgl at albedo 1); "
       "ours: the full Oren-Nayar (C1, C2, C3) with A = 1 - 0.5 r2/(r2+0.33)"},
      {"lygia", "lygia", "lygia_phong", "lygia/lighting/specular/phong.glsl", "vec3 N, vec3 L, vec3 V, float shininess",
       "return specularPhong(L, N, V, shininess);", "sk_phong", "phong", "sk_phong",
       "pow(max(0, reflect(L, N).(-V)), s) = the same lobe; no N.L gate; pow(0, 0) at s = 0"},
      {"lygia", "lygia", "lygia_blinn_phong", "lygia/lighting/specular/blinnPhong.glsl", "vec3 N, vec3 L, vec3 V, float shininess",
       "return specularBlinnPhong(dot(N, normalize(L + V)), shininess);", "sk_blinn_phong", "blinn_phong", "sk_blinn_phong",
       "pow(max(0, N.H), s) on the caller's N.H (adapter: normalize(L + V), NaN at L = -V); no N.L gate"},
      {"lygia", "lygia", "lygia_beckmann", "lygia/lighting/common/beckmann.glsl", "vec3 N, vec3 L, vec3 V, float roughness",
       "return beckmann(dot(N, normalize(L + V)), roughness);", "", "cook_torrance", "sk_cook_torrance",
       "stackgl's Beckmann D (same code); no shadekit model of that name"},
      {"lygia", "lygia", "lygia_ward", "lygia/lighting/specular/ward.glsl",
       "vec3 N, vec3 L, vec3 V, vec3 X, vec3 Y, float ax, float ay", "return specularWard(L, N, V, X, ax, ay);",
       "sk_ward_anisotropic", "ward", "sk_ward_anisotropic",
       "exponent 2((X.H/ax)^2 + (Y.H/ay)^2)/(1 + N.H) instead of ((X.H/ax)^2 + (Y.H/ay)^2)/(N.H)^2: equal only to "
       "first order at the peak; Y rebuilt as normalize(cross(N, X)); gates N.L < 0, N.V < 0 (0 passes)"},
      {"lygia", "lygia", "lygia_cook_torrance", "lygia/lighting/specular/cookTorrance.glsl",
       "vec3 N, vec3 L, vec3 V, float roughness, float F0",
       "vec3 H = normalize(L + V);\n  return specularCookTorrance(L, N, H, dot(N, V), dot(N, L), dot(N, H), roughness, vec3(F0)).x;",
       "sk_cook_torrance", "cook_torrance", "sk_cook_torrance",
       "another model: GGX D (alpha = roughness), Smith-GGX height-correlated visibility, Schlick F(L.H) with "
       "f90 = saturate(49.5 F0); returns the BRDF (no N.L); ours: Beckmann D, Cook-Torrance G, F(H.V), R without pi, x N.L"},
  };
  return s;
}

std::string read_text(const fs::path& p, bool* ok = nullptr) {
  std::ifstream in(p, std::ios::binary);
  if (ok) *ok = static_cast<bool>(in);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string package_version(const fs::path& pkg_dir) {
  std::string j = read_text(pkg_dir / "package.json");
  std::smatch m;
  if (std::regex_search(j, m, std::regex("\"version\"\\s*:\\s*\"([^\"]+)\""))) return m[1];
  return "?";
}

bool installed(const fs::path& nm) {
  for (const auto& p : peer_packages())
    if (!fs::exists(nm / p / "package.json")) return false;
  return true;
}

}  // namespace

const std::vector<std::string>& peer_packages() {
  static const std::vector<std::string> p = {
      "lygia", "glsl-diffuse-lambert", "glsl-diffuse-oren-nayar", "glsl-specular-phong",
      "glsl-specular-blinn-phong", "glsl-specular-beckmann", "glsl-specular-cook-torrance"};
  return p;
}

PeerSetup ensure_peers(const fs::path& cache, bool install) {
  PeerSetup s;
  s.cache = fs::absolute(cache);
  s.node_modules = s.cache / "node_modules";
  s.adapters = s.cache / "adapters";
  if (installed(s.node_modules)) {
    s.status = "peers from the cache " + s.cache.string();
  } else if (!install) {
    s.status = "peers not installed in " + s.cache.string();
    return s;
  } else {
    std::error_code ec;
    fs::create_directories(s.cache, ec);
    std::string cmd = fmt::format("npm install --prefix '{}' --no-audit --no-fund --loglevel=error", s.cache.string());
    for (const auto& p : peer_packages()) cmd += " " + p;
    cmd += " >'" + (s.cache / "npm-install.log").string() + "' 2>&1";
    int rc = std::system(cmd.c_str());
    if (rc != 0 || !installed(s.node_modules)) {
      s.status = fmt::format("npm install failed (exit {}; npm or the registry unavailable?): see {}; "
                             "benchmarking shadekit only", rc, (s.cache / "npm-install.log").string());
      return s;
    }
    s.status = "peers installed with npm into " + s.cache.string();
  }
  for (const auto& p : peer_packages()) s.packages.push_back(p + " " + package_version(s.node_modules / p));
  s.available = true;
  return s;
}

std::string glslify_inline(const fs::path& file, const fs::path& nm, const std::string& rename, std::string* error,
                           int depth) {
  if (depth > 8) {
    *error = "glslify require nesting too deep at " + file.string();
    return {};
  }
  bool ok = false;
  std::string text = read_text(file, &ok);
  if (!ok) {
    *error = "cannot read " + file.string();
    return {};
  }
  static const std::regex req(R"(^\s*#pragma\s+glslify\s*:\s*(\w+)\s*=\s*require\(\s*['"]?([^'")]+)['"]?\s*\)\s*$)");
  static const std::regex exp(R"(^\s*#pragma\s+glslify\s*:\s*export\(\s*(\w+)\s*\)\s*$)");
  std::istringstream in(text);
  std::string line, out, exported;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, exp)) {
      exported = m[1];
      continue;
    }
    if (std::regex_match(line, m, req)) {
      std::string what = m[2];
      fs::path p;
      if (what.rfind("./", 0) == 0 || what.rfind("../", 0) == 0) p = file.parent_path() / what;
      else if (what.find('/') == std::string::npos) p = nm / what / "index.glsl";
      else p = nm / what;
      if (p.extension() != ".glsl") p += ".glsl";
      std::string sub = glslify_inline(p, nm, m[1], error, depth + 1);
      if (!error->empty()) return {};
      out += "// glslify: " + std::string(m[1]) + " = require(" + what + ")\n" + sub + "\n";
      continue;
    }
    out += line + "\n";
  }
  if (!rename.empty() && !exported.empty() && rename != exported)
    out = std::regex_replace(out, std::regex("\\b" + exported + "\\b"), rename);
  return out;
}

std::vector<BenchImpl> make_peer_impls(const PeerSetup& s, const ModelBenchOptions& o, std::vector<Diagnostic>* diags) {
  std::vector<BenchImpl> out;
  if (!s.available) return out;
  std::error_code ec;
  fs::create_directories(s.adapters / "sk_peer", ec);
  for (const PeerSpec& p : specs()) {
    std::string guard = "SK_PEER_" + p.name + "_GLSL";
    for (auto& c : guard) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    std::string text = fmt::format("// Adapter (generated by shadekit bench models): {} {}\n#ifndef {}\n#define {}\n",
                                   p.family, p.package, guard, guard);
    if (p.family == "stackgl") {
      std::string err;
      std::string body = glslify_inline(s.node_modules / p.package / p.entry, s.node_modules, "", &err);
      if (!err.empty()) {
        diags->push_back({p.package, 0, 0, Severity::Warning, err, "bench"});
        continue;
      }
      std::string copy = "stackgl/" + p.package + ".glsl";
      fs::create_directories(s.adapters / "stackgl", ec);
      std::ofstream(s.adapters / copy) << "// " << p.package << "/" << p.entry
                                       << " with the glslify pragmas resolved (export stripped, require inlined)\n"
                                       << body;
      text += fmt::format("#include \"{}\"\n", copy);
    } else {
      text += "#include \"lygia/lighting/shadingData/shadingData.glsl\"\n";
      text += fmt::format("#include \"{}\"\n", p.entry);
    }
    text += fmt::format("float sk_peer_{}({}) {{\n  {}\n}}\n#endif\n", p.name, p.params, p.body);
    std::string module = "sk_peer/" + p.name + ".glsl";
    std::ofstream(s.adapters / module) << text;
    std::vector<Diagnostic> sd;
    std::vector<FunctionSig> sigs = read_signatures(module, o.include_dirs, &sd);
    const FunctionSig* fn = nullptr;
    for (const auto& f : sigs)
      if (f.name == "sk_peer_" + p.name) fn = &f;
    if (!fn) {
      diags->insert(diags->end(), sd.begin(), sd.end());
      diags->push_back({module, 0, 0, Severity::Warning, "adapter sk_peer_" + p.name + " does not compile", "bench"});
      continue;
    }
    BenchImpl b;
    b.family = p.family;
    b.label = p.family == "lygia" ? "lygia " + p.entry.substr(6) : "stackgl " + p.package;
    b.module = module;
    b.fn = *fn;
    b.oracle = "peer formula (peer_references.cpp)";
    b.ref = peer_reference(p.name);
    b.ours_name = p.ours;
    if (!p.ours.empty())
      if (const ref::RefFunction* r = ref::find_reference(p.ours)) b.ours = r->eval;
    b.notes = p.notes;
    std::string err;
    if (!load_impl_tests(o.tests_dir / (p.test_stem + ".toml"), p.test_function, &b, &err)) {
      diags->push_back({p.name, 0, 0, Severity::Warning, err, "bench"});
      continue;
    }
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace sk
