#include "albedo/shader.h"

#include <fmt/format.h>

namespace sk::albedo {

namespace {

// sin and cos of a in [0, pi/2] by their Taylor polynomials (truncation below 7e-10), not the
// built-ins: GLSL leaves sin/cos precision to the driver and a GPU's hardware sine has a fixed
// absolute error (~4e-7 on NVIDIA), a relative error of 4e-5 at a = 0.01, where the Jacobian
// sin(theta') of the sharpest lobes lives. The polynomial keeps full relative accuracy near 0.
const char* kHelpers = R"(vec2 sk_albedo_sincos(float a) {
  float a2 = a * a;
  float s = a * (1.0 - a2 * (1.0 / 6.0) * (1.0 - a2 * (1.0 / 20.0) * (1.0 - a2 * (1.0 / 42.0) *
            (1.0 - a2 * (1.0 / 72.0) * (1.0 - a2 * (1.0 / 110.0) * (1.0 - a2 * (1.0 / 156.0)))))));
  float c = 1.0 - a2 * 0.5 * (1.0 - a2 * (1.0 / 12.0) * (1.0 - a2 * (1.0 / 30.0) * (1.0 - a2 *
            (1.0 / 56.0) * (1.0 - a2 * (1.0 / 90.0) * (1.0 - a2 * (1.0 / 132.0) * (1.0 - a2 * (1.0 / 182.0)))))));
  return vec2(s, c);
}
// The angle from R to the horizon in the direction of an azimuthal node, x = sin(theta_v) cos(phi):
// atan2(cos theta_v, -x) in (0, pi), refined by one Newton step (the built-in atan's accuracy
// is the driver's).
float sk_albedo_horizon(float cv, float x) {
  float th = atan(cv, -x);
  vec2 h = sk_albedo_sincos(0.5 * th);
  float s = 2.0 * h.x * h.y;
  float c = 1.0 - 2.0 * h.x * h.x;
  return th + (cv * c + x * s) / sqrt(cv * cv + x * x);
}
)";

}  // namespace

int nodes_per_chunk(int n_t, int n_u, int n_phi) {
  int p = 1;
  while (2 * p * (1 + n_t + n_u) <= 32768 && p < n_phi) p *= 2;
  return p;
}

const char* vertex_source() { return "void main() { gl_Position = vec4(SK_VERTEX.xy, 0.0, 1.0); }\n"; }

std::string fragment_source(const ShaderSpec& s) {
  const Target& t = s.target;
  const bool fetch = t.es ? t.version >= 300 : t.version >= 130;
  const char* acc = s.double_sum ? "double" : "float";
  const int nodes_tex = s.case_textures;
  std::string src = fmt::format("#include \"{}\"\n", s.module);
  src += "#ifdef GL_ES\nprecision highp int;\n#endif\n";
  const char* prec = t.es && t.version >= 300 ? "highp " : "";
  for (int i = 0; i <= nodes_tex; ++i) src += fmt::format("uniform {}sampler2D sk_in{};\n", prec, i);
  src += "uniform vec2 sk_in_size;\n";
  for (int i = 0; i <= nodes_tex; ++i) {
    src += fmt::format("vec4 sk_albedo_fetch{}(int x, int y) {{ return ", i);
    if (fetch) src += fmt::format("texelFetch(sk_in{}, ivec2(x, y), 0); }}\n", i);
    else src += fmt::format("texture2D(sk_in{}, (vec2(float(x), float(y)) + 0.5) / sk_in_size); }}\n", i);
  }
  src += kHelpers;
  // The call, arguments by name: N, L, V, then the case's parameters.
  std::string call = s.fn->name + "(";
  std::string params;
  int k = 2;  // channel of the first parameter (0, 1: cos and sin of theta_v)
  for (std::size_t i = 0; i < s.fn->params.size(); ++i) {
    const auto& p = s.fn->params[i];
    call += i ? ", " : "";
    if (p.name == "N" || p.name == "L" || p.name == "V") {
      call += p.name;
      continue;
    }
    params += fmt::format("  float p_{} = sk_albedo_fetch{}(cx, cy).{};\n", p.name, k / 4, "xyzw"[k % 4]);
    call += "p_" + p.name;
    ++k;
  }
  call += ")";
  // One node at angle `ang` from R towards T, weight `w` (without sin(ang)).
  auto node = [&](const char* ang, const char* w) {
    std::string n;
    n += fmt::format("        vec2 h = sk_albedo_sincos(0.5 * ({}));\n", ang);
    n += "        float st = 2.0 * h.x * h.y;\n";
    n += "        vec3 L = R + 2.0 * h.x * (h.y * T - h.x * R);\n";
    n += fmt::format("        float term = {} * (({}) * st);\n", call, w);
    n += fmt::format("        row += {0}(term);\n        sum_abs += {0}(abs(term));\n        count += 1.0;\n", acc);
    return n;
  };
  const int W = s.width;
  src += "void main() {\n";
  src += "  int px = int(gl_FragCoord.x);\n  int py = int(gl_FragCoord.y);\n";
  src += fmt::format("  int id = py * {} + px;\n", W);
  src += fmt::format("  if (id >= {}) {{\n    SK_FRAG_COLOR = vec4(0.0);\n    return;\n  }}\n", s.pixels);
  src += fmt::format("  int c = id / {0};\n  int j0 = (id - c * {0}) * {1};\n", s.chunks, s.per_chunk);
  src += fmt::format("  int cy = c / {0};\n  int cx = c - cy * {0};\n", W);
  src += "  vec4 c0 = sk_albedo_fetch0(cx, cy);\n  float cv = c0.x;\n  float sv = c0.y;\n";
  src += params;
  src += "  vec3 N = vec3(0.0, 0.0, 1.0);\n  vec3 V = vec3(sv, 0.0, cv);\n  vec3 R = vec3(-sv, 0.0, cv);\n";
  src += fmt::format("  {0} sum = {0}(0.0);\n  {0} sum_abs = {0}(0.0);\n  float count = 0.0;\n", acc);
  src += fmt::format("  for (int jj = 0; jj < {}; ++jj) {{\n", s.per_chunk);
  src += fmt::format("    int j = j0 + jj;\n    if (j >= {}) break;\n", s.n_phi);
  src += fmt::format("    vec4 ph = sk_albedo_fetch{}(j, 0);\n", nodes_tex);
  src += "    vec3 T = vec3(cv * ph.x, ph.y, sv * ph.x);\n";
  src += "    float x = sv * ph.x;\n";
  src += "    float th = sk_albedo_horizon(cv, x);\n";
  // The split at pi/2 exactly where the horizon lies beyond it (x > 0: towards V).
  src += "    float a = x > 0.0 ? 1.5707963267949 : th;\n    float wa = ph.z * a;\n";
  src += fmt::format("    {0} row = {0}(0.0);\n", acc);  // a float sum in two levels: row, then pixel
  src += fmt::format("    for (int i = 0; i < {}; ++i) {{\n", s.n_t);
  src += fmt::format("      vec4 tn = sk_albedo_fetch{}(i, 1);\n", nodes_tex);
  src += "      {\n" + node("a * tn.x", "wa * tn.y") + "      }\n    }\n";
  src += "    if (x > 0.0) {\n      float b = max(th - 1.5707963267949, 0.0);\n      float wb = ph.z * b;\n";
  src += fmt::format("      for (int i = 0; i < {}; ++i) {{\n", s.n_u);
  src += fmt::format("        vec4 un = sk_albedo_fetch{}(i, 2);\n", nodes_tex);
  src += "        {\n" + node("1.5707963267949 + b * un.x", "wb * un.y") + "        }\n      }\n    }\n";
  src += "    sum += row;\n  }\n";
  if (s.double_sum) src += "  float hi = float(sum);\n  float lo = float(sum - double(hi));\n";
  else src += "  float hi = sum;\n  float lo = 0.0;\n";
  src += "  SK_FRAG_COLOR = vec4(hi, lo, float(sum_abs), count);\n}\n";
  return src;
}

}  // namespace sk::albedo
