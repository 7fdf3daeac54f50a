#include "validate/mesa_worker.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string_view>

#include "gl/context.h"
#include "gl/program.h"

namespace sk {

namespace {

// Which context validates a target: 0 compatibility 4.5, 1 core 4.5, 2 GLES 3.2 (EGL).
int slot_of(const Target& t) {
  if (t.es) return 2;
  return t.legacy_builtins() ? 0 : 1;
}

// llvmpipe in Mesa 22.3 stops at GL 4.5 / GLSL 4.50.
constexpr int kMesaMaxDesktopGlsl = 450;

// Everything written to fd 2 while it lives goes to a temporary file instead; text() reads it.
class StderrCapture {
 public:
  StderrCapture() {
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_ = dup(2);
    if (file_ && saved_ >= 0) dup2(fileno(file_), 2);
  }
  ~StderrCapture() { restore(); }
  std::string text() {
    restore();
    std::string s;
    if (!file_) return s;
    std::rewind(file_);
    char buf[65536];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, file_)) > 0;) s.append(buf, n);
    std::fclose(file_);
    file_ = nullptr;
    return s;
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    dup2(saved_, 2);
    close(saved_);
    saved_ = -1;
  }
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

GLenum gl_stage(Stage s) { return s == Stage::Vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER; }

// A lone stage is compiled only: a program of one stage does not link in ES.
gl::BuildResult compile_one(const gl::Functions& g, const MesaStage& st) {
  gl::BuildResult r;
  GLuint sh = g.CreateShader(gl_stage(st.stage));
  const char* text = st.text.c_str();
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
  return r;
}

}  // namespace

MesaWorker::MesaWorker(bool count_nir) : count_nir_(count_nir) {
  // Mesa reads ST_DEBUG once, when the process makes its first context.
  if (count_nir_) setenv("ST_DEBUG", "nir", 1);
}

MesaWorker::~MesaWorker() = default;

gl::Context* MesaWorker::context_for(const Target& t, std::string* why) {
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

void MesaWorker::prepare(const Target& t) {
  std::string why;
  if (t.es || t.version <= kMesaMaxDesktopGlsl) context_for(t, &why);  // a failure shows on compile
}

MesaRaw MesaWorker::compile(const Target& t, const std::vector<MesaStage>& stages) {
  MesaRaw out;
  out.nir_instructions.assign(stages.size(), -1);
  if (!t.es && t.version > kMesaMaxDesktopGlsl) {
    out.note = fmt::format("Mesa here supports GLSL up to {}", kMesaMaxDesktopGlsl);
    return out;
  }
  gl::Context* ctx = context_for(t, &out.note);
  if (!ctx) return out;
  out.renderer = ctx->renderer() + ", " + ctx->version();  // "llvmpipe (...), 4.5 (Core Profile) Mesa 22.3.6"
  gl::BuildResult r;
  {
    // Mesa prints the NIR to stderr only with ST_DEBUG=nir: caught only then.
    std::optional<StderrCapture> capture;
    if (count_nir_) capture.emplace();
    if (stages.size() == 1) {
      r = compile_one(ctx->gl(), stages[0]);
    } else {
      std::vector<gl::ShaderStageSource> src;
      for (const auto& st : stages) src.push_back({gl_stage(st.stage), st.text});
      r = gl::build_program(ctx->gl(), src, false);
    }
    // The NIR is printed when the program links; a lone stage or a failed build has none.
    std::string printed = capture ? capture->text() : std::string();
    if (r.ok && stages.size() > 1)
      for (const NirShaderCount& c : count_nir_instructions(printed))
        for (std::size_t i = 0; i < stages.size(); ++i)
          if (c.stage == (stages[i].stage == Stage::Vertex ? "VERTEX" : "FRAGMENT"))
            out.nir_instructions[i] = c.instructions;  // the last print of a stage wins
  }
  out.status = r.ok ? Check::Pass : Check::Fail;
  out.compile_logs = r.compile_logs;
  out.link_log = r.link_log;
  out.failure = r.failure();
  return out;
}

}  // namespace sk

namespace sk {

std::vector<NirShaderCount> count_nir_instructions(const std::string& printout) {
  std::vector<NirShaderCount> out;
  std::size_t pos = 0;
  bool in_impl = false;
  int depth = 0;
  while (pos < printout.size()) {
    std::size_t end = printout.find('\n', pos);
    if (end == std::string::npos) end = printout.size();
    std::string_view line(printout.data() + pos, end - pos);
    pos = end + 1;
    std::size_t b = line.find_first_not_of(" \t");
    if (b == std::string_view::npos) continue;
    line.remove_prefix(b);
    auto starts = [&](std::string_view p) { return line.substr(0, p.size()) == p; };
    if (starts("shader: MESA_SHADER_")) {
      out.push_back({std::string(line.substr(20)), 0});
      in_impl = false;
      continue;
    }
    if (out.empty()) continue;
    if (!in_impl) {
      if (starts("impl ") && line.back() == '{') in_impl = true, depth = 1;
      continue;
    }
    // Structure, not instructions: blocks, comments, control flow and its braces.
    if (starts("block ") || starts("/*")) continue;
    if (starts("if ") || starts("loop {") || starts("} else {")) {
      depth += starts("} else {") ? 0 : 1;
      continue;
    }
    if (line == "}") {
      if (--depth == 0) in_impl = false;
      continue;
    }
    ++out.back().instructions;
  }
  return out;
}

}  // namespace sk
