#include "build/package_build.h"

#include <fmt/format.h>

#include <chrono>

#include "build/program_outputs.h"
#include "common/source_file.h"
#include "validate/glslang_check.h"
#include "validate/mesa_check.h"

namespace sk {
namespace fs = std::filesystem;

void validate_program(ProgramBuild& pb, bool spirv, MesaValidator* mesa,
                      std::vector<Diagnostic>* diags) {
  std::vector<StageText> st;
  for (const auto& v : pb.stages)
    st.push_back({v.stage, &v.text_plain, &v.map,
                  v.dependencies.empty() ? pb.program : display_path(v.dependencies.front())});
  GlslangOutcome g = glslang_validate(pb.target, st, spirv);
  diags->insert(diags->end(), g.diags.begin(), g.diags.end());
  pb.glslang = g.ok ? Check::Pass : Check::Fail;
  pb.spirv = std::move(g.spirv);
  if (!mesa) {
    pb.mesa_note = "Mesa validation off";
    return;
  }
  mesa_validate_program(pb, mesa, diags);
}

void mesa_validate_program(ProgramBuild& pb, MesaValidator* mesa, std::vector<Diagnostic>* diags) {
  std::vector<StageText> st;
  for (const auto& v : pb.stages)
    st.push_back({v.stage, &v.text_plain, &v.map,
                  v.dependencies.empty() ? pb.program : display_path(v.dependencies.front())});
  MesaOutcome mo = mesa->validate(pb.target, st);
  pb.mesa = mo.status;
  pb.mesa_note = mo.note;
  pb.nir_instructions = mo.nir_instructions;
  diags->insert(diags->end(), mo.diags.begin(), mo.diags.end());
  if (mo.status == Check::Skipped) return;
  if ((pb.glslang == Check::Pass) != (mo.status == Check::Pass)) {
    const char* yes = pb.glslang == Check::Pass ? "glslang" : "Mesa";
    const char* no = pb.glslang == Check::Pass ? "Mesa" : "glslang";
    diags->push_back({st.back().label, 0, 0, Severity::Error,
                      fmt::format("validators disagree on program '{}' for target {}: {} accepts "
                                  "it, {} rejects it",
                                  pb.program, pb.target.name(), yes, no),
                      "validate"});
  }
}

PackageBuild build_package(const Manifest& m, const BuildOptions& opts) {
  PackageBuild out;
  out.manifest = m.display;
  out.outputs = merged_outputs(m.outputs, opts.outputs);
  if (out.outputs.vulkan && !out.outputs.uniform_blocks)
    out.diags.push_back({m.display, 0, 0, Severity::Error,
                         "Vulkan SPIR-V needs the uniform-block build: set uniform_blocks = true in [build] "
                         "or pass --uniform-blocks",
                         "build"});
  if (!out.ok()) return out;
  if (out.outputs.vulkan) {
    bool any = false;
    for (const auto& p : m.programs)
      for (const auto& t : opts.targets.empty() ? m.targets_of(p) : opts.targets) any = any || t.vulkan_spirv();
    if (!any)
      out.diags.push_back({m.display, 0, 0, Severity::Warning,
                           "no Vulkan SPIR-V is written: no target is a desktop core target from 420", "build"});
  }
  SourceCache cache;
  std::vector<fs::path> inc = m.include_dirs;
  inc.insert(inc.end(), opts.include_dirs.begin(), opts.include_dirs.end());
  for (const auto& p : m.programs) {
    const auto& targets = opts.targets.empty() ? m.targets_of(p) : opts.targets;
    for (const auto& t : targets) {
      auto start = std::chrono::steady_clock::now();
      ProgramBuild pb;
      pb.program = p.name;
      pb.target = t;
      Defines defs = m.defines;
      defs.insert(defs.end(), p.defines.begin(), p.defines.end());
      defs.insert(defs.end(), opts.defines.begin(), opts.defines.end());
      bool generated = true;
      for (int s = 0; s < 2; ++s) {
        VariantRequest rq;
        rq.stage = s == 0 ? Stage::Vertex : Stage::Fragment;
        rq.source = s == 0 ? p.vertex : p.fragment;
        rq.target = t;
        rq.include_dirs = inc;
        rq.defines = defs;
        rq.cache = &cache;
        rq.uniform_blocks = out.outputs.uniform_blocks;
        pb.stages.push_back(generate_variant(rq));
        const auto& d = pb.stages.back().diags;
        out.diags.insert(out.diags.end(), d.begin(), d.end());
        generated = generated && !has_errors(d);
      }
      if (generated) {
        validate_program(pb, opts.spirv, opts.mesa, &out.diags);
        if (pb.glslang == Check::Pass && pb.mesa != Check::Fail)
          finish_program(pb, out.outputs, defs, opts.spirv, opts.mesa, &out.diags);
      }
      pb.milliseconds =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      out.programs.push_back(std::move(pb));
    }
  }
  return out;
}

}  // namespace sk
