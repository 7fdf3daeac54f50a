// Shared by the engine-output tests: the package built once at build time with every engine
// output on (SHADEKIT_ENGINE_OUT, see CMakeLists.txt), its reflection JSON, a GL context per
// target kind, the drawing state, and loose-uniform variants made in process for comparison.
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "common/target.h"
#include "generate/variant.h"
#include "gl/context.h"
#include "manifest/manifest.h"
#include "render/draw.h"

namespace sk::engine_test {

// Both overridable from the environment, to run the binary on another machine (a GPU's).
inline std::filesystem::path env_path(const char* name, const char* fallback) {
  const char* e = std::getenv(name);
  return e && *e ? e : fallback;
}
inline const std::filesystem::path kRoot = env_path("SHADEKIT_SOURCE_DIR", SHADEKIT_SOURCE_DIR);
inline const std::filesystem::path kOut = env_path("SHADEKIT_ENGINE_OUT", SHADEKIT_ENGINE_OUT);

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline nlohmann::json reflection(const std::string& program, const std::string& target) {
  return nlohmann::json::parse(slurp(kOut / target / (program + ".reflect.json")));
}

inline const Manifest& bundled() {
  static Manifest m = load_manifest(kRoot / "manifest.toml");
  return m;
}

// The bundled targets whose build has uniform blocks.
inline std::vector<Target> block_targets() {
  std::vector<Target> out;
  for (const auto& t : bundled().targets)
    if (t.uniform_blocks()) out.push_back(t);
  return out;
}

// One context per kind, made once: OSMesa core 4.5 for core targets, EGL GLES 3.2 for ES;
// with SHADEKIT_EGL_DEVICE=N, both on EGL device N (an NVIDIA GPU, say).
inline gl::Context* context_for(const Target& t) {
  static std::unique_ptr<gl::Context> core, es;
  std::unique_ptr<gl::Context>& c = t.es ? es : core;
  if (!c) {
    gl::ContextRequest rq;
    if (t.es) {
      rq.backend = gl::Backend::EGL;
      rq.profile = gl::Profile::ES;
      rq.major = 3;
      rq.minor = 2;
    } else {
      rq.profile = t.legacy_builtins() ? gl::Profile::Compatibility : gl::Profile::Core;
    }
    if (const char* d = std::getenv("SHADEKIT_EGL_DEVICE"); d && *d) {
      rq.backend = gl::Backend::EGL;
      rq.device = std::atoi(d);
    }
    std::string err;
    c = gl::create_context(rq, &err);
    EXPECT_TRUE(c) << err;
  }
  if (c) c->make_current();
  return c.get();
}

// A loose-uniform (or block) variant of a manifest program, made in process.
inline std::string variant(const ProgramSpec& p, Stage st, const Target& t, bool blocks) {
  VariantRequest rq;
  rq.source = st == Stage::Vertex ? p.vertex : p.fragment;
  rq.stage = st;
  rq.target = t;
  rq.include_dirs = bundled().include_dirs;
  rq.defines = bundled().defines;
  rq.defines.insert(rq.defines.end(), p.defines.begin(), p.defines.end());
  rq.uniform_blocks = blocks;
  Variant v = generate_variant(rq);
  EXPECT_TRUE(v.ok());
  return v.text_plain;
}

inline const ProgramSpec& program(const std::string& name) {
  for (const auto& p : bundled().programs)
    if (p.name == name) return p;
  throw std::runtime_error("no program " + name);
}

// Two lights, every material term, a perspective camera: the state every image test draws.
inline ShadingState scene_state() {
  ShadingState s;
  LightState a, b;
  a.ambient = {0.05f, 0.04f, 0.03f, 1};
  a.diffuse = {0.9f, 0.8f, 0.7f, 1};
  a.specular = {0.6f, 0.6f, 0.5f, 1};
  a.position = glm::vec4(glm::normalize(glm::vec3(0.4f, 0.6f, 1.0f)), 0.0f);
  b.ambient = {0.02f, 0.02f, 0.05f, 1};
  b.diffuse = {0.2f, 0.3f, 0.6f, 1};
  b.specular = {0.3f, 0.3f, 0.4f, 1};
  b.position = {-2.0f, 1.0f, 1.5f, 1.0f};
  s.lights = {a, b};
  s.material.emission = {0.01f, 0.0f, 0.02f, 1};
  s.material.ambient = {0.2f, 0.2f, 0.25f, 1};
  s.material.diffuse = {0.7f, 0.5f, 0.4f, 1};
  s.material.specular = {0.5f, 0.5f, 0.5f, 1};
  s.material.shininess = 24;
  s.light_model_ambient = {0.1f, 0.1f, 0.1f, 1};
  s.modelview = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3.2f)), 0.4f, glm::vec3(0.3f, 1, 0));
  s.projection = glm::perspective(glm::radians(40.0f), 1.0f, 0.5f, 10.0f);
  return s;
}

// The package's parameters, with non-default values so a misplaced one shows in the image.
inline void set_parameters(ShadingState& s, const nlohmann::json& refl) {
  const std::pair<const char*, float> f[] = {{"sk_roughness", 0.35f}, {"sk_F0", 0.04f}, {"sk_nu", 20.0f}, {"sk_nv", 80.0f}};
  const std::pair<const char*, int> i[] = {{"sk_diffuse_model", 1}, {"sk_specular_model", 5}};
  for (const auto& b : refl["blocks"])
    for (const auto& m : b["members"]) {
      std::string n = m["name"];
      for (const auto& [k, v] : f)
        if (n == k) s.uniforms_f[k] = {v};
      for (const auto& [k, v] : i)
        if (n == k) s.uniforms_i[k] = {v};
    }
}

}  // namespace sk::engine_test
