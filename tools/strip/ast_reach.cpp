#include "strip/ast_reach.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include "validate/compiler_log.h"
#include "validate/glslang_check.h"

namespace sk::strip {

namespace {

using namespace glslang;

std::string base_name(const TString& mangled) {
  std::string s = mangled.c_str();
  return s.substr(0, s.find('('));
}

// Struct and block names a type uses, members' types included.
void type_names(const TType& t, std::set<std::string>* out) {
  if (t.getBasicType() != EbtStruct && t.getBasicType() != EbtBlock) return;
  if (!out->insert(t.getTypeName().c_str()).second) return;
  if (const TTypeList* members = t.getStruct())
    for (const auto& m : *members) type_names(*m.type, out);
}

class FunctionWalk : public TIntermTraverser {
 public:
  explicit FunctionWalk(AstFunction* f) : f_(f) {}

  void visitSymbol(TIntermSymbol* s) override {
    f_->names.insert(s->getName().c_str());
    type_names(s->getType(), &f_->names);
  }

  bool visitAggregate(TVisit, TIntermAggregate* n) override {
    if (n->getOp() == EOpFunctionCall) f_->calls.insert(n->getName().c_str());
    // Constructors and return values name struct types without any symbol of that type.
    type_names(n->getType(), &f_->names);
    return true;
  }

  bool visitUnary(TVisit, TIntermUnary* n) override {
    type_names(n->getType(), &f_->names);
    return true;
  }

 private:
  AstFunction* f_;
};

EShLanguage language(Stage s) { return s == Stage::Vertex ? EShLangVertex : EShLangFragment; }

}  // namespace

AstFacts ast_facts(const Target& t, Stage stage, const std::string& text, const LineMap& map,
                   const std::string& label) {
  AstFacts out;
  glslang_init();
  TShader sh(language(stage));
  const char* src = text.c_str();
  sh.setStrings(&src, 1);
  const EShMessages msgs = static_cast<EShMessages>(EShMsgDefault | EShMsgEnhanced);
  out.parsed = sh.parse(GetDefaultResources(), t.es ? 100 : 110, false, msgs);
  if (!out.parsed) {
    out.diags = parse_glslang_log(sh.getInfoLog(), &map, label);
    return out;
  }
  TIntermediate* ast = sh.getIntermediate();
  TIntermAggregate* root = ast && ast->getTreeRoot() ? ast->getTreeRoot()->getAsAggregate() : nullptr;
  if (!root) return out;
  for (TIntermNode* n : root->getSequence()) {
    TIntermAggregate* a = n->getAsAggregate();
    if (!a) continue;
    if (a->getOp() == EOpFunction) {
      AstFunction f;
      f.mangled = a->getName().c_str();
      f.name = base_name(a->getName());
      f.line = a->getLoc().line;
      FunctionWalk w(&f);
      a->traverse(&w);
      out.functions.push_back(std::move(f));
    } else if (a->getOp() == EOpLinkerObjects) {
      for (TIntermNode* s : a->getSequence())
        if (TIntermSymbol* sym = s->getAsSymbolNode(); sym && sym->getQualifier().storage == EvqVaryingOut) {
          out.outputs.insert(sym->getName().c_str());
          if (sym->getBasicType() == EbtBlock) out.outputs.insert(sym->getType().getTypeName().c_str());
        }
    }
  }
  return out;
}

}  // namespace sk::strip
