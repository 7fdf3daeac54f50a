// A small value-range abstraction over glslang AST nodes: an interval (over all components)
// plus evidence flags, so that rules fire on known hazards (a dot product can be 0 or
// negative and rounds past +-1; a difference can be 0 or negative) and not on every unknown.
#pragma once
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace glslang {
class TIntermTyped;
}

namespace sk::lint {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Range {
  double lo = -kInf, hi = kInf;
  bool zero = false;    // evidence that 0 is reachable (dot, length, difference, a 0 bound)
  bool neg = false;     // evidence that negative values are reachable (dot, difference)
  bool interp = false;  // an interpolated fragment input, not normalized since
  bool sum = false;     // a vector sum or difference (normalize can get a zero vector)
  bool fixed_cross = false;  // cross product with a constant axis
  bool nonzero = false;      // a vector known not to be the zero vector (guarded)
  long long maxabs_of = -1;  // max(|v.x|, |v.y|, ...) of the symbol with this id
  double ne = std::numeric_limits<double>::quiet_NaN();  // a value it is known not to equal
  std::string why;      // "a dot product", "'v_normal'": for messages

  static Range of(double lo, double hi);  // constant-like: flags from the interval
  bool evidence() const { return lo > -kInf || hi < kInf || zero || neg || interp; }
  bool may_be_neg() const { return neg && lo < 0; }
  bool may_be_zero() const { return zero && lo <= 0 && hi >= 0; }
  bool may_leave_unit() const { return (lo < -1 || hi > 1) && evidence(); }
};

Range hull(const Range& a, const Range& b);

// Evaluates ranges with an environment of local variables (last value written, joined in
// branches) and refinements from enclosing conditions (len2 > 1e-30 ? ... : ...).
class RangeEval {
 public:
  bool fragment = false;
  std::map<long long, Range> env;
  std::vector<std::pair<long long, Range>> refine;  // innermost last
  std::map<std::string, Range> summaries;           // user function (mangled) -> result

  Range eval(glslang::TIntermTyped* n) const;
  // Refinements that hold when cond is true (or false): pushed on `refine` by the caller.
  std::vector<std::pair<long long, Range>> refinements(glslang::TIntermTyped* cond, bool truth) const;

 private:
  long long abs_component_of(glslang::TIntermTyped* n) const;
  Range symbol(glslang::TIntermTyped* n) const;
  Range binary(glslang::TIntermTyped* n) const;
  Range unary(glslang::TIntermTyped* n) const;
  Range aggregate(glslang::TIntermTyped* n) const;
};

// Name-based: a uniform or field that looks like a roughness/shininess parameter.
bool roughness_like(const std::string& name);

}  // namespace sk::lint
