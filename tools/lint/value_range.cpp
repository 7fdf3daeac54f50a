// Value ranges of glslang AST expressions (see value_range.h).
#include "lint/value_range.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace sk::lint {

using namespace glslang;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTiny = 1e-300;

double mulv(double a, double b) {
  double r = a * b;
  return std::isnan(r) ? 0.0 : r;
}

Range mul(const Range& a, const Range& b) {
  double p[] = {mulv(a.lo, b.lo), mulv(a.lo, b.hi), mulv(a.hi, b.lo), mulv(a.hi, b.hi)};
  Range r;
  r.lo = *std::min_element(p, p + 4);
  r.hi = *std::max_element(p, p + 4);
  r.zero = a.zero || b.zero;
  // Nonzero times nonzero is nonzero (underflow is not what this lint is about).
  if ((a.lo > 0 || a.hi < 0) && (b.lo > 0 || b.hi < 0)) {
    if (r.lo == 0 && r.hi > 0) r.lo = kTiny;
    if (r.hi == 0 && r.lo < 0) r.hi = -kTiny;
    r.zero = false;
  }
  r.neg = (a.neg || b.neg) && r.lo < 0;
  r.interp = a.interp || b.interp;
  r.why = a.why.empty() ? b.why : a.why;
  return r;
}

bool same_symbol(TIntermTyped* a, TIntermTyped* b) {
  auto* x = a->getAsSymbolNode();
  auto* y = b->getAsSymbolNode();
  return x && y && x->getId() == y->getId();
}

Range bounded(double lo, double hi, bool zero, bool neg, const char* why) {
  Range r;
  r.lo = lo;
  r.hi = hi;
  r.zero = zero;
  r.neg = neg;
  r.why = why;
  return r;
}

}  // namespace

long long RangeEval::abs_component_of(TIntermTyped* n) const {
  if (auto* u = n->getAsUnaryNode(); u && u->getOp() == EOpAbs) {
    TIntermTyped* t = u->getOperand();
    if (auto* b = t->getAsBinaryNode(); b && (b->getOp() == EOpVectorSwizzle || b->getOp() == EOpIndexDirect))
      if (auto* s = b->getLeft()->getAsSymbolNode()) return s->getId();
    return -1;
  }
  return eval(n).maxabs_of;
}

Range Range::of(double lo, double hi) {
  Range r;
  r.lo = lo;
  r.hi = hi;
  r.zero = lo <= 0 && hi >= 0;
  r.neg = lo < 0;
  return r;
}

Range hull(const Range& a, const Range& b) {
  Range r;
  r.lo = std::min(a.lo, b.lo);
  r.hi = std::max(a.hi, b.hi);
  r.zero = a.zero || b.zero;
  r.neg = a.neg || b.neg;
  r.interp = a.interp || b.interp;
  r.sum = a.sum || b.sum;
  r.fixed_cross = a.fixed_cross || b.fixed_cross;
  r.why = a.why.empty() ? b.why : a.why;
  return r;
}

bool roughness_like(const std::string& name) {
  std::string n;
  for (char c : name) n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* k : {"rough", "alpha", "sigma", "gloss", "aniso"})
    if (n.find(k) != std::string::npos) return true;
  return false;
}

Range RangeEval::eval(TIntermTyped* n) const {
  if (!n) return {};
  if (auto* c = n->getAsConstantUnion()) {
    const TConstUnionArray& a = c->getConstArray();
    if (a.size() == 0) return {};
    double lo = kInf, hi = -kInf;
    for (int i = 0; i < a.size(); ++i) {
      double v = 0;
      switch (a[i].getType()) {
        case EbtFloat: case EbtDouble: v = a[i].getDConst(); break;
        case EbtInt: v = a[i].getIConst(); break;
        case EbtUint: v = a[i].getUConst(); break;
        case EbtBool: v = a[i].getBConst() ? 1 : 0; break;
        default: return {};
      }
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    return Range::of(lo, hi);
  }
  if (n->getAsSymbolNode()) return symbol(n);
  if (n->getAsBinaryNode()) return binary(n);
  if (n->getAsUnaryNode()) return unary(n);
  if (n->getAsAggregate()) return aggregate(n);
  if (auto* s = n->getAsSelectionNode()) {  // ?:
    Range t, f;
    auto* self = const_cast<RangeEval*>(this);
    auto rt = refinements(s->getCondition(), true);
    self->refine.insert(self->refine.end(), rt.begin(), rt.end());
    if (auto* tb = s->getTrueBlock() ? s->getTrueBlock()->getAsTyped() : nullptr) t = eval(tb);
    self->refine.resize(self->refine.size() - rt.size());
    auto rf = refinements(s->getCondition(), false);
    self->refine.insert(self->refine.end(), rf.begin(), rf.end());
    if (auto* fb = s->getFalseBlock() ? s->getFalseBlock()->getAsTyped() : nullptr) f = eval(fb);
    self->refine.resize(self->refine.size() - rf.size());
    return hull(t, f);
  }
  return {};
}

Range RangeEval::symbol(TIntermTyped* n) const {
  auto* s = n->getAsSymbolNode();
  Range r;
  auto it = env.find(s->getId());
  if (it != env.end()) r = it->second;
  else {
    const TType& t = s->getType();
    auto q = t.getQualifier().storage;
    std::string name = s->getName().c_str();
    if (q == EvqVaryingIn && fragment && t.getBasicType() == EbtFloat && name.rfind("gl_", 0) != 0) {
      r.interp = true;
      r.why = "'" + name + "'";
    } else if (q == EvqUniform && t.getBasicType() == EbtFloat && roughness_like(name)) {
      r.zero = true;
      r.why = "the roughness-like uniform '" + name + "'";
    }
  }
  for (auto ri = refine.rbegin(); ri != refine.rend(); ++ri) {
    if (ri->first != s->getId()) continue;
    const Range& f = ri->second;
    r.lo = std::max(r.lo, f.lo);
    r.hi = std::min(r.hi, f.hi);
    if (!f.zero) r.zero = false;
    if (!std::isnan(f.ne)) r.ne = f.ne;
    if (f.nonzero) {
      r.nonzero = true;
      r.sum = r.fixed_cross = false;
    }
  }
  return r;
}

Range RangeEval::binary(TIntermTyped* n) const {
  auto* b = n->getAsBinaryNode();
  TIntermTyped* L = b->getLeft();
  TIntermTyped* R = b->getRight();
  switch (b->getOp()) {
    case EOpAssign: return eval(R);
    case EOpAdd: case EOpAddAssign: {
      Range x = eval(L), y = eval(R), r;
      r.lo = x.lo + y.lo;
      r.hi = x.hi + y.hi;
      if (std::isnan(r.lo)) r.lo = -kInf;
      if (std::isnan(r.hi)) r.hi = kInf;
      r.zero = (x.zero || y.zero) && r.lo <= 0 && r.hi >= 0;
      r.neg = (x.may_be_neg() || y.may_be_neg()) && r.lo < 0;
      r.sum = b->getType().isVector();
      r.why = "a sum";
      return r;
    }
    case EOpSub: case EOpSubAssign: {
      Range x = eval(L), y = eval(R), r;
      r.lo = x.lo - y.hi;
      r.hi = x.hi - y.lo;
      if (std::isnan(r.lo)) r.lo = -kInf;
      if (std::isnan(r.hi)) r.hi = kInf;
      r.zero = r.lo <= 0 && r.hi >= 0;
      // c - x with x != c (a guard such as "x == 1.0 ? ... : a / (1.0 - x)") is not 0.
      if ((x.lo == x.hi && y.ne == x.lo) || (y.lo == y.hi && x.ne == y.lo)) r.zero = false;
      r.neg = r.lo < 0;
      r.sum = b->getType().isVector();
      r.why = "a difference";
      return r;
    }
    case EOpMul: case EOpMulAssign: case EOpVectorTimesScalar: case EOpVectorTimesScalarAssign: {
      Range x = eval(L), y = eval(R);
      if (same_symbol(L, R)) {
        Range r = mul(x, y);
        r.lo = std::max(0.0, r.lo);
        r.neg = false;
        r.why = "a square";
        return r;
      }
      Range r = mul(x, y);
      if (b->getOp() != EOpVectorTimesScalar) r.interp = false;
      return r;
    }
    case EOpDiv: case EOpDivAssign: {
      Range x = eval(L), y = eval(R);
      if (auto* ls = L->getAsSymbolNode(); ls && y.maxabs_of == ls->getId() && y.lo > 0) {
        Range r = bounded(-1, 1, true, true, "");
        r.nonzero = true;  // v / max|v_i| has a component +-1
        return r;
      }
      if (y.lo > 0 || y.hi < 0) {
        Range inv = Range::of(1 / y.hi, 1 / y.lo);
        Range r = mul(x, inv);
        r.zero = x.zero;
        return r;
      }
      Range r;
      r.zero = x.zero;
      r.neg = x.neg || y.neg;
      return r;
    }
    case EOpVectorSwizzle: case EOpIndexDirect: case EOpIndexIndirect: return eval(L);
    case EOpIndexDirectStruct: {
      Range r;
      const TTypeList* st = L->getType().getStruct();
      auto* c = R->getAsConstantUnion();
      if (st && c) {
        int i = c->getConstArray()[0].getIConst();
        if (i >= 0 && i < static_cast<int>(st->size())) {
          std::string f = (*st)[static_cast<std::size_t>(i)].type->getFieldName().c_str();
          if (b->getType().getBasicType() == EbtFloat && roughness_like(f)) {
            r.zero = true;
            r.why = "the roughness-like '" + f + "'";
          }
        }
      }
      return r;
    }
    case EOpLessThan: case EOpGreaterThan: case EOpLessThanEqual: case EOpGreaterThanEqual:
    case EOpEqual: case EOpNotEqual: case EOpLogicalAnd: case EOpLogicalOr: case EOpLogicalXor:
      return Range::of(0, 1);
    default: return {};
  }
}

Range RangeEval::unary(TIntermTyped* n) const {
  auto* u = n->getAsUnaryNode();
  Range a = eval(u->getOperand());
  switch (u->getOp()) {
    case EOpNegative: {
      Range r = a;
      r.lo = -a.hi;
      r.hi = -a.lo;
      r.neg = r.lo < 0 && (a.evidence() || a.neg);
      return r;
    }
    case EOpSqrt: return bounded(std::sqrt(std::max(a.lo, 0.0)), std::sqrt(std::max(a.hi, 0.0)), a.zero, false, "a square root");
    case EOpInverseSqrt: return bounded(a.hi > 0 ? 1 / std::sqrt(a.hi) : 0.0, a.lo > 0 ? 1 / std::sqrt(a.lo) : kInf, false, false, "an inverse square root");
    case EOpLength: return a.nonzero ? bounded(kTiny, kInf, false, false, "a length")
                                     : bounded(0, kInf, true, false, "a length");
    case EOpNormalize: return bounded(-1, 1, false, false, "");
    case EOpAbs: {
      double lo = (a.lo <= 0 && a.hi >= 0) ? 0 : std::min(std::fabs(a.lo), std::fabs(a.hi));
      Range r = bounded(lo, std::max(std::fabs(a.lo), std::fabs(a.hi)), a.zero || a.neg, false, "an absolute value");
      return r;
    }
    case EOpExp: case EOpExp2: return bounded(kTiny, kInf, false, false, "an exponential");
    case EOpAcos: return bounded(0, kPi, true, false, "an acos");
    case EOpAsin: return bounded(-kPi / 2, kPi / 2, true, true, "an asin");
    case EOpAtan: return bounded(-kPi / 2 + 1e-7, kPi / 2 - 1e-7, true, true, "an atan");
    case EOpSin: case EOpCos: return bounded(-1, 1, true, true, u->getOp() == EOpSin ? "a sine" : "a cosine");
    case EOpFract: return bounded(0, 1, true, false, "a fract");
    case EOpRadians: return mul(a, Range::of(kPi / 180, kPi / 180));
    case EOpConvIntToFloat: case EOpConvUintToFloat: case EOpConvFloatToInt: case EOpConvBoolToFloat:
    case EOpConvIntToDouble: case EOpConvFloatToDouble: case EOpConvDoubleToFloat:
      return a;
    default: return {};
  }
}

Range RangeEval::aggregate(TIntermTyped* n) const {
  auto* g = n->getAsAggregate();
  auto& s = g->getSequence();
  auto arg = [&](std::size_t i) { return i < s.size() ? s[i]->getAsTyped() : nullptr; };
  switch (g->getOp()) {
    case EOpDot: {
      if (s.size() == 2 && same_symbol(arg(0), arg(1)))
        return eval(arg(0)).nonzero ? bounded(kTiny, kInf, false, false, "a squared length")
                                    : bounded(0, kInf, true, false, "a squared length");
      return bounded(-1 - 1e-6, 1 + 1e-6, true, true, "a dot product");
    }
    case EOpDistance: return bounded(0, kInf, true, false, "a distance");
    case EOpMax: case EOpMin: {
      Range x = eval(arg(0)), y = eval(arg(1)), r;
      bool mx = g->getOp() == EOpMax;
      r.lo = mx ? std::max(x.lo, y.lo) : std::min(x.lo, y.lo);
      r.hi = mx ? std::max(x.hi, y.hi) : std::min(x.hi, y.hi);
      r.zero = (x.zero || y.zero) && r.lo <= 0 && r.hi >= 0;
      r.neg = (x.neg || y.neg) && r.lo < 0;
      r.why = x.why.empty() ? y.why : x.why;
      if (mx) {
        long long a = abs_component_of(arg(0)), b = abs_component_of(arg(1));
        if (a >= 0 && a == b) r.maxabs_of = a;
      }
      return r;
    }
    case EOpClamp: {
      Range x = eval(arg(0)), a = eval(arg(1)), b = eval(arg(2)), r;
      r.lo = std::min(std::max(x.lo, a.lo), b.hi);
      r.hi = std::min(std::max(x.hi, a.hi), b.hi);
      r.zero = (x.zero || a.zero || b.zero) && r.lo <= 0 && r.hi >= 0;
      r.neg = (x.neg || a.neg) && r.lo < 0;
      r.why = x.why;
      return r;
    }
    case EOpMix: {
      Range t = eval(arg(2));
      if (t.lo >= 0 && t.hi <= 1) return hull(eval(arg(0)), eval(arg(1)));
      return {};
    }
    case EOpSmoothStep: case EOpStep: return bounded(0, 1, true, false, "a step");
    case EOpPow: {
      Range b = eval(arg(0));
      return b.lo >= 0 ? bounded(0, kInf, b.zero, false, "a power") : Range{};
    }
    case EOpCross: {
      Range r;
      r.fixed_cross = s.size() == 2 && (arg(0)->getAsConstantUnion() || arg(1)->getAsConstantUnion());
      r.why = "a cross product";
      return r;
    }
    case EOpFunctionCall: {
      std::string name = g->getName().c_str();
      if (name.rfind("sk_safe_normalize(", 0) == 0) return bounded(-1, 1, false, false, "");
      auto it = summaries.find(name);
      return it == summaries.end() ? Range{} : it->second;
    }
    default:
      if (g->getOp() >= EOpConstructGuardStart && g->getOp() <= EOpConstructGuardEnd && !s.empty()) {
        Range r = eval(arg(0));
        for (std::size_t i = 1; i < s.size(); ++i) r = hull(r, eval(arg(i)));
        if (s.size() > 1) r.interp = false;
        r.sum = false;
        return r;
      }
      return {};
  }
}

}  // namespace sk::lint
