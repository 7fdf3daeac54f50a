#include "build/program_outputs.h"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "common/source_file.h"
#include "strip/strip.h"
#include "validate/glslang_check.h"
#include "validate/mesa_check.h"

namespace sk {
namespace fs = std::filesystem;

OutputOptions merged_outputs(const OutputOptions& m, const OutputOptions& c) {
  OutputOptions o;
  o.uniform_blocks = m.uniform_blocks || c.uniform_blocks;
  o.strip = m.strip || c.strip;
  o.reflection = m.reflection || c.reflection;
  o.header = m.header || c.header;
  o.vulkan = m.vulkan || c.vulkan;
  return o;
}

bool writes_spirv(const Target& t, bool spirv) { return spirv && !t.es && t.version >= 330; }

bool writes_vulkan_spirv(const Target& t, const OutputOptions& o) {
  return o.vulkan && t.vulkan_spirv() && t.uniform_blocks();
}

std::vector<PlannedOutput> target_outputs(const fs::path& out_dir, const std::string& program, const Target& t,
                                          const OutputPlan& plan) {
  std::vector<PlannedOutput> out;
  const fs::path dir = out_dir / t.name();
  for (std::size_t s = 0; s < std::size(kPlannedStages); ++s) {
    const std::string base = fmt::format("{}.{}", program, stage_extension(kPlannedStages[s]));
    out.push_back({OutputKind::Stage, dir / base, s});
    out.push_back({OutputKind::LineMap, dir / (base + ".map.json"), s});
    if (writes_spirv(t, plan.spirv)) out.push_back({OutputKind::Spirv, dir / (base + ".spv"), s});
    if (writes_vulkan_spirv(t, plan.outputs)) out.push_back({OutputKind::VulkanSpirv, dir / (base + ".vk.spv"), s});
    if (plan.depfile) out.push_back({OutputKind::StageDepfile, dir / (base + ".d"), s});
  }
  if (plan.outputs.reflection) out.push_back({OutputKind::Reflection, dir / (program + ".reflect.json")});
  return out;
}

fs::path header_output(const fs::path& out_dir, const std::string& program) {
  return out_dir / "include" / (program + ".h");
}

fs::path program_depfile_output(const fs::path& out_dir, const std::string& program) {
  return out_dir / (program + ".d");
}

std::vector<PlannedOutput> planned_program_outputs(const fs::path& out_dir, const std::string& program,
                                                   const std::vector<Target>& targets, const OutputPlan& plan) {
  std::vector<PlannedOutput> out;
  std::vector<Target> seen;
  for (const auto& t : targets) {
    if (std::find(seen.begin(), seen.end(), t) != seen.end()) continue;
    seen.push_back(t);
    auto files = target_outputs(out_dir, program, t, plan);
    out.insert(out.end(), files.begin(), files.end());
  }
  if (plan.outputs.header) out.push_back({OutputKind::Header, header_output(out_dir, program)});
  if (plan.depfile) out.push_back({OutputKind::ProgramDepfile, program_depfile_output(out_dir, program)});
  return out;
}

fs::path absolute_output(const fs::path& p) { return fs::absolute(p).lexically_normal(); }

namespace {

bool strip_program(ProgramBuild& pb, bool spirv, MesaValidator* mesa, std::vector<Diagnostic>* diags) {
  std::vector<Variant> stripped;
  for (const auto& v : pb.stages) {
    StripOutcome so = strip_variant(v);
    diags->insert(diags->end(), so.diags.begin(), so.diags.end());
    if (!so.ok()) return false;
    stripped.push_back(std::move(so.variant));
  }
  pb.full = std::move(pb.stages);
  pb.stages = std::move(stripped);
  // The stripped program is what ships: both validators see it again, and its SPIR-V is
  // the one written.
  std::vector<Diagnostic> d;
  validate_program(pb, spirv, mesa, &d);
  for (auto& x : d)
    if (x.severity == Severity::Error) x.message = "stripped: " + x.message;
  diags->insert(diags->end(), d.begin(), d.end());
  return pb.glslang == Check::Pass && pb.mesa != Check::Fail;
}

}  // namespace

void finish_program(ProgramBuild& pb, const OutputOptions& o, const Defines& defines, bool spirv,
                    MesaValidator* mesa, std::vector<Diagnostic>* diags) {
  if (o.strip && !strip_program(pb, spirv, mesa, diags)) return;
  const std::string label = pb.stages.empty() ? pb.program : stage_texts(pb).back().label;
  if (o.reflection || o.header) {
    ReflectInput in;
    in.program = pb.program;
    in.target = pb.target;
    in.stages = stage_texts(pb);
    in.defines = defines;
    in.macros = pb.stages.back().macros;
    std::string err;
    pb.reflection = reflect_program(in, &err);
    if (!pb.reflection) {
      diags->push_back({label, 0, 0, Severity::Error,
                        fmt::format("reflection of program '{}' for target {}: {}", pb.program, pb.target.name(), err),
                        "reflect"});
      return;
    }
    // This program's own context: a validator shared by threads may have moved on since.
    if (pb.mesa == Check::Pass && mesa) pb.reflection->mesa = pb.mesa_renderer;
  }
  if (writes_vulkan_spirv(pb.target, o))
    glslang_vulkan_spirv(pb.target, stage_texts(pb), &pb.vulkan_spirv, diags);
}

std::vector<StageSize> stage_sizes(const PackageBuild& b) {
  std::vector<StageSize> out;
  auto lines = [](const std::string& t) { return static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n')); };
  for (const auto& pb : b.programs) {
    for (std::size_t s = 0; s < pb.stages.size(); ++s) {
      const Variant& v = pb.stages[s];
      const Variant& f = s < pb.full.size() ? pb.full[s] : v;
      out.push_back({pb.program, pb.target.name(), stage_extension(v.stage), f.text.size(), lines(f.text),
                     v.text.size(), lines(v.text)});
    }
  }
  return out;
}

}  // namespace sk
