#include "build/package_build.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <optional>

#include "build/parallel_build.h"
#include "build/process_build.h"
#include "build/program_outputs.h"
#include "common/source_file.h"
#include "gl/context.h"
#include "validate/glslang_check.h"
#include "validate/mesa_check.h"

namespace sk {
namespace fs = std::filesystem;

std::vector<StageText> stage_texts(const ProgramBuild& pb) {
  std::vector<StageText> st;
  for (const auto& v : pb.stages)
    st.push_back({v.stage, &v.text_plain, &v.map,
                  v.dependencies.empty() ? pb.program : display_path(v.dependencies.front())});
  return st;
}

void glslang_validate_program(ProgramBuild& pb, bool spirv, std::vector<Diagnostic>* diags) {
  GlslangOutcome g = glslang_validate(pb.target, stage_texts(pb), spirv);
  diags->insert(diags->end(), g.diags.begin(), g.diags.end());
  pb.glslang = g.ok ? Check::Pass : Check::Fail;
  pb.spirv = std::move(g.spirv);
}

void validate_program(ProgramBuild& pb, bool spirv, MesaValidator* mesa,
                      std::vector<Diagnostic>* diags) {
  glslang_validate_program(pb, spirv, diags);
  if (!mesa) {
    pb.mesa_note = "Mesa validation off";
    return;
  }
  mesa_validate_program(pb, mesa, diags);
}

void mesa_validate_program(ProgramBuild& pb, MesaValidator* mesa, std::vector<Diagnostic>* diags) {
  apply_mesa_outcome(pb, mesa->validate(pb.target, stage_texts(pb)), diags);
}

void apply_mesa_outcome(ProgramBuild& pb, MesaOutcome mo, std::vector<Diagnostic>* diags) {
  pb.mesa = mo.status;
  pb.mesa_note = mo.note;
  pb.nir_instructions = mo.nir_instructions;
  if (!mo.renderer.empty()) pb.mesa_renderer = mo.renderer;
  diags->insert(diags->end(), mo.diags.begin(), mo.diags.end());
  if (mo.status == Check::Skipped) return;
  if ((pb.glslang == Check::Pass) != (mo.status == Check::Pass)) {
    const char* yes = pb.glslang == Check::Pass ? "glslang" : "Mesa";
    const char* no = pb.glslang == Check::Pass ? "Mesa" : "glslang";
    diags->push_back({stage_texts(pb).back().label, 0, 0, Severity::Error,
                      fmt::format("validators disagree on program '{}' for target {}: {} accepts "
                                  "it, {} rejects it",
                                  pb.program, pb.target.name(), yes, no),
                      "validate"});
  }
}

PackageBuild build_package(const Manifest& m, const BuildOptions& opts) {
  PackageBuild out;
  out.manifest = m.display;
  out.jobs = std::max(opts.jobs, 1);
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
  // The jobs in manifest order: each program for each of its targets.
  std::vector<BuildJob> jobs;
  std::vector<Target> targets;  // every target, in the order first met
  for (const auto& p : m.programs)
    for (const auto& t : opts.targets.empty() ? m.targets_of(p) : opts.targets) {
      if (std::find(targets.begin(), targets.end(), t) == targets.end()) targets.push_back(t);
      jobs.emplace_back();
      jobs.back().pb.program = p.name;
      jobs.back().pb.target = t;
    }
  // A process that has a GL context validates with Mesa in process (mesa_check.h): one thread.
  bool parallel = opts.jobs > 1 && jobs.size() > 1 && !(opts.mesa && gl::process_has_context());
  std::optional<ProcessBuild> processes;
  std::optional<ParallelBuild> workers;
  if (parallel && build_on_processes(opts)) processes.emplace(opts.jobs, jobs, opts.spirv, out.outputs, opts.mesa);
  else if (parallel) workers.emplace(opts.jobs, targets, opts.spirv, out.outputs, opts.mesa);
  SourceCache cache;
  std::vector<fs::path> inc = m.include_dirs;
  inc.insert(inc.end(), opts.include_dirs.begin(), opts.include_dirs.end());
  std::size_t next = 0;
  for (const auto& p : m.programs) {
    const auto& targets_of = opts.targets.empty() ? m.targets_of(p) : opts.targets;
    for (const auto& t : targets_of) {
      BuildJob& j = jobs[next++];
      auto start = std::chrono::steady_clock::now();
      j.defines = m.defines;
      j.defines.insert(j.defines.end(), p.defines.begin(), p.defines.end());
      j.defines.insert(j.defines.end(), opts.defines.begin(), opts.defines.end());
      j.generated = true;
      for (int s = 0; s < 2; ++s) {
        VariantRequest rq;
        rq.stage = s == 0 ? Stage::Vertex : Stage::Fragment;
        rq.source = s == 0 ? p.vertex : p.fragment;
        rq.target = t;
        rq.include_dirs = inc;
        rq.defines = j.defines;
        rq.cache = &cache;
        rq.uniform_blocks = out.outputs.uniform_blocks;
        j.pb.stages.push_back(generate_variant(rq));
        const auto& d = j.pb.stages.back().diags;
        j.diags.insert(j.diags.end(), d.begin(), d.end());
        j.generated = j.generated && !has_errors(d);
      }
      j.generate_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (!parallel) run_build_job(j, opts.spirv, out.outputs, opts.mesa);
    }
  }
  std::vector<Diagnostic> stopped;  // workers that did not finish
  if (processes) processes->run(jobs, m.display, &stopped);
  if (workers) workers->run(jobs);
  for (auto& j : jobs) {
    out.diags.insert(out.diags.end(), j.diags.begin(), j.diags.end());
    if (!j.pb.mesa_renderer.empty()) out.mesa_renderer = j.pb.mesa_renderer;
    out.programs.push_back(std::move(j.pb));
  }
  out.diags.insert(out.diags.end(), stopped.begin(), stopped.end());
  return out;
}

}  // namespace sk
