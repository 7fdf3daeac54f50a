// reflect_program: glslang's reflection of the linked program, plus the varyings from each
// stage's linker objects (glslang's program reflection lists only the first stage's inputs
// and the last stage's outputs).
#include <fmt/format.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <cctype>
#include <map>

#include "common/uniform_blocks.h"
#include "reflect/reflection.h"
#include "reflect/std140.h"

namespace sk {

namespace {

// GL's naming (arrays of basic types as "name[0]", arrays of structs element by element),
// every member of an active std140 block whether the code reads it or not (GL makes them
// all active: OpenGL 4.5, section 7.6.2.2), inputs and outputs as declared.
constexpr int kReflectionOptions = EShReflectionStrictArraySuffix | EShReflectionBasicArraySuffix |
                                   EShReflectionAllBlockVariables | EShReflectionSharedStd140UBO;

int array_size_of(const glslang::TType& t) { return t.isArray() ? t.getOuterArraySize() : 1; }

std::optional<int> location_of(const glslang::TType& t) {
  if (!t.getQualifier().hasLocation()) return std::nullopt;
  return static_cast<int>(t.getQualifier().layoutLocation);
}

// Built-in variables, and glslang's name for the anonymous gl_PerVertex block.
bool builtin(const std::string& name) { return name.rfind("gl_", 0) == 0 || name.rfind("anon@", 0) == 0; }

std::vector<std::string> stage_names(EShLanguageMask m) {
  std::vector<std::string> s;
  if (m & EShLangVertexMask) s.push_back("vertex");
  if (m & EShLangFragmentMask) s.push_back("fragment");
  return s;
}

// The user-declared in/out variables of one stage, from its linker objects.
std::vector<std::pair<std::string, const glslang::TType*>> stage_io(glslang::TIntermediate* im,
                                                                     glslang::TStorageQualifier q) {
  std::vector<std::pair<std::string, const glslang::TType*>> out;
  glslang::TIntermAggregate* root = im ? im->getTreeRoot()->getAsAggregate() : nullptr;
  if (!root || root->getSequence().empty()) return out;
  glslang::TIntermAggregate* objs = root->getSequence().back()->getAsAggregate();
  if (!objs || objs->getOp() != glslang::EOpLinkerObjects) return out;
  for (TIntermNode* n : objs->getSequence()) {
    glslang::TIntermSymbol* s = n->getAsSymbolNode();
    if (!s || s->getQualifier().storage != q) continue;
    std::string name = s->getName().c_str();
    if (!builtin(name)) out.emplace_back(name, &s->getType());
  }
  return out;
}

// "sk_diffuse_model" -> the macros SK_DIFFUSE_<NAME> with integer values (model_ids.glsl).
std::optional<Selector> selector_of(const std::string& uniform,
                                    const std::vector<std::pair<std::string, std::string>>& macros) {
  const std::string suffix = "_model";
  if (uniform.rfind("sk_", 0) != 0 || uniform.size() <= 3 + suffix.size() ||
      uniform.compare(uniform.size() - suffix.size(), suffix.size(), suffix) != 0)
    return std::nullopt;
  std::string kind = uniform.substr(3, uniform.size() - 3 - suffix.size());
  std::string prefix = "SK_";
  for (char c : kind) prefix += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  prefix += "_";
  Selector s;
  s.uniform = uniform;
  for (const auto& [name, value] : macros) {
    if (name.rfind(prefix, 0) != 0 || name == prefix + "MODEL") continue;
    if (value.empty() || value.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string v = name.substr(prefix.size());
    for (char& c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    s.values.emplace_back(v, std::stoi(value));
  }
  std::sort(s.values.begin(), s.values.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  if (s.values.empty()) return std::nullopt;
  return s;
}

}  // namespace

std::optional<ProgramReflection> reflect_program(const ReflectInput& in, std::string* error) {
  std::optional<ProgramReflection> result;
  with_glslang_program(in.target, in.stages, [&](glslang::TProgram* p) {
    if (!p) {
      *error = "glslang does not link the program";
      return;
    }
    if (!p->buildReflection(kReflectionOptions)) {
      *error = "glslang's reflection failed";
      return;
    }
    ProgramReflection r;
    r.program = in.program;
    r.target = in.target;
    r.version_line = in.target.version_line();
    r.defines = in.defines;
    r.glslang = glslang_version();
    for (int i = 0; i < p->getNumPipeInputs(); ++i) {
      const auto& o = p->getPipeInput(i);
      if (builtin(o.name)) continue;
      r.attributes.push_back({o.name, glsl_type_name(*o.getType()), array_size_of(*o.getType()), location_of(*o.getType())});
    }
    for (int i = 0; i < p->getNumPipeOutputs(); ++i) {
      const auto& o = p->getPipeOutput(i);
      // gl_FragColor is the output where the language has no declared one (1.20, ES 1.00).
      r.outputs.push_back({o.name, glsl_type_name(*o.getType()), array_size_of(*o.getType()), location_of(*o.getType())});
    }
    auto outs = stage_io(p->getIntermediate(EShLangVertex), glslang::EvqVaryingOut);
    auto ins = stage_io(p->getIntermediate(EShLangFragment), glslang::EvqVaryingIn);
    for (const auto& [name, type] : outs) {
      bool read = std::any_of(ins.begin(), ins.end(), [&](const auto& x) { return x.first == name; });
      r.varyings.push_back({name, glsl_type_name(*type), array_size_of(*type), read});
    }
    std::sort(r.varyings.begin(), r.varyings.end(), [](const auto& a, const auto& b) { return a.name < b.name; });

    for (int i = 0; i < p->getNumUniformBlocks(); ++i) {
      const auto& o = p->getUniformBlock(i);
      ReflectedBlock b;
      b.name = o.name;
      b.size = o.size;
      b.buffer_size = (o.size + 15) / 16 * 16;
      b.stages = stage_names(o.stages);
      b.binding_in_source = o.getType()->getQualifier().hasBinding();
      int pkg = package_block_binding(b.name);
      b.binding = b.binding_in_source ? o.getBinding() : pkg >= 0 ? pkg : 16 + i;
      auto fields = std140_fields(*o.getType(), error);
      if (!fields) {
        *error = fmt::format("block {}: {}", b.name, *error);
        return;
      }
      b.layout = std::move(*fields);
      r.blocks.push_back(std::move(b));
    }
    for (int i = 0; i < p->getNumUniformVariables(); ++i) {
      const auto& o = p->getUniform(i);
      const glslang::TType& t = *o.getType();
      if (o.index >= 0 && o.index < static_cast<int>(r.blocks.size())) {
        ReflectedMember m;
        m.name = o.name;
        m.type = glsl_type_name(t);
        m.offset = o.offset;
        m.array_size = t.isArray() ? t.getOuterArraySize() : 1;
        m.array_stride = o.arrayStride;
        m.row_major = t.getQualifier().layoutMatrix == glslang::ElmRowMajor;
        m.matrix_stride = t.isMatrix() ? 16 : 0;  // std140: a matrix's columns (rows) at a vec4's stride
        if (auto l = std140_layout(t, error)) m.size = t.isArray() ? m.array_stride * m.array_size : l->size;
        r.blocks[static_cast<std::size_t>(o.index)].members.push_back(std::move(m));
      } else if (t.getBasicType() == glslang::EbtSampler) {
        r.samplers.push_back({o.name, glsl_type_name(t), o.size > 0 ? o.size : 1, location_of(t)});
      } else {
        r.uniforms.push_back({o.name, glsl_type_name(t), o.size > 0 ? o.size : 1, location_of(t)});
      }
      if (auto s = selector_of(o.name, in.macros)) r.selectors.push_back(std::move(*s));
    }
    for (auto& b : r.blocks) {
      std::stable_sort(b.members.begin(), b.members.end(),
                       [](const auto& x, const auto& y) { return x.offset < y.offset; });
      // The layout tree (which the C++ header mirrors) must put every member where glslang
      // does, or the header would lie.
      std::vector<std::pair<std::string, int>> leaves;
      std140_leaves(b.layout, "", 0, &leaves);
      std::map<std::string, int> at(leaves.begin(), leaves.end());
      for (const auto& m : b.members) {
        auto it = at.find(m.name);
        if (it == at.end() || it->second != m.offset) {
          *error = fmt::format("block {}: member {} at offset {} in glslang's reflection, {} in the std140 layout",
                               b.name, m.name, m.offset, it == at.end() ? std::string("absent") : std::to_string(it->second));
          return;
        }
      }
      if (leaves.size() != b.members.size()) {
        *error = fmt::format("block {}: {} members in glslang's reflection, {} in the std140 layout", b.name,
                             b.members.size(), leaves.size());
        return;
      }
    }
    std::sort(r.blocks.begin(), r.blocks.end(), [](const auto& x, const auto& y) { return x.binding < y.binding; });
    auto by_name = [](const auto& x, const auto& y) { return x.name < y.name; };
    std::sort(r.uniforms.begin(), r.uniforms.end(), by_name);
    std::sort(r.samplers.begin(), r.samplers.end(), by_name);
    std::sort(r.selectors.begin(), r.selectors.end(), [](const auto& x, const auto& y) { return x.uniform < y.uniform; });
    result = std::move(r);
  });
  return result;
}

}  // namespace sk
