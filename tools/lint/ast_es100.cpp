// GLSL ES 1.00 Appendix A on glslang's AST: the for-loop form every implementation must
// accept (A.4, rule es100-loop) and where an index must be a constant-index-expression (A.5,
// rule es100-index). glslang (default limits) and Mesa accept more; WebGL 1 (ANGLE) rejects
// anything outside these minimums, so a 100es variant that passes glslang fails in browsers.
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <map>
#include <vector>

#include "lint/internal.h"

namespace sk::lint {

using namespace glslang;

namespace {

bool is_assignment(TOperator op) {
  switch (op) {
    case EOpAssign: case EOpAddAssign: case EOpSubAssign: case EOpMulAssign: case EOpDivAssign:
    case EOpModAssign: case EOpAndAssign: case EOpInclusiveOrAssign: case EOpExclusiveOrAssign:
    case EOpLeftShiftAssign: case EOpRightShiftAssign: case EOpVectorTimesScalarAssign:
    case EOpVectorTimesMatrixAssign: case EOpMatrixTimesScalarAssign: case EOpMatrixTimesMatrixAssign:
      return true;
    default: return false;
  }
}

bool is_step(TOperator op) {
  return op == EOpPreIncrement || op == EOpPostIncrement || op == EOpPreDecrement || op == EOpPostDecrement;
}

bool is_relational(TOperator op) {
  switch (op) {
    case EOpLessThan: case EOpGreaterThan: case EOpLessThanEqual: case EOpGreaterThanEqual:
    case EOpEqual: case EOpNotEqual:
      return true;
    default: return false;
  }
}

// glslang folds constant expressions (literals, const variables with constant initializers,
// operators and built-ins on them) into constant unions or const-qualified nodes.
bool is_const(TIntermTyped* t) {
  return t && (t->getAsConstantUnion() || t->getType().getQualifier().storage == EvqConst);
}

// The variable an l-value or an indexing chain starts from (a.b[i].c -> a).
TIntermSymbol* root_symbol(TIntermTyped* t) {
  while (auto* b = t->getAsBinaryNode()) t = b->getLeft();
  return t->getAsSymbolNode();
}

std::string name_of(TIntermSymbol* s) { return s->getName().c_str(); }

// What a symbol is, for messages.
std::string describe(TIntermSymbol* s) {
  switch (s->getQualifier().storage) {
    case EvqIn: case EvqConstReadOnly: case EvqOut: case EvqInOut: return "a function parameter";
    case EvqUniform: return "a uniform";
    case EvqVaryingIn: case EvqVaryingOut: return "an attribute or varying";
    default: return "a variable that is not a loop index";
  }
}

// Finds the first write to one symbol (assignment, ++/--, out/inout argument).
class WriteFinder : public TIntermTraverser {
 public:
  explicit WriteFinder(long long id) : id_(id) {}
  TIntermTyped* hit = nullptr;  // the written l-value
  bool visitBinary(TVisit, TIntermBinary* n) override {
    if (is_assignment(n->getOp())) note(n->getLeft());
    return true;
  }
  bool visitUnary(TVisit, TIntermUnary* n) override {
    if (is_step(n->getOp())) note(n->getOperand());
    return true;
  }
  bool visitAggregate(TVisit, TIntermAggregate* n) override {
    // Appendix A.4: nor may the index be an out or inout argument.
    const TQualifierList& q = n->getQualifierList();
    const TIntermSequence& args = n->getSequence();
    for (std::size_t i = 0; i < q.size() && i < args.size(); ++i)
      if ((q[i] == EvqOut || q[i] == EvqInOut) && args[i]->getAsTyped()) note(args[i]->getAsTyped());
    return true;
  }

 private:
  void note(TIntermTyped* target) {
    if (auto* s = root_symbol(target); s && s->getId() == id_ && !hit) hit = target;
  }
  long long id_;
};

class Es100 : public TIntermTraverser {
 public:
  explicit Es100(const StageCtx& c)
      : TIntermTraverser(true, false, true), c_(c), vertex_(c.v->stage == Stage::Vertex) {}

  bool visitAggregate(TVisit visit, TIntermAggregate* n) override {
    // glslang builds `for (init; cond; expr) body` as a sequence [init, loop], or [loop]
    // without an init: remember the init for the loop's own visit.
    if (visit == EvPreVisit && n->getOp() == EOpSequence && !n->getSequence().empty())
      if (auto* loop = n->getSequence().back()->getAsLoopNode())
        init_[loop] = n->getSequence().size() == 2 ? n->getSequence()[0] : nullptr;
    return true;
  }

  bool visitLoop(TVisit visit, TIntermLoop* n) override {
    if (visit == EvPostVisit) {
      indices_.pop_back();
      return true;
    }
    // The index counts as a loop index in the body even when the header is flagged: one
    // finding (es100-loop) for one faulty loop, not one more per use of its index.
    indices_.push_back(check_loop(n));
    return true;
  }

  bool visitBinary(TVisit visit, TIntermBinary* n) override {
    if (visit != EvPreVisit || n->getOp() != EOpIndexIndirect) return true;
    TIntermTyped* base = n->getLeft();
    TIntermSymbol* root = root_symbol(base);
    // Appendix A.5: only a vertex shader's uniforms (samplers excluded) may be indexed by any
    // integer expression; uniforms in a fragment shader, attributes, varyings, samplers and
    // temporaries need a constant-index-expression.
    bool uniform = root && root->getQualifier().storage == EvqUniform;
    if (vertex_ && uniform && !base->getType().containsSampler()) return true;
    TIntermTyped* bad = non_index_part(n->getRight());
    if (!bad) return true;
    std::string what = "a variable";
    if (uniform) what = base->getType().containsSampler() ? "an array of samplers" : "a uniform in a fragment shader";
    else if (!root) what = "a temporary value";
    else if (root->getQualifier().storage == EvqVaryingIn) what = vertex_ ? "an attribute" : "a varying";
    else if (root->getQualifier().storage == EvqVaryingOut) what = "a varying";
    std::string why;
    if (auto* s = bad->getAsSymbolNode()) why = "'" + name_of(s) + "' is " + describe(s);
    else if (auto* a = bad->getAsAggregate(); a && a->getOp() == EOpFunctionCall) {
      std::string fn = a->getName().c_str();
      why = "it calls the function '" + fn.substr(0, fn.find('(')) + "'";
    }
    else why = "it is not built from constants and loop indices";
    std::string arr = root ? "'" + name_of(root) + "'" : "the value";
    c_.report("es100-index", bad->getLoc(),
              "index into " + arr + " (" + what + ") is not a constant-index-expression: " + why +
                  " (GLSL ES 1.00 Appendix A.5; WebGL 1 rejects it)");
    return true;
  }

 private:
  // The part of an index expression that keeps it from being a constant-index-expression
  // (Appendix A.5: constant expressions, loop indices, and expressions of both), or null.
  TIntermTyped* non_index_part(TIntermTyped* t) const {
    if (is_const(t)) return nullptr;
    if (auto* s = t->getAsSymbolNode()) {
      for (long long id : indices_)
        if (id == s->getId()) return nullptr;
      return s;
    }
    if (auto* b = t->getAsBinaryNode()) {
      if (is_assignment(b->getOp())) return t;
      if (auto* l = non_index_part(b->getLeft())) return l;
      return non_index_part(b->getRight());
    }
    if (auto* u = t->getAsUnaryNode()) return is_step(u->getOp()) ? t : non_index_part(u->getOperand());
    if (auto* sel = t->getAsSelectionNode()) {
      for (TIntermNode* part : {static_cast<TIntermNode*>(sel->getCondition()), sel->getTrueBlock(), sel->getFalseBlock()})
        if (auto* p = part ? part->getAsTyped() : nullptr)
          if (auto* bad = non_index_part(p)) return bad;
      return nullptr;
    }
    if (auto* a = t->getAsAggregate()) {
      // Constructors and built-ins of constant-index-expressions stay one; a user function
      // call is no constant expression.
      if (a->getOp() == EOpFunctionCall || a->getOp() == EOpNull) return t;
      for (TIntermNode* arg : a->getSequence())
        if (auto* p = arg->getAsTyped())
          if (auto* bad = non_index_part(p)) return bad;
      return nullptr;
    }
    return t;
  }

  void loop_error(const TSourceLoc& loc, const std::string& msg) const {
    c_.report("es100-loop", loc, msg + " (GLSL ES 1.00 Appendix A.4; WebGL 1 rejects it)");
  }

  // The keyword at a loop's location (glslang puts it there): "for", "while", "do" or "".
  std::string keyword(const TSourceLoc& loc) const {
    const ActiveLine* l = c_.physical(loc.line);
    if (!l || loc.column < 1) return "";
    std::string t = l->text.substr(static_cast<std::size_t>(loc.column - 1));
    for (const char* k : {"for", "while", "do"})
      if (t.rfind(k, 0) == 0) return k;
    return "";
  }

  // Checks the loop against A.4's form
  //   for (int|float i = constant-expression; i relop constant-expression;
  //        i++ | i-- | ++i | --i | i += constant-expression | i -= constant-expression)
  // with i not written in the body; returns the index's symbol id (or -1).
  long long check_loop(TIntermLoop* n) {
    if (!n->testFirst()) {
      loop_error(n->getLoc(), "a do-while loop: GLSL ES 1.00 only requires for loops");
      return -1;
    }
    TIntermNode* init = nullptr;
    if (auto it = init_.find(n); it != init_.end()) init = it->second;
    // glslang places a loop at its keyword; where that text is not at hand (a macro), a for
    // loop is told by its init or expression.
    std::string kw = keyword(n->getLoc());
    if (kw == "while" || (kw.empty() && !init && !n->getTerminal())) {
      loop_error(n->getLoc(), "a while loop: GLSL ES 1.00 only requires for loops");
      return -1;
    }
    // Init: one declaration (glslang: a sequence holding one assignment) of an int or float.
    TIntermSymbol* index = nullptr;
    TIntermAggregate* decl = init ? init->getAsAggregate() : nullptr;
    TIntermBinary* assign = decl && decl->getSequence().size() == 1 ? decl->getSequence()[0]->getAsBinaryNode() : nullptr;
    if (assign && assign->getOp() == EOpAssign && assign->getLeft()->getAsSymbolNode()) {
      index = assign->getLeft()->getAsSymbolNode();
      const TType& ty = index->getType();
      if (!ty.isScalar() || (ty.getBasicType() != EbtInt && ty.getBasicType() != EbtFloat)) {
        loop_error(index->getLoc(), "loop index '" + name_of(index) + "' is not an int or float");
      } else if (!is_const(assign->getRight())) {
        loop_error(assign->getRight()->getLoc(),
                   "loop index '" + name_of(index) + "' does not start at a constant expression");
      }
    } else {
      TIntermTyped* at = init ? init->getAsTyped() : nullptr;
      loop_error(at ? at->getLoc() : n->getLoc(), "the for-init is not one loop-index declaration 'int i = constant'");
    }
    // Condition: index relop constant-expression.
    TIntermBinary* test = n->getTest() ? n->getTest()->getAsBinaryNode() : nullptr;
    TIntermSymbol* lhs = test ? test->getLeft()->getAsSymbolNode() : nullptr;
    if (!index && lhs) index = lhs;  // keep checking the body against the likely index
    if (!test || !is_relational(test->getOp()) || !lhs || !index || lhs->getId() != index->getId()) {
      loop_error(n->getTest() ? n->getTest()->getLoc() : n->getLoc(),
                 "the loop condition is not 'index relop constant-expression'");
    } else if (!is_const(test->getRight())) {
      TIntermSymbol* s = root_symbol(test->getRight());
      loop_error(test->getRight()->getLoc(),
                 "the loop bound " + (s ? "'" + name_of(s) + "' " : std::string()) + "is not a constant expression");
    }
    if (!index) return -1;
    // Expression: a step of the index by one or by a constant.
    TIntermTyped* term = n->getTerminal();
    bool step_ok = false;
    if (auto* u = term ? term->getAsUnaryNode() : nullptr)
      step_ok = is_step(u->getOp()) && u->getOperand()->getAsSymbolNode() &&
                u->getOperand()->getAsSymbolNode()->getId() == index->getId();
    if (auto* b = term ? term->getAsBinaryNode() : nullptr)
      step_ok = (b->getOp() == EOpAddAssign || b->getOp() == EOpSubAssign) && b->getLeft()->getAsSymbolNode() &&
                b->getLeft()->getAsSymbolNode()->getId() == index->getId() && is_const(b->getRight());
    if (!step_ok)
      loop_error(term ? term->getLoc() : n->getLoc(),
                 "the loop expression is not '" + name_of(index) + "++', '" + name_of(index) + "--', '" +
                     name_of(index) + " += constant' or '" + name_of(index) + " -= constant'");
    // Body: the index is not written.
    if (n->getBody()) {
      WriteFinder w(index->getId());
      n->getBody()->traverse(&w);
      if (w.hit)
        loop_error(w.hit->getLoc(), "loop index '" + name_of(index) + "' is written in the loop body");
    }
    return index->getId();
  }

  const StageCtx& c_;
  bool vertex_;
  std::map<const TIntermLoop*, TIntermNode*> init_;
  std::vector<long long> indices_;  // loop indices in scope, innermost last (-1: none)
};

}  // namespace

void es100_rules(const StageCtx& c) {
  if (!c.ast || !c.ast->getTreeRoot() || !c.v->target.es || c.v->target.version != 100) return;
  Es100 e(c);
  c.ast->getTreeRoot()->traverse(&e);
}

}  // namespace sk::lint
