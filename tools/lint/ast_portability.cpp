// Portability rules on glslang's AST: integer operations that legacy targets lack, implicit
// int-to-float conversions, and names reserved in other GLSL versions. The GLSL ES 1.00
// Appendix A rules (loops, indexing) are in ast_es100.cpp.
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <cctype>
#include <set>

#include "lint/internal.h"

namespace sk::lint {

using namespace glslang;

namespace {

const std::set<std::string>& reserved_words() {
  static const std::set<std::string> w = {
      "active", "asm", "buffer", "case", "cast", "class", "coherent", "common", "default",
      "double", "dvec2", "dvec3", "dvec4", "enum", "extern", "external", "filter", "fixed",
      "flat", "fvec2", "fvec3", "fvec4", "goto", "half", "hvec2", "hvec3", "hvec4", "inline",
      "input", "interface", "invariant", "layout", "long", "namespace", "noinline",
      "noperspective", "output", "packed", "partition", "patch", "precise", "precision",
      "public", "readonly", "resource", "restrict", "sample", "shared", "short", "sizeof",
      "smooth", "static", "subroutine", "superp", "switch", "template", "this", "typedef",
      "uint", "union", "unsigned", "using", "volatile", "writeonly", "lowp", "mediump", "highp",
      "centroid", "in", "out", "inout", "attribute", "varying", "texture", "image1D", "image2D",
      "image3D", "atomic_uint"};
  return w;
}

class Portability : public TIntermTraverser {
 public:
  explicit Portability(const StageCtx& c) : TIntermTraverser(true, false, false), c_(c) {
    modern_ = !c.v->target.legacy_keywords();
  }

  bool visitBinary(TVisit, TIntermBinary* n) override {
    switch (n->getOp()) {
      case EOpMod: case EOpModAssign:
        if (n->getType().getBasicType() == EbtFloat) break;
        [[fallthrough]];
      case EOpAnd: case EOpInclusiveOr: case EOpExclusiveOr: case EOpLeftShift: case EOpRightShift:
      case EOpAndAssign: case EOpInclusiveOrAssign: case EOpExclusiveOrAssign:
      case EOpLeftShiftAssign: case EOpRightShiftAssign:
        legacy(n->getLoc(), "the integer operator '" + std::string(op_text(n->getOp())) + "'");
        break;
      default: break;
    }
    return true;
  }

  bool visitUnary(TVisit, TIntermUnary* n) override {
    if (n->getOp() == EOpBitwiseNot) legacy(n->getLoc(), "the operator '~'");
    if (n->getOp() == EOpConvIntToFloat || n->getOp() == EOpConvUintToFloat) {
      // glslang gives an implicit conversion the operand's location; an explicit float(i)
      // has the constructor's.
      const TSourceLoc& a = n->getLoc();
      const TSourceLoc& b = n->getOperand()->getLoc();
      if (a.line == b.line && a.column == b.column && !n->getOperand()->getAsConstantUnion() &&
          !explicit_constructor(a))
        c_.report("implicit-int-to-float", a,
                  "an int converted to float implicitly: an error in GLSL ES and GLSL 1.10");
    }
    return true;
  }

  void visitSymbol(TIntermSymbol* s) override {
    if (s->getType().getBasicType() == EbtUint && s->getQualifier().storage != EvqConst)
      legacy(s->getLoc(), "the type uint");
    std::string name = s->getName().c_str();
    if (reserved_words().count(name) && seen_.insert(s->getId()).second)
      c_.report("reserved-name", s->getLoc(), "'" + name + "' is a keyword or reserved word in other GLSL versions");
  }

  bool visitAggregate(TVisit, TIntermAggregate* n) override {
    if (n->getOp() == EOpFunction) {
      std::string name = n->getName().c_str();
      name = name.substr(0, name.find('('));
      if (reserved_words().count(name))
        c_.report("reserved-name", n->getLoc(), "'" + name + "' is a keyword or reserved word in other GLSL versions");
    }
    return true;
  }

 private:
  // True when the text before the operand is "float(", "vec3(", ...: an explicit conversion.
  bool explicit_constructor(const TSourceLoc& at) const {
    const ActiveLine* l = c_.physical(at.line);
    if (!l || at.column < 1) return false;
    const std::string& t = l->text;
    std::size_t i = std::min(static_cast<std::size_t>(at.column - 1), t.size());
    while (i > 0 && (t[i - 1] == ' ' || t[i - 1] == '\t')) --i;
    if (i == 0 || t[i - 1] != '(') return false;
    --i;
    while (i > 0 && (t[i - 1] == ' ' || t[i - 1] == '\t')) --i;
    std::size_t e = i;
    while (i > 0 && (std::isalnum(static_cast<unsigned char>(t[i - 1])) || t[i - 1] == '_')) --i;
    std::string w = t.substr(i, e - i);
    return w == "float" || w.rfind("vec", 0) == 0 || w.rfind("mat", 0) == 0 || w == "double" ||
           w.rfind("dvec", 0) == 0;
  }
  static const char* op_text(TOperator op) {
    switch (op) {
      case EOpMod: case EOpModAssign: return "%";
      case EOpAnd: case EOpAndAssign: return "&";
      case EOpInclusiveOr: case EOpInclusiveOrAssign: return "|";
      case EOpExclusiveOr: case EOpExclusiveOrAssign: return "^";
      case EOpLeftShift: case EOpLeftShiftAssign: return "<<";
      default: return ">>";
    }
  }
  // Only modern variants compile these; the driver keeps the finding when the same line is
  // also compiled for a legacy target (120, 100es).
  void legacy(const TSourceLoc& loc, const std::string& what) {
    if (!modern_ || !c_.legacy_candidates) return;
    std::string file;
    int line = 0;
    if (!c_.locate(loc, &file, &line)) return;
    c_.legacy_candidates->push_back({"legacy-integer-op", Level::Error, file, line, loc.column,
                                     what + " does not exist in GLSL 1.20 / GLSL ES 1.00, and this "
                                            "line is also compiled for such a target"});
  }
  const StageCtx& c_;
  bool modern_ = false;
  std::set<long long> seen_;
};

}  // namespace

void portability_rules(const StageCtx& c) {
  if (!c.ast || !c.ast->getTreeRoot()) return;
  Portability p(c);
  c.ast->getTreeRoot()->traverse(&p);
}

}  // namespace sk::lint
