// Refinements from conditions: what `x > c`, `!(m > 0.0)`, `dot(p, p) < eps` (with && / ||)
// tell about a symbol inside the branch they guard (see value_range.h).
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <cmath>

#include "lint/value_range.h"

namespace sk::lint {

using namespace glslang;

namespace {

bool same_symbol(TIntermTyped* a, TIntermTyped* b) {
  auto* x = a->getAsSymbolNode();
  auto* y = b->getAsSymbolNode();
  return x && y && x->getId() == y->getId();
}

}  // namespace

std::vector<std::pair<long long, Range>> RangeEval::refinements(TIntermTyped* cond, bool truth) const {
  std::vector<std::pair<long long, Range>> out;
  if (auto* u = cond ? cond->getAsUnaryNode() : nullptr; u && u->getOp() == EOpLogicalNot)
    return refinements(u->getOperand(), !truth);
  auto* b = cond ? cond->getAsBinaryNode() : nullptr;
  if (!b) return out;
  TOperator op = b->getOp();
  if ((op == EOpLogicalAnd && truth) || (op == EOpLogicalOr && !truth)) {
    out = refinements(b->getLeft(), truth);
    auto r = refinements(b->getRight(), truth);
    out.insert(out.end(), r.begin(), r.end());
    return out;
  }
  TIntermTyped* L = b->getLeft();
  TIntermTyped* R = b->getRight();
  // Normalize to "sym OP const".
  bool flip = false;
  long long vec = -1;  // dot(v, v) or length(v) compared: refines v (nonzero)
  auto self_measure = [](TIntermTyped* t) -> long long {
    if (auto* g = t->getAsAggregate(); g && g->getOp() == EOpDot && g->getSequence().size() == 2 &&
                                      same_symbol(g->getSequence()[0]->getAsTyped(), g->getSequence()[1]->getAsTyped()))
      return g->getSequence()[0]->getAsSymbolNode()->getId();
    if (auto* u = t->getAsUnaryNode(); u && u->getOp() == EOpLength && u->getOperand()->getAsSymbolNode())
      return u->getOperand()->getAsSymbolNode()->getId();
    return -1;
  };
  if (self_measure(R) >= 0 && L->getAsConstantUnion()) {
    std::swap(L, R);
    flip = true;
  }
  vec = self_measure(L);
  if (vec < 0 && !L->getAsSymbolNode() && R->getAsSymbolNode()) {
    std::swap(L, R);
    flip = true;
  }
  auto* sym = L->getAsSymbolNode();
  auto* c = R->getAsConstantUnion();
  if ((!sym && vec < 0) || !c || c->getConstArray().size() != 1) return out;
  Range k = eval(R);
  double v = k.lo;
  if (flip) {
    if (op == EOpLessThan) op = EOpGreaterThan;
    else if (op == EOpGreaterThan) op = EOpLessThan;
    else if (op == EOpLessThanEqual) op = EOpGreaterThanEqual;
    else if (op == EOpGreaterThanEqual) op = EOpLessThanEqual;
  }
  if (!truth) {
    if (op == EOpLessThan) op = EOpGreaterThanEqual;
    else if (op == EOpGreaterThan) op = EOpLessThanEqual;
    else if (op == EOpLessThanEqual) op = EOpGreaterThan;
    else if (op == EOpGreaterThanEqual) op = EOpLessThan;
    else if (op == EOpEqual) op = EOpNotEqual;
    else if (op == EOpNotEqual) op = EOpEqual;
  }
  Range r;
  r.zero = true;
  switch (op) {
    case EOpGreaterThan: r.lo = std::nextafter(v, kInf); break;
    case EOpGreaterThanEqual: r.lo = v; break;
    case EOpLessThan: r.hi = std::nextafter(v, -kInf); break;
    case EOpLessThanEqual: r.hi = v; break;
    case EOpNotEqual:
      r.ne = v;
      if (v == 0) r.zero = false;
      break;
    default: return out;
  }
  if (vec >= 0) {
    if (r.lo > 0) {
      Range nz;
      nz.zero = true;
      nz.nonzero = true;
      out.emplace_back(vec, nz);
    }
    return out;
  }
  out.emplace_back(sym->getId(), r);
  return out;
}

}  // namespace sk::lint
