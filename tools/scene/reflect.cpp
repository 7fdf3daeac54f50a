// glslang reflection with types (validate/glslang_check.h lists names only) and SPIR-V counts.
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <memory>

#include "scene/scene_build.h"
#include "validate/glslang_check.h"

namespace sk {

long spirv_instruction_count(const std::vector<std::uint32_t>& words) {
  long n = 0;
  for (std::size_t i = 5; i < words.size();) {
    std::uint32_t wc = words[i] >> 16;
    if (wc == 0) break;
    ++n;
    i += wc;
  }
  return n;
}

namespace {

std::string gl_type_name(int t) {
  switch (t) {
    case 0x1406: return "float";
    case 0x8B50: return "vec2";
    case 0x8B51: return "vec3";
    case 0x8B52: return "vec4";
    case 0x1404: return "int";
    case 0x8B53: return "ivec2";
    case 0x8B54: return "ivec3";
    case 0x8B55: return "ivec4";
    case 0x8B56: return "bool";
    case 0x8B5A: return "mat2";
    case 0x8B5B: return "mat3";
    case 0x8B5C: return "mat4";
    case 0x8B5E: return "sampler2D";
    default: return "unknown";
  }
}

}  // namespace

std::vector<UniformInfo> reflect_varyings(const Target& t, const Variant& fragment) {
  glslang_init();
  // The fragment stage alone: its pipeline inputs are the varyings it reads.
  glslang::TShader sh(EShLangFragment);
  const char* src = fragment.text_plain.c_str();
  sh.setStrings(&src, 1);
  glslang::TProgram program;
  if (!sh.parse(GetDefaultResources(), t.es ? 100 : 110, false, EShMsgDefault)) return {};
  program.addShader(&sh);
  // IntermediateIO: the stages present (here the fragment one) bound the pipeline, not vertex..fragment.
  if (!program.link(EShMsgDefault) || !program.buildReflection(EShReflectionIntermediateIO)) return {};
  std::vector<UniformInfo> out;
  for (int i = 0; i < program.getNumPipeInputs(); ++i) {
    const auto& v = program.getPipeInput(i);
    if (v.name.rfind("gl_", 0) == 0) continue;  // built-ins (gl_FragCoord, ...)
    out.push_back({v.name, gl_type_name(v.glDefineType)});
  }
  std::sort(out.begin(), out.end(), [](const UniformInfo& a, const UniformInfo& b) { return a.name < b.name; });
  return out;
}

std::vector<UniformInfo> reflect_uniforms(const Target& t, const std::vector<Variant>& stages) {
  glslang_init();
  std::vector<std::unique_ptr<glslang::TShader>> shaders;
  glslang::TProgram program;
  for (const auto& v : stages) {
    auto sh = std::make_unique<glslang::TShader>(v.stage == Stage::Vertex ? EShLangVertex : EShLangFragment);
    const char* src = v.text_plain.c_str();
    sh->setStrings(&src, 1);
    if (!sh->parse(GetDefaultResources(), t.es ? 100 : 110, false, EShMsgDefault)) return {};
    shaders.push_back(std::move(sh));
  }
  for (auto& sh : shaders) program.addShader(sh.get());
  if (!program.link(EShMsgDefault) || !program.buildReflection()) return {};
  std::vector<UniformInfo> out;
  for (int i = 0; i < program.getNumUniformVariables(); ++i) {
    const auto& u = program.getUniform(i);
    out.push_back({u.name, gl_type_name(u.glDefineType)});
  }
  std::sort(out.begin(), out.end(), [](const UniformInfo& a, const UniformInfo& b) { return a.name < b.name; });
  return out;
}

}  // namespace sk
