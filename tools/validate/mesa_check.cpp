#include "validate/mesa_check.h"

#include <fmt/format.h>

#include "gl/context.h"
#include "gl/program.h"
#include "validate/compiler_log.h"

namespace sk {

MesaValidator::MesaValidator() = default;
MesaValidator::~MesaValidator() = default;

namespace {

// Which context validates a target: 0 compatibility 4.5, 1 core 4.5, 2 GLES 3.2 (EGL).
int slot_of(const Target& t) {
  if (t.es) return 2;
  return t.legacy_builtins() ? 0 : 1;
}

// llvmpipe in Mesa 22.3 stops at GL 4.5 / GLSL 4.50.
constexpr int kMesaMaxDesktopGlsl = 450;

}  // namespace

gl::Context* MesaValidator::context_for(const Target& t, std::string* why) {
  int s = slot_of(t);
  Slot& slot = slots_[s];
  if (!slot.tried) {
    slot.tried = true;
    gl::ContextRequest rq;
    if (s == 2) {
      // OSMesa has no ES contexts; Mesa's EGL surfaceless platform does.
      rq.backend = gl::Backend::EGL;
      rq.profile = gl::Profile::ES;
      rq.major = 3;
      rq.minor = 2;
    } else {
      rq.backend = gl::Backend::OSMesa;
      rq.profile = s == 0 ? gl::Profile::Compatibility : gl::Profile::Core;
    }
    slot.ctx = gl::create_context(rq, &slot.error);
    if (!slot.ctx && s == 2) {
      // Some drivers give 3.0 but not 3.2.
      rq.minor = 0;
      std::string e2;
      slot.ctx = gl::create_context(rq, &e2);
    }
  }
  if (!slot.ctx) {
    *why = "no " + std::string(s == 2 ? "GLES" : "GL") + " context: " + slot.error;
    return nullptr;
  }
  if (!slot.ctx->make_current()) {
    *why = "cannot make the Mesa context current";
    return nullptr;
  }
  return slot.ctx.get();
}

MesaOutcome MesaValidator::validate(const Target& t, const std::vector<StageText>& stages) {
  MesaOutcome out;
  if (!t.es && t.version > kMesaMaxDesktopGlsl) {
    out.note = fmt::format("Mesa here supports GLSL up to {}", kMesaMaxDesktopGlsl);
    return out;
  }
  gl::Context* ctx = context_for(t, &out.note);
  if (!ctx) return out;
  renderer_ = ctx->renderer();
  std::vector<gl::ShaderStageSource> src;
  for (const auto& st : stages)
    src.push_back({static_cast<GLenum>(st.stage == Stage::Vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER),
                   *st.text});
  // A lone stage is compiled only: a program of one stage does not link in ES.
  gl::BuildResult r;
  if (stages.size() == 1) {
    const auto& g = ctx->gl();
    GLuint sh = g.CreateShader(src[0].type);
    const char* text = src[0].text.c_str();
    g.ShaderSource(sh, 1, &text, nullptr);
    g.CompileShader(sh);
    GLint ok = 0, len = 0;
    g.GetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    g.GetShaderiv(sh, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(len > 0 ? len : 0), '\0');
    if (len > 0) g.GetShaderInfoLog(sh, len, nullptr, log.data());
    g.DeleteShader(sh);
    r.ok = ok == GL_TRUE;
    r.compile_logs.push_back(log.c_str());
    if (!r.ok) r.failed_stage = 0;
  } else {
    r = gl::build_program(ctx->gl(), src, false);
  }
  for (std::size_t i = 0; i < stages.size() && i < r.compile_logs.size(); ++i) {
    auto d = parse_mesa_log(r.compile_logs[i], stages[i].map, stages[i].label);
    out.diags.insert(out.diags.end(), d.begin(), d.end());
  }
  if (!r.link_log.empty()) {
    auto d = parse_mesa_log(r.link_log, nullptr, stages.back().label);
    for (auto& x : d) x.message = "link: " + x.message;
    out.diags.insert(out.diags.end(), d.begin(), d.end());
  }
  out.status = r.ok ? Check::Pass : Check::Fail;
  if (!r.ok && !has_errors(out.diags))
    out.diags.push_back({stages.back().label, 0, 0, Severity::Error,
                         fmt::format("Mesa rejects the program ({})", r.failure()), "mesa"});
  // Warnings and notes from a successful build stay; bare notes of a failed one become errors.
  if (!r.ok)
    for (auto& d : out.diags)
      if (d.severity == Severity::Note) d.severity = Severity::Error;
  return out;
}

}  // namespace sk
