// The rule registry: id, default level, group, one-line summary, fix hint.
#include "lint/lint.h"

namespace sk::lint {

const char* level_name(Level l) {
  return l == Level::Off ? "off" : l == Level::Error ? "error" : "warning";
}

bool parse_level(const std::string& s, Level* out) {
  if (s == "off") *out = Level::Off;
  else if (s == "warn" || s == "warning") *out = Level::Warning;
  else if (s == "error") *out = Level::Error;
  else return false;
  return true;
}

const std::vector<RuleInfo>& rules() {
  static const std::vector<RuleInfo> r = {
      // Numeric hazards (glslang AST + value ranges).
      {"acos-domain", Level::Error, "numeric", "acos/asin of a value that can leave [-1, 1]",
       "clamp the argument to [-1, 1] or call sk_safe_acos"},
      {"sqrt-domain", Level::Error, "numeric",
       "sqrt/inversesqrt/log of a value that can be negative (or zero for inversesqrt/log)",
       "guard the argument with max(x, 0.0) (sqrt) or max(x, eps) (inversesqrt, log), or call sk_safe_sqrt"},
      {"pow-domain", Level::Error, "numeric",
       "pow with a base that can be negative, or with base and exponent that can both be 0",
       "clamp the base with max(b, 0.0) and keep the exponent positive, or call sk_safe_pow"},
      {"div-by-zero", Level::Warning, "numeric",
       "division by a value that can be 0 (a dot product, a length, a difference, a roughness)",
       "divide by max(x, eps) or add a positive epsilon"},
      {"normalize-zero", Level::Warning, "numeric",
       "normalize of a vector that can vanish (a sum or difference, a cross product with a fixed axis)",
       "call sk_safe_normalize(v, fallback) or pick the axis so it cannot be parallel"},
      {"unnormalized-varying", Level::Warning, "numeric",
       "an interpolated direction used in dot/reflect/refract/faceforward without normalize",
       "normalize interpolated vectors in the fragment stage before using them as directions"},
      {"tan-pole", Level::Warning, "numeric", "tan of an angle that can reach pi/2",
       "clamp the angle below pi/2 or compute sin/cos and guard the division"},
      // Portability.
      {"deprecated-builtin", Level::Error, "portability",
       "a deprecated built-in or keyword in a core/ES 3 variant (gl_FragColor, texture2D, varying, ...)",
       "use the SK_ macros (SK_FRAG_COLOR, SK_TEXTURE2D, SK_VARYING, SK_LIGHT_SOURCE)"},
      {"es100-loop", Level::Error, "portability",
       "a GLSL ES 1.00 loop outside Appendix A.4: a while/do-while loop, or a for loop not of the form "
       "'for (int i = constant; i relop constant; i++ | i-- | i += constant | i -= constant)' with i "
       "unchanged in the body (WebGL 1 rejects it)",
       "loop over a constant range and break out early; copy the index before changing it"},
      {"es100-index", Level::Error, "portability",
       "a GLSL ES 1.00 index that is not a constant-index-expression (constants and loop indices, "
       "Appendix A.5) into a uniform in a fragment shader, a varying, an attribute, a sampler array "
       "or a temporary (WebGL 1 rejects it)",
       "index with the loop index inside the loop, and pass the element (not its index) to functions"},
      {"missing-precision", Level::Error, "portability",
       "an ES fragment shader without a default float precision",
       "add 'precision mediump float;' (or highp) before the first declaration"},
      {"legacy-integer-op", Level::Error, "portability",
       "uint, %, or bitwise operators in code that is also compiled for GLSL 1.20 / ES 1.00",
       "use mod(), floor() and float arithmetic, or guard with #if SK_GLSL_VERSION >= 130"},
      {"implicit-int-to-float", Level::Warning, "portability",
       "an int converted to float implicitly (an error in GLSL ES and GLSL 1.10)",
       "write float(i) or a float literal (1.0)"},
      {"reserved-name", Level::Warning, "portability",
       "a name that is a keyword or reserved word in another GLSL version",
       "rename it (e.g. with the sk_ prefix)"},
      {"uninitialized-local", Level::Error, "portability",
       "a local variable read before anything is written to it", "initialize it where it is declared"},
      {"unused-uniform", Level::Warning, "portability", "a uniform no stage of the program reads",
       "remove it or guard it with #if"},
      {"unused-function", Level::Warning, "portability",
       "a function of a program source that nothing calls", "remove it"},
      {"unused-varying", Level::Warning, "portability",
       "a varying that the fragment stage never reads (or does not declare)", "remove it from both stages"},
      {"compile-error", Level::Error, "portability", "glslang rejects a variant",
       "fix the error (shadekit validate shows every message)"},
      // Package hygiene.
      {"missing-include-guard", Level::Warning, "hygiene", "an included module without an include guard",
       "wrap the module in #ifndef SK_NAME_GLSL / #define SK_NAME_GLSL / #endif"},
      {"missing-prefix", Level::Warning, "hygiene",
       "a public name in glsl/shadekit/ without the sk_ (functions, globals) or SK_ (macros) prefix",
       "prefix it: sk_name for functions and globals, SK_NAME for macros"},
      {"macro-redefined", Level::Warning, "hygiene", "a macro defined differently by two modules",
       "define it in one module and include that one"},
      // The lint itself.
      {"bad-suppression", Level::Error, "lint",
       "a shadekit-lint suppression without a reason or with an unknown rule",
       "write // shadekit-lint: ignore RULE REASON"},
      {"unused-suppression", Level::Warning, "lint", "a suppression that suppresses nothing",
       "remove it"},
  };
  return r;
}

const RuleInfo* find_rule(const std::string& id) {
  for (const auto& r : rules())
    if (id == r.id) return &r;
  return nullptr;
}

}  // namespace sk::lint
