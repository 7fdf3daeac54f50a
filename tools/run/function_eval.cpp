#include "run/function_eval.h"

#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "common/huge_pages.h"
#include "generate/variant.h"
#include "validate/compiler_log.h"

namespace sk {
namespace fs = std::filesystem;

namespace {

constexpr int kMaxWidth = 1024;

int jobs_needed(const FunctionSig& fn) { return (result_components(fn) + 3) / 4; }

std::string swizzle(int c) { return std::string(1, "xyzw"[c]); }

// The version-neutral fragment source that evaluates fn for pass `pass` (components
// 4*pass .. 4*pass+3 of the result).
std::string fragment_source(const EvalSpec& s, int pass) {
  const FunctionSig& fn = s.fn;
  const Target& t = s.target;
  int in_comps = fn.input_components();
  int textures = std::max(1, (in_comps + 3) / 4);
  bool fetch = t.es ? t.version >= 300 : t.version >= 130;
  std::string src = fmt::format("#include \"{}\"\n", s.module);
  // highp samplers return highp texels in ES 3 (ES 1.00 rejects the qualifier here).
  const char* prec = t.es && t.version >= 300 ? "highp " : "";
  for (int i = 0; i < textures; ++i) src += fmt::format("uniform {}sampler2D sk_in{};\n", prec, i);
  src += "uniform vec2 sk_in_size;\n";
  src += "void main() {\n";
  for (int i = 0; i < textures; ++i) {
    if (fetch) src += fmt::format("  vec4 t{} = texelFetch(sk_in{}, ivec2(gl_FragCoord.xy), 0);\n", i, i);
    else src += fmt::format("  vec4 t{} = texture2D(sk_in{}, (floor(gl_FragCoord.xy) + 0.5) / sk_in_size);\n", i, i);
  }
  // Arguments: each in-parameter from consecutive texture channels.
  int k = 0;
  std::vector<std::string> args;
  std::vector<std::pair<std::string, int>> outs;  // out params: name, components
  for (const auto& p : fn.params) {
    std::string var = "a_" + p.name;
    if (p.out) {
      src += fmt::format("  {} {};\n", p.type.glsl(), var);
      outs.emplace_back(var, p.type.components);
      args.push_back(var);
      continue;
    }
    std::vector<std::string> comps;
    for (int c = 0; c < p.type.components; ++c, ++k) {
      std::string ch = fmt::format("t{}.{}", k / 4, swizzle(k % 4));
      if (p.type.base == 'i') ch = "int(" + ch + ")";
      else if (p.type.base == 'u') ch = "uint(" + ch + ")";
      else if (p.type.base == 'b') ch = "(" + ch + " != 0.0)";
      comps.push_back(ch);
    }
    std::string joined;
    for (const auto& c : comps) joined += (joined.empty() ? "" : ", ") + c;
    src += fmt::format("  {} {} = {}({});\n", p.type.glsl(), var, p.type.glsl(), joined);
    args.push_back(var);
  }
  std::string call = fn.name + "(";
  for (std::size_t i = 0; i < args.size(); ++i) call += (i ? ", " : "") + args[i];
  call += ")";
  // All result components as floats, then the pass's four of them.
  std::vector<std::string> rc;
  if (fn.void_result) {
    src += "  " + call + ";\n";
  } else {
    src += fmt::format("  {} r = {};\n", fn.result.glsl(), call);
    for (int c = 0; c < fn.result.components; ++c)
      rc.push_back(fn.result.components == 1 ? "float(r)" : fmt::format("float(r.{})", swizzle(c)));
  }
  for (const auto& [name, n] : outs)
    for (int c = 0; c < n; ++c) rc.push_back(n == 1 ? "float(" + name + ")" : fmt::format("float({}.{})", name, swizzle(c)));
  std::string v[4] = {"0.0", "0.0", "0.0", "0.0"};
  for (int c = 0; c < 4; ++c)
    if (pass * 4 + c < static_cast<int>(rc.size())) v[c] = rc[static_cast<std::size_t>(pass * 4 + c)];
  src += fmt::format("  SK_FRAG_COLOR = vec4({}, {}, {}, {});\n}}\n", v[0], v[1], v[2], v[3]);
  return src;
}

const char* kVertexSource =
    "void main() { gl_Position = vec4(SK_VERTEX.xy, 0.0, 1.0); }\n";

bool generate(const EvalSpec& s, Stage stage, const std::string& text, std::string* out,
              std::vector<Diagnostic>* diags, std::shared_ptr<const LineMap>* map = nullptr) {
  SourceFile f;
  f.path = fs::current_path() / fmt::format("<eval {}>.{}", s.fn.name, stage_extension(stage));
  f.display = fmt::format("<test shader for {} on {}>", s.fn.name, s.target.name());
  f.text = text;
  VariantRequest rq;
  rq.stage = stage;
  rq.target = s.target;
  rq.include_dirs = s.include_dirs;
  rq.defines = s.defines;
  rq.source_text = &f;
  Variant v = generate_variant(rq);
  diags->insert(diags->end(), v.diags.begin(), v.diags.end());
  if (!v.ok()) return false;
  *out = v.text_plain;
  if (map) *map = std::make_shared<const LineMap>(std::move(v.map));
  return true;
}

// A driver's compile log read back to module:line through the fragment's line map: the
// message as it came, then one "file:line: error: ..." line per located message (ANGLE writes
// glslang's "ERROR: 0:12: ..." form, Mesa "0:12(5): error: ..."), in the module's terms.
std::string explain(const GpuJob& j, const std::string& module) {
  if (!j.fragment_map || j.error.find("compile failed") == std::string::npos) return j.error;
  std::string log = j.error;  // the GL runner writes "compile failed: <log>" on one line
  for (std::size_t at = 0; (at = log.find("failed: ", at)) != std::string::npos;) log[at + 7] = '\n';
  std::vector<Diagnostic> ds = parse_glslang_log(log, j.fragment_map.get(), module);
  auto mesa = parse_mesa_log(log, j.fragment_map.get(), module);
  ds.insert(ds.end(), mesa.begin(), mesa.end());
  std::string out = j.error;
  for (const auto& d : ds)
    if (d.line > 0 && d.file.find("<shadekit prelude") == std::string::npos) out += "\n    " + format_gcc(d);
  return out;
}

}  // namespace

int result_components(const FunctionSig& fn) {
  int n = fn.void_result ? 0 : fn.result.components;
  for (const auto& p : fn.params)
    if (p.out) n += p.type.components;
  return n;
}

gl::ContextRequest context_for(const Target& t, gl::Backend backend, int device) {
  gl::ContextRequest rq;
  rq.backend = backend;
  rq.device = device;
  // The lowest version that has the target's GLSL and what the runner needs besides:
  // RGBA32F textures and render targets (GL 3.0, ES 3.0). A driver may give more, never less.
  if (backend == gl::Backend::Browser) {  // WebGL 1 runs 1.00 ES, WebGL 2 runs 3.00 ES
    rq.profile = t.es ? gl::Profile::ES : t.legacy_builtins() ? gl::Profile::Compatibility : gl::Profile::Core;
    rq.major = t.es ? (t.version >= 300 ? 2 : 1) : t.version / 100;
    rq.minor = t.es ? 0 : t.version % 100 / 10;
    if (t.es && t.version > 300) rq.major = 0;  // 3.10 ES and later: no WebGL has them
    return rq;
  }
  if (t.es) {
    rq.backend = gl::Backend::EGL;
    rq.profile = gl::Profile::ES;
    rq.major = 3;                                               // 1.00 and 3.00 -> ES 3.0
    rq.minor = t.version >= 300 ? (t.version - 300) / 10 : 0;   // 3.x0 -> ES 3.x
    return rq;
  }
  rq.profile = t.legacy_builtins() ? gl::Profile::Compatibility : gl::Profile::Core;
  if (t.version >= 330) {        // 3.30 -> 3.3, 4.x0 -> 4.x
    rq.major = t.version / 100;
    rq.minor = t.version % 100 / 10;
  } else {                       // 1.20 -> 3.0 (GLSL 1.20 needs 2.1), 1.40 -> 3.1, 1.50 -> 3.2
    rq.major = 3;
    rq.minor = std::max(0, (t.version - 130) / 10);
  }
  return rq;
}

bool make_eval_jobs(const EvalSpec& s, std::vector<GpuJob>* jobs, std::vector<Diagnostic>* diags) {
  if (!s.fn.supported) {
    diags->push_back({s.module, 0, 0, Severity::Error,
                      fmt::format("{}: only float, int, uint, bool and vectors of them can be "
                                  "evaluated", s.fn.name), "eval"});
    return false;
  }
  const int comps = s.fn.input_components();
  const int textures = std::max(1, (comps + 3) / 4);
  const int w = std::min(std::max(s.cases, 1), kMaxWidth);
  const int h = std::max(1, (s.cases + w - 1) / w);
  std::vector<std::vector<float>> tex(static_cast<std::size_t>(textures));
  for (auto& t : tex) assign_huge(t, static_cast<std::size_t>(w) * h * 4, 0.0f);
  for (int c = 0; c < s.cases; ++c)
    for (int k = 0; k < comps; ++k)
      tex[static_cast<std::size_t>(k / 4)][static_cast<std::size_t>(c) * 4 + static_cast<std::size_t>(k % 4)] =
          s.inputs[static_cast<std::size_t>(c) * comps + k];
  std::string vert;
  if (!generate(s, Stage::Vertex, kVertexSource, &vert, diags)) return false;
  for (int pass = 0; pass < jobs_needed(s.fn); ++pass) {
    GpuJob j;
    j.name = fmt::format("{} on {}", s.fn.name, s.target.name());
    j.vertex = vert;
    if (!generate(s, Stage::Fragment, fragment_source(s, pass), &j.fragment, diags, &j.fragment_map)) return false;
    j.width = w;
    j.height = h;
    // The last pass takes the textures; earlier ones copy them.
    if (pass + 1 == jobs_needed(s.fn)) j.inputs = std::move(tex);
    else j.inputs = tex;
    jobs->push_back(std::move(j));
  }
  return true;
}

bool collect_eval_results(const EvalSpec& s, const std::vector<GpuJob>& jobs, std::size_t first,
                          std::vector<float>* out, std::string* error) {
  const int rc = result_components(s.fn);
  assign_huge(*out, static_cast<std::size_t>(s.cases) * rc, 0.0f);
  for (int pass = 0; pass < jobs_needed(s.fn); ++pass) {
    const GpuJob& j = jobs[first + static_cast<std::size_t>(pass)];
    if (!j.ok) {
      *error = explain(j, s.module);
      return false;
    }
    for (int c = 0; c < s.cases; ++c)
      for (int k = 0; k < 4 && pass * 4 + k < rc; ++k)
        (*out)[static_cast<std::size_t>(c) * rc + pass * 4 + k] = j.output[static_cast<std::size_t>(c) * 4 + k];
  }
  return true;
}

}  // namespace sk
