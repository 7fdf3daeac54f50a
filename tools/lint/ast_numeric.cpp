// Numeric hazards on glslang's AST: acos/asin, sqrt/inversesqrt/log, pow, division,
// normalize, interpolated directions and tan, judged with value ranges (value_range.h).
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <cmath>

#include "lint/internal.h"
#include "lint/value_range.h"

namespace sk::lint {

using namespace glslang;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string about(const Range& r, const char* fallback) { return r.why.empty() ? fallback : r.why; }

bool ends_in_branch(TIntermNode* n) {
  if (!n) return false;
  if (auto* b = n->getAsBranchNode()) return b->getFlowOp() == EOpReturn || b->getFlowOp() == EOpKill ||
                                             b->getFlowOp() == EOpBreak || b->getFlowOp() == EOpContinue;
  if (auto* a = n->getAsAggregate(); a && a->getOp() == EOpSequence && !a->getSequence().empty())
    return ends_in_branch(a->getSequence().back());
  return false;
}

class Numeric : public TIntermTraverser {
 public:
  explicit Numeric(const StageCtx& c) : TIntermTraverser(true, false, false), c_(c) {
    ev_.fragment = c.v->stage == Stage::Fragment;
  }

  bool visitAggregate(TVisit, TIntermAggregate* n) override {
    switch (n->getOp()) {
      case EOpFunction: {
        ev_.env.clear();
        returns_ = Range();
        have_return_ = false;
        for (auto* s : n->getSequence()) s->traverse(this);
        if (have_return_) ev_.summaries[n->getName().c_str()] = returns_;
        return false;
      }
      case EOpSequence: {  // early-return guards refine the statements after them
        std::size_t pushed = 0;
        for (auto* s : n->getSequence()) {
          s->traverse(this);
          auto* sel = s->getAsSelectionNode();
          if (sel && !sel->getFalseBlock() && ends_in_branch(sel->getTrueBlock())) {
            auto r = ev_.refinements(sel->getCondition(), false);
            ev_.refine.insert(ev_.refine.end(), r.begin(), r.end());
            pushed += r.size();
          }
        }
        ev_.refine.resize(ev_.refine.size() - pushed);
        return false;
      }
      case EOpPow: {
        auto& s = n->getSequence();
        if (s.size() != 2) return true;
        Range b = ev_.eval(s[0]->getAsTyped()), e = ev_.eval(s[1]->getAsTyped());
        if (b.may_be_neg())
          c_.report_call("pow-domain", n->getLoc(), "pow", "pow base is " + about(b, "an expression") +
                                                   ", which can be negative: the result is NaN");
        else if (b.may_be_zero() && e.may_be_zero())
          c_.report_call("pow-domain", n->getLoc(), "pow", "pow base and exponent can both be 0: pow(0, 0) is undefined");
        return true;
      }
      case EOpDot: case EOpReflect: case EOpRefract: case EOpFaceForward: {
        if (!ev_.fragment) return true;
        auto& s = n->getSequence();
        bool dot = n->getOp() == EOpDot;
        if (dot && s.size() == 2) {
          auto* a = s[0]->getAsTyped();
          auto* b = s[1]->getAsTyped();
          if (a->getAsConstantUnion() || b->getAsConstantUnion()) return true;  // a weighted sum
          auto* x = a->getAsSymbolNode();
          auto* y = b->getAsSymbolNode();
          if (x && y && x->getId() == y->getId()) return true;  // a squared length
        }
        for (std::size_t i = 0; i < s.size() && i < 3; ++i) {
          auto* t = s[i]->getAsTyped();
          if (!t || !t->getType().isVector() || t->getType().getVectorSize() != 3) continue;
          Range r = ev_.eval(t);
          if (r.interp) {
            c_.report("unnormalized-varying", t->getLoc(),
                      about(r, "an interpolated vector") + " is interpolated, so no longer unit length: "
                      "normalize it before using it as a direction");
            break;
          }
        }
        return true;
      }
      default: return true;
    }
  }

  bool visitUnary(TVisit, TIntermUnary* n) override {
    TIntermTyped* a = n->getOperand();
    switch (n->getOp()) {
      case EOpAcos: case EOpAsin: {
        Range r = ev_.eval(a);
        if (r.may_leave_unit())
          c_.report_call("acos-domain", n->getLoc(), n->getOp() == EOpAcos ? "acos" : "asin",
                    std::string(n->getOp() == EOpAcos ? "acos" : "asin") + " of " + about(r, "a value") +
                        ", which can leave [-1, 1] (rounding, interpolation): the result is NaN");
        return true;
      }
      case EOpSqrt: case EOpInverseSqrt: case EOpLog: case EOpLog2: {
        Range r = ev_.eval(a);
        bool sq = n->getOp() == EOpSqrt;
        const char* f = sq ? "sqrt" : n->getOp() == EOpInverseSqrt ? "inversesqrt" : n->getOp() == EOpLog ? "log" : "log2";
        if (r.may_be_neg())
          c_.report_call("sqrt-domain", n->getLoc(), f, std::string(f) + " of " + about(r, "a value") +
                                                    ", which can be negative: the result is NaN");
        else if (!sq && r.may_be_zero())
          c_.report_call("sqrt-domain", n->getLoc(), f, std::string(f) + " of " + about(r, "a value") +
                                                    ", which can be 0: the result is infinite");
        return true;
      }
      case EOpNormalize: {
        Range r = ev_.eval(a);
        if (r.nonzero) return true;
        if (r.fixed_cross)
          c_.report_call("normalize-zero", n->getLoc(), "normalize",
                    "normalize of a cross product with a fixed axis: zero when the other vector is "
                    "parallel to the axis (degenerate tangent frame)");
        else if (r.sum)
          c_.report_call("normalize-zero", n->getLoc(), "normalize",
                    "normalize of " + about(r, "a sum") + " of vectors, which can be the zero vector "
                    "(e.g. L = -V): the result is NaN");
        return true;
      }
      case EOpTan: {
        Range r = ev_.eval(a);
        if (r.lo > -1e300 && r.hi < 1e300) {
          double k = std::ceil((r.lo - kPi / 2) / kPi);
          if (kPi / 2 + k * kPi <= r.hi)
            c_.report_call("tan-pole", n->getLoc(), "tan", "tan of " + about(r, "an angle") +
                                                   ", which can reach pi/2: the result is infinite");
        }
        return true;
      }
      default: return true;
    }
  }

  bool visitBinary(TVisit, TIntermBinary* n) override {
    TOperator op = n->getOp();
    if ((op == EOpDiv || op == EOpDivAssign) && n->getType().getBasicType() == EbtFloat) {
      Range d = ev_.eval(n->getRight());
      if (d.may_be_zero())
        c_.report("div-by-zero", n->getRight()->getLoc(),
                  "division by " + about(d, "a value") + ", which can be 0");
    }
    if (op == EOpAssign || op == EOpAddAssign || op == EOpSubAssign || op == EOpMulAssign ||
        op == EOpDivAssign || op == EOpVectorTimesScalarAssign) {
      n->getRight()->traverse(this);
      if (auto* s = n->getLeft()->getAsSymbolNode()) {
        Range v = ev_.eval(op == EOpAssign ? n->getRight() : n);
        auto it = ev_.env.find(s->getId());
        if (depth_ > 0 && it != ev_.env.end()) it->second = hull(it->second, v);
        else if (depth_ > 0) ev_.env[s->getId()] = Range();
        else ev_.env[s->getId()] = v;
      } else if (auto* root = root_symbol(n->getLeft())) {
        ev_.env[root->getId()] = Range();
      }
      return false;
    }
    return true;
  }

  bool visitSelection(TVisit, TIntermSelection* n) override {
    n->getCondition()->traverse(this);
    ++depth_;
    for (int side = 0; side < 2; ++side) {
      TIntermNode* block = side == 0 ? n->getTrueBlock() : n->getFalseBlock();
      if (!block) continue;
      auto r = ev_.refinements(n->getCondition(), side == 0);
      ev_.refine.insert(ev_.refine.end(), r.begin(), r.end());
      block->traverse(this);
      ev_.refine.resize(ev_.refine.size() - r.size());
    }
    --depth_;
    return false;
  }

  bool visitLoop(TVisit, TIntermLoop* n) override {
    ++depth_;
    if (n->getTest()) n->getTest()->traverse(this);
    if (n->getBody()) n->getBody()->traverse(this);
    if (n->getTerminal()) n->getTerminal()->traverse(this);
    --depth_;
    return false;
  }

  bool visitBranch(TVisit, TIntermBranch* n) override {
    if (n->getFlowOp() == EOpReturn && n->getExpression()) {
      Range r = ev_.eval(n->getExpression());
      returns_ = have_return_ ? hull(returns_, r) : r;
      have_return_ = true;
    }
    return true;
  }

 private:
  static TIntermSymbol* root_symbol(TIntermTyped* t) {
    while (auto* b = t->getAsBinaryNode()) t = b->getLeft();
    return t->getAsSymbolNode();
  }
  const StageCtx& c_;
  RangeEval ev_;
  Range returns_;
  bool have_return_ = false;
  int depth_ = 0;
};

}  // namespace

void numeric_rules(const StageCtx& c) {
  if (!c.ast || !c.ast->getTreeRoot()) return;
  Numeric n(c);
  c.ast->getTreeRoot()->traverse(&n);
}

}  // namespace sk::lint
