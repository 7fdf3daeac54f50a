#include "cli/stage_input.h"

#include <fmt/format.h>

#include <sstream>

#include "resolve/macros.h"

namespace sk::cli {

namespace fs = std::filesystem;

Stage stage_of(const fs::path& file, const std::string& stage_arg) {
  if (stage_arg == "vert" || stage_arg == "vertex") return Stage::Vertex;
  if (stage_arg == "frag" || stage_arg == "fragment") return Stage::Fragment;
  if (!stage_arg.empty())
    throw InputError{{"", 0, 0, Severity::Error,
                      fmt::format("--stage {}: expected vert or frag", stage_arg), "cli"}};
  std::string name = file.filename().string();
  for (const char* s : {".vert", ".vs", ".vert.glsl", ".vs.glsl"})
    if (name.ends_with(s)) return Stage::Vertex;
  for (const char* s : {".frag", ".fs", ".frag.glsl", ".fs.glsl"})
    if (name.ends_with(s)) return Stage::Fragment;
  throw InputError{{display_path(fs::absolute(file)), 0, 0, Severity::Error,
                    "cannot tell the stage from the file name: pass --stage vert or --stage frag",
                    "cli"}};
}

std::optional<Target> complete_shader_target(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  bool block = false;
  while (std::getline(in, line)) {
    // Skip blank lines and comments before the first directive.
    std::string code;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (block) {
        if (line.compare(i, 2, "*/") == 0) { block = false; ++i; }
        continue;
      }
      if (line.compare(i, 2, "//") == 0) break;
      if (line.compare(i, 2, "/*") == 0) { block = true; ++i; continue; }
      code += line[i];
    }
    if (code.find_first_not_of(" \t") == std::string::npos) continue;
    std::string_view name, rest;
    if (!split_directive(code, &name, &rest) || name != "version") return std::nullopt;
    std::istringstream r{std::string(rest)};
    int v = 0;
    std::string profile;
    r >> v >> profile;
    std::string tname = fmt::format("{}", v);
    if (profile == "es" || v == 100) tname += "es";
    else if (profile == "compatibility" && v >= 150) tname += "compat";
    if (v == 110) tname = "120";  // validated like 1.20
    return parse_target(tname);
  }
  return std::nullopt;
}

Variant variant_from_complete(const SourceFile& f, Stage stage, const Target& t) {
  Variant v;
  v.target = t;
  v.stage = stage;
  v.text = f.text;
  v.text_plain = f.text;
  v.dependencies = {f.path};
  int file = v.map.add_file(f.display);
  int lines = 0;
  for (char c : f.text) lines += c == '\n';
  if (!f.text.empty() && f.text.back() != '\n') ++lines;
  for (int i = 1; i <= lines; ++i) v.map.append(file, i);
  return v;
}

}  // namespace sk::cli
