// write_package: every output rendered in memory first, then each file replaced atomically,
// so a failed build or a full disk never leaves a half-written output.
#include <fmt/format.h>

#include <map>
#include <set>

#include "build/package_build.h"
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

}  // namespace

bool write_package(const PackageBuild& b, const fs::path& out_dir, bool depfile, std::string* err) {
  if (!b.ok()) {
    *err = "the build has errors: nothing was written";
    return false;
  }
  std::vector<std::pair<fs::path, std::string>> files;
  // Per program: every output and every input, for DIR/<program>.d.
  std::map<std::string, std::pair<std::vector<fs::path>, std::set<fs::path>>> per_program;
  std::map<std::string, HeaderInput> headers;
  auto add = [&](const std::string& program, fs::path p, std::string content) {
    per_program[program].first.push_back(p);
    files.emplace_back(std::move(p), std::move(content));
  };
  for (const auto& pb : b.programs) {
    fs::path dir = out_dir / pb.target.name();
    auto& inputs = per_program[pb.program].second;
    for (std::size_t s = 0; s < pb.stages.size(); ++s) {
      const Variant& v = pb.stages[s];
      std::string base = fmt::format("{}.{}", pb.program, stage_extension(v.stage));
      add(pb.program, dir / base, v.text);
      add(pb.program, dir / (base + ".map.json"), v.map.to_json(base));
      if (s < pb.spirv.size()) add(pb.program, dir / (base + ".spv"), words_bytes(pb.spirv[s]));
      if (s < pb.vulkan_spirv.size()) add(pb.program, dir / (base + ".vk.spv"), words_bytes(pb.vulkan_spirv[s]));
      inputs.insert(v.dependencies.begin(), v.dependencies.end());
      if (depfile) {
        std::string rule = depfile_escape(display_path(fs::absolute(dir / base))) + ":";
        for (const auto& d : v.dependencies) rule += " " + depfile_escape(display_path(d));
        files.emplace_back(dir / (base + ".d"), rule + "\n");
      }
    }
    if (pb.reflection && b.outputs.reflection)
      add(pb.program, dir / (pb.program + ".reflect.json"), reflection_json(*pb.reflection));
    if (pb.reflection && b.outputs.header && pb.stages.size() == 2) {
      HeaderInput& h = headers[pb.program];
      h.program = pb.program;
      h.manifest = b.manifest;
      h.targets.push_back({*pb.reflection, pb.stages[0].text, pb.stages[1].text, pb.spirv, pb.vulkan_spirv});
    }
  }
  for (const auto& [name, h] : headers) add(name, out_dir / "include" / (name + ".h"), cpp_header(h));
  if (depfile) {
    // One rule per program naming all its outputs: what a build system's single command per
    // program (the CMake package's) depends on. Absolute paths, which Ninja and Make read the
    // same from any folder; inputs sorted for byte-identical files.
    auto abs = [](const fs::path& p) { return depfile_escape(fs::absolute(p).lexically_normal().generic_string()); };
    for (const auto& [name, io] : per_program) {
      std::string rule;
      for (const auto& o : io.first) rule += (rule.empty() ? "" : " \\\n ") + abs(o);
      rule += ":";
      for (const auto& d : io.second) rule += " \\\n " + abs(d);
      files.emplace_back(out_dir / (name + ".d"), rule + "\n");
    }
  }
  for (const auto& [path, content] : files)
    if (!write_file_atomic(path, content, err)) return false;
  return true;
}

}  // namespace sk
