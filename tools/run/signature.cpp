#include "run/signature.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <fmt/format.h>

#include "generate/variant.h"
#include "validate/compiler_log.h"
#include "validate/glslang_check.h"

namespace sk {
namespace fs = std::filesystem;

std::string GlslType::glsl() const {
  if (components == 1) return base == 'f' ? "float" : base == 'i' ? "int" : base == 'u' ? "uint" : "bool";
  const char* p = base == 'f' ? "" : base == 'i' ? "i" : base == 'u' ? "u" : "b";
  return fmt::format("{}vec{}", p, components);
}

int FunctionSig::input_components() const {
  int n = 0;
  for (const auto& p : params)
    if (!p.out) n += p.type.components;
  return n;
}

namespace {

bool to_type(const glslang::TType& t, GlslType* out) {
  if (t.isArray() || t.isMatrix() || t.isStruct()) return false;
  switch (t.getBasicType()) {
    case glslang::EbtFloat: out->base = 'f'; break;
    case glslang::EbtInt: out->base = 'i'; break;
    case glslang::EbtUint: out->base = 'u'; break;
    case glslang::EbtBool: out->base = 'b'; break;
    default: return false;
  }
  out->components = t.isScalar() ? 1 : t.getVectorSize();
  return out->components >= 1 && out->components <= 4;
}

class Collector : public glslang::TIntermTraverser {
 public:
  std::vector<FunctionSig> found;
  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    if (node->getOp() != glslang::EOpFunction) return true;
    FunctionSig f;
    std::string mangled = node->getName().c_str();
    f.name = mangled.substr(0, mangled.find('('));
    if (f.name == "main") return false;
    const glslang::TType& rt = node->getType();
    f.void_result = rt.getBasicType() == glslang::EbtVoid;
    if (!f.void_result && !to_type(rt, &f.result)) f.supported = false;
    auto& seq = node->getSequence();
    if (!seq.empty()) {
      if (auto* params = seq[0]->getAsAggregate(); params && params->getOp() == glslang::EOpParameters) {
        for (auto* p : params->getSequence()) {
          auto* sym = p->getAsSymbolNode();
          if (!sym) continue;
          ParamSig ps;
          ps.name = sym->getName().c_str();
          auto q = sym->getType().getQualifier().storage;
          ps.out = q == glslang::EvqOut || q == glslang::EvqInOut;
          if (!to_type(sym->getType(), &ps.type)) f.supported = false;
          f.params.push_back(ps);
        }
      }
    }
    found.push_back(std::move(f));
    return false;  // no need to walk the body
  }
};

}  // namespace

std::vector<FunctionSig> read_signatures(const std::string& module,
                                         const std::vector<fs::path>& include_dirs,
                                         std::vector<Diagnostic>* diags) {
  SourceFile entry;
  entry.path = fs::current_path() / "<signature probe>.frag";
  entry.display = "<signature probe>";
  entry.text = fmt::format("#include \"{}\"\nvoid main() {{}}\n", module);
  VariantRequest rq;
  rq.stage = Stage::Fragment;
  rq.target = *parse_target("450");
  rq.include_dirs = include_dirs;
  rq.source_text = &entry;
  Variant v = generate_variant(rq);
  diags->insert(diags->end(), v.diags.begin(), v.diags.end());
  if (!v.ok()) return {};
  // Parse only (no link): the tree holds every function defined.
  glslang_init();
  glslang::TShader sh(EShLangFragment);
  const char* src = v.text_plain.c_str();
  sh.setStrings(&src, 1);
  if (!sh.parse(GetDefaultResources(), 110, false, static_cast<EShMessages>(EShMsgDefault | EShMsgEnhanced))) {
    auto d = parse_glslang_log(sh.getInfoLog(), &v.map, module);
    diags->insert(diags->end(), d.begin(), d.end());
    if (!has_errors(*diags))
      diags->push_back({module, 0, 0, Severity::Error, "glslang rejects the module", "glslang"});
    return {};
  }
  Collector c;
  sh.getIntermediate()->getTreeRoot()->traverse(&c);
  return c.found;
}

bool check_nlv_signature(const FunctionSig& fn, const std::string& command, std::vector<std::string>* params,
                         std::string* error) {
  bool has_n = false, has_l = false;
  params->clear();
  if (!fn.supported || fn.void_result || fn.result.base != 'f' || fn.result.components != 1) {
    *error = fmt::format("{}: {} needs a function that returns a float", fn.name, command);
    return false;
  }
  for (const auto& p : fn.params) {
    const bool vec3 = p.type.base == 'f' && p.type.components == 3;
    if (p.out) {
      *error = fmt::format("{}: parameter {} is an out parameter; {} needs in parameters only", fn.name, p.name, command);
      return false;
    }
    if (p.name == "N" || p.name == "L" || p.name == "V") {
      if (!vec3) {
        *error = fmt::format("{}: parameter {} is a {}, expected vec3", fn.name, p.name, p.type.glsl());
        return false;
      }
      has_n |= p.name == "N";
      has_l |= p.name == "L";
      continue;
    }
    if (p.type.base != 'f' || p.type.components != 1) {
      *error = fmt::format("{}: parameter {} is a {}; {} sets N, L, V itself and takes only "
                           "float parameters from --param", fn.name, p.name, p.type.glsl(), command);
      return false;
    }
    params->push_back(p.name);
  }
  if (!has_n || !has_l) {
    *error = fmt::format("{}: {} needs vec3 parameters named N and L (and V for a view-dependent function)",
                         fn.name, command);
    return false;
  }
  return true;
}

std::vector<std::vector<double>> value_combinations(const std::vector<std::vector<double>>& lists) {
  std::vector<std::vector<double>> out{{}};
  for (const auto& values : lists) {
    std::vector<std::vector<double>> next;
    for (const auto& prefix : out)
      for (double v : values) {
        auto c = prefix;
        c.push_back(v);
        next.push_back(std::move(c));
      }
    out = std::move(next);
  }
  return out;
}

}  // namespace sk
