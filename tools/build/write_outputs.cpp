// write_package: every output rendered in memory first, then the whole set written as one
// transaction (build/output_folder.h), so a failed build, a full disk, an interrupt or a
// second build into the same folder never leaves a half-written or mixed output. The files
// are the ones build/program_outputs.h plans (what `shadekit build --list-outputs` prints).
// A build with -j N renders the headers and stages the files on N threads (the same files).
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <iterator>
#include <map>
#include <set>
#include <thread>

#include "build/output_folder.h"
#include "build/package_build.h"
#include "build/program_outputs.h"
#include "common/source_file.h"
#include "header/cpp_header.h"

namespace sk {
namespace fs = std::filesystem;

namespace {

std::string depfile_escape(const std::string& p) {
  std::string o;
  for (char c : p) {
    if (c == ' ' || c == '#') o += '\\';
    if (c == '$') o += '$';
    o += c;
  }
  return o;
}

std::string words_bytes(const std::vector<std::uint32_t>& w) {
  return std::string(reinterpret_cast<const char*>(w.data()), w.size() * 4);
}

// fn(0) ... fn(count - 1) on up to `threads` threads, the calling one included.
void for_each_index(int threads, std::size_t count, const std::function<void(std::size_t)>& fn) {
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next++) < count;) fn(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads && static_cast<std::size_t>(t) < count; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

}  // namespace

bool write_package(const PackageBuild& b, const fs::path& out_dir, bool depfile, std::string* err) {
  if (!b.ok()) {
    *err = "the build has errors: nothing was written";
    return false;
  }
  // What is written is what build/program_outputs.h plans. The build does not record
  // --spirv: it made OpenGL SPIR-V when asked and a target has it, so "some program has
  // SPIR-V" plans the same files.
  OutputPlan plan;
  plan.spirv = std::any_of(b.programs.begin(), b.programs.end(), [](const ProgramBuild& pb) { return !pb.spirv.empty(); });
  plan.outputs = b.outputs;
  plan.depfile = depfile;
  OutputFiles files;
  // Per program: every output and every input, for DIR/<program>.d.
  std::map<std::string, std::pair<std::vector<fs::path>, std::set<fs::path>>> per_program;
  std::map<std::string, HeaderInput> headers;
  auto add = [&](const std::string& program, fs::path p, std::string content) {
    per_program[program].first.push_back(p);
    files.emplace_back(std::move(p), std::move(content));
  };
  for (const auto& pb : b.programs) {
    auto& inputs = per_program[pb.program].second;
    // Each planned file from what the build made; anything missing or left over means the
    // plan and the build disagree.
    bool fits = pb.stages.size() == std::size(kPlannedStages);
    for (std::size_t s = 0; fits && s < pb.stages.size(); ++s) fits = pb.stages[s].stage == kPlannedStages[s];
    std::size_t spirv = 0, vulkan = 0;
    std::vector<fs::path> stage_path(pb.stages.size());
    for (const PlannedOutput& f : target_outputs(out_dir, pb.program, pb.target, plan)) {
      if (!fits) break;
      const Variant& v = pb.stages[f.stage];
      switch (f.kind) {
        case OutputKind::Stage:
          stage_path[f.stage] = f.path;
          add(pb.program, f.path, v.text);
          inputs.insert(v.dependencies.begin(), v.dependencies.end());
          break;
        case OutputKind::LineMap:
          add(pb.program, f.path, v.map.to_json(stage_path[f.stage].filename().string()));
          break;
        case OutputKind::Spirv:
          fits = f.stage < pb.spirv.size();
          if (fits) add(pb.program, f.path, words_bytes(pb.spirv[f.stage]));
          ++spirv;
          break;
        case OutputKind::VulkanSpirv:
          fits = f.stage < pb.vulkan_spirv.size();
          if (fits) add(pb.program, f.path, words_bytes(pb.vulkan_spirv[f.stage]));
          ++vulkan;
          break;
        case OutputKind::StageDepfile: {
          std::string rule = depfile_escape(display_path(fs::absolute(stage_path[f.stage]))) + ":";
          for (const auto& d : v.dependencies) rule += " " + depfile_escape(display_path(d));
          files.emplace_back(f.path, rule + "\n");
          break;
        }
        case OutputKind::Reflection:
          fits = pb.reflection.has_value();
          if (fits) add(pb.program, f.path, reflection_json(*pb.reflection));
          break;
        case OutputKind::Header:
        case OutputKind::ProgramDepfile:
          break;  // per program, below
      }
    }
    fits = fits && spirv == pb.spirv.size() && vulkan == pb.vulkan_spirv.size() &&
           (!plan.outputs.header || pb.reflection);
    if (!fits) {
      *err = fmt::format("internal error: what the build made of program '{}' for target {} is not what "
                         "build/program_outputs.h plans to write: nothing was written",
                         pb.program, pb.target.name());
      return false;
    }
    if (plan.outputs.header) {
      HeaderInput& h = headers[pb.program];
      h.program = pb.program;
      h.manifest = b.manifest;
      h.targets.push_back({*pb.reflection, pb.stages[0].text, pb.stages[1].text, pb.spirv, pb.vulkan_spirv});
    }
  }
  // The headers are most of the rendering: at once with -j N.
  std::vector<const std::pair<const std::string, HeaderInput>*> named;
  for (const auto& nh : headers) named.push_back(&nh);
  std::vector<std::string> rendered(named.size());
  for_each_index(b.jobs, named.size(), [&](std::size_t i) { rendered[i] = cpp_header(named[i]->second); });
  for (std::size_t i = 0; i < named.size(); ++i)
    add(named[i]->first, header_output(out_dir, named[i]->first), std::move(rendered[i]));
  if (depfile) {
    // One rule per program naming all its outputs: what a build system's single command per
    // program (the CMake package's) depends on. Absolute paths, which Ninja and Make read the
    // same from any folder; inputs sorted for byte-identical files.
    auto abs = [](const fs::path& p) { return depfile_escape(absolute_output(p).generic_string()); };
    for (const auto& [name, io] : per_program) {
      std::string rule;
      for (const auto& o : io.first) rule += (rule.empty() ? "" : " \\\n ") + abs(o);
      rule += ":";
      for (const auto& d : io.second) rule += " \\\n " + abs(d);
      files.emplace_back(program_depfile_output(out_dir, name), rule + "\n");
    }
  }
  return write_output_folder(out_dir, files, b.jobs, err);
}

}  // namespace sk
