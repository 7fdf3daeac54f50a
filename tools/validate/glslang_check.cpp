#include "validate/glslang_check.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/build_info.h>
#include <spirv-tools/libspirv.hpp>

#include <algorithm>
#include <memory>

#include <fmt/format.h>

#include "validate/compiler_log.h"

namespace sk {

namespace {

struct ProcessInit {
  ProcessInit() { glslang::InitializeProcess(); }
  ~ProcessInit() { glslang::FinalizeProcess(); }
};

void ensure_init() { glslang_init(); }

EShLanguage language(Stage s) { return s == Stage::Vertex ? EShLangVertex : EShLangFragment; }

const EShMessages kMessages = static_cast<EShMessages>(EShMsgDefault | EShMsgEnhanced);

// Parses and links; shaders must outlive the program, so both are returned.
struct Built {
  std::vector<std::unique_ptr<glslang::TShader>> shaders;
  std::unique_ptr<glslang::TProgram> program;
  bool parsed = true, linked = false;
};

using Rules = GlslangRules;

// The last plain build of this thread when it parsed and linked, kept for a reflection of the
// same stages: finish_program reflects what validation has just parsed, and one parse instead
// of two halves a rebuild's glslang time (bench watch). Only while it is the thread's last
// build: glslang's thread pool allocator is then still its program's, which reflection uses.
struct LastBuild {
  Target target;
  std::vector<std::pair<Stage, std::string>> stages;
  Built built;
  bool same(const Target& t, const std::vector<StageText>& st) const {
    if (!(target == t) || stages.size() != st.size()) return false;
    for (std::size_t i = 0; i < st.size(); ++i)
      if (stages[i].first != st[i].stage || stages[i].second != *st[i].text) return false;
    return true;
  }
};
thread_local std::unique_ptr<LastBuild> last_build;

Built build(const Target& t, const std::vector<StageText>& stages, Rules rules,
            std::vector<Diagnostic>* diags) {
  const bool spirv = rules != Rules::Plain;
  ensure_init();
  last_build.reset();  // no longer this thread's last build
  Built b;
  EShMessages msgs = kMessages;
  if (spirv) msgs = static_cast<EShMessages>(msgs | EShMsgSpvRules);
  if (rules == Rules::Vulkan) msgs = static_cast<EShMessages>(msgs | EShMsgVulkanRules);
  for (const auto& st : stages) {
    auto sh = std::make_unique<glslang::TShader>(language(st.stage));
    const char* src = st.text->c_str();
    sh->setStrings(&src, 1);
    if (spirv) {
      // Only for SPIR-V: below 330 these calls make glslang fail (platform notes).
      if (rules == Rules::Vulkan) {
        sh->setEnvInput(glslang::EShSourceGlsl, language(st.stage), glslang::EShClientVulkan, 100);
        sh->setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
      } else {
        sh->setEnvInput(glslang::EShSourceGlsl, language(st.stage), glslang::EShClientOpenGL, 100);
        sh->setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
      }
      sh->setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
      sh->setAutoMapLocations(true);
      sh->setAutoMapBindings(true);
    }
    int default_version = t.es ? 100 : 110;
    bool ok = sh->parse(GetDefaultResources(), default_version, false, msgs);
    if (diags) {
      auto d = parse_glslang_log(sh->getInfoLog(), st.map, st.label);
      diags->insert(diags->end(), d.begin(), d.end());
      if (!ok && !has_errors(d))
        diags->push_back({st.label, 0, 0, Severity::Error, "glslang rejects this stage", "glslang"});
    }
    b.parsed = b.parsed && ok;
    b.shaders.push_back(std::move(sh));
  }
  if (!b.parsed) return b;
  b.program = std::make_unique<glslang::TProgram>();
  for (auto& sh : b.shaders) b.program->addShader(sh.get());
  b.linked = b.program->link(msgs);
  if (b.linked && spirv) b.linked = b.program->mapIO();
  if (diags) {
    std::string label = stages.empty() ? std::string() : stages.back().label;
    auto d = parse_glslang_log(b.program->getInfoLog(), nullptr, label);
    for (auto& x : d) x.message = "link: " + x.message;
    diags->insert(diags->end(), d.begin(), d.end());
    if (!b.linked && !has_errors(d))
      diags->push_back({label, 0, 0, Severity::Error, "link: glslang cannot link the program", "glslang"});
  }
  return b;
}

}  // namespace

void glslang_init() { static ProcessInit init; }

void glslang_prepare(const Target& t, GlslangRules rules) {
  const std::string text = t.version_line() + "\nvoid main() {}\n";
  build(t, {StageText{Stage::Vertex, &text, nullptr, "<prepare>"}}, rules, nullptr);
}

GlslangOutcome glslang_validate(const Target& t, const std::vector<StageText>& stages,
                                bool want_spirv) {
  GlslangOutcome out;
  Built b = build(t, stages, Rules::Plain, &out.diags);
  out.ok = b.parsed && b.linked;
  if (!out.ok) return out;
  if (!want_spirv || t.es || t.version < 330) {
    auto keep = std::make_unique<LastBuild>();
    keep->target = t;
    for (const auto& st : stages) keep->stages.emplace_back(st.stage, *st.text);
    keep->built = std::move(b);
    last_build = std::move(keep);
    return out;
  }
  // SPIR-V for OpenGL: a second parse under SPIR-V rules (locations mapped automatically).
  Built s = build(t, stages, Rules::OpenGL, &out.diags);
  if (!s.parsed || !s.linked) {
    out.ok = false;
    return out;
  }
  for (const auto& st : stages) {
    std::vector<std::uint32_t> words;
    glslang::SpvOptions opts;
    opts.disableOptimizer = true;
    glslang::GlslangToSpv(*s.program->getIntermediate(language(st.stage)), words, &opts);
    out.spirv.push_back(std::move(words));
  }
  return out;
}

std::vector<std::string> glslang_active_uniforms(const Target& t,
                                                 const std::vector<StageText>& stages) {
  Built b = build(t, stages, Rules::Plain, nullptr);
  std::vector<std::string> names;
  if (!b.linked || !b.program->buildReflection()) return names;
  for (int i = 0; i < b.program->getNumUniformVariables(); ++i)
    names.push_back(b.program->getUniform(i).name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace sk

namespace sk {

void with_glslang_program(const Target& t, const std::vector<StageText>& stages,
                          const std::function<void(glslang::TProgram*)>& fn) {
  if (last_build && last_build->same(t, stages)) {
    std::unique_ptr<LastBuild> kept = std::move(last_build);  // one use: reflection builds on it
    fn(kept->built.program.get());
    return;
  }
  Built b = build(t, stages, Rules::Plain, nullptr);
  fn(b.parsed && b.linked ? b.program.get() : nullptr);
}

std::string glslang_version() {
  return fmt::format("glslang {}.{}.{}{}", GLSLANG_VERSION_MAJOR, GLSLANG_VERSION_MINOR,
                     GLSLANG_VERSION_PATCH, GLSLANG_VERSION_FLAVOR);
}

bool glslang_vulkan_spirv(const Target& t, const std::vector<StageText>& stages,
                          std::vector<std::vector<std::uint32_t>>* out, std::vector<Diagnostic>* diags) {
  std::string label = stages.empty() ? std::string() : stages.back().label;
  if (!t.vulkan_spirv()) {
    diags->push_back({label, 0, 0, Severity::Error,
                      fmt::format("no Vulkan SPIR-V for target {}: it needs a desktop core target "
                                  "from 420 (bindings in the source)", t.name()),
                      "glslang"});
    return false;
  }
  std::vector<Diagnostic> d;
  Built b = build(t, stages, Rules::Vulkan, &d);
  for (auto& x : d) x.message = "Vulkan: " + x.message;
  diags->insert(diags->end(), d.begin(), d.end());
  if (!b.parsed || !b.linked) return false;
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_0);
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& pos, const char* m) {
    messages += fmt::format("{}(word {})", m, pos.index);
  });
  out->clear();
  for (const auto& st : stages) {
    std::vector<std::uint32_t> words;
    glslang::SpvOptions opts;
    opts.disableOptimizer = true;
    glslang::GlslangToSpv(*b.program->getIntermediate(language(st.stage)), words, &opts);
    messages.clear();
    if (!tools.Validate(words)) {
      diags->push_back({st.label, 0, 0, Severity::Error,
                        fmt::format("Vulkan: SPIRV-Tools rejects the {} stage for vulkan1.0: {}",
                                    stage_name(st.stage), messages),
                        "spirv-val"});
      return false;
    }
    out->push_back(std::move(words));
  }
  return true;
}

}  // namespace sk
