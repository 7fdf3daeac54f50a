#include "strip_support.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>

#include "manifest/manifest.h"

namespace sk::test {

namespace fs = std::filesystem;

const std::vector<StrippedProgram>& stripped_programs() {
  static const std::vector<StrippedProgram> all = [] {
    std::vector<StrippedProgram> out;
    Manifest m = load_manifest(fs::path(SHADEKIT_SOURCE_DIR) / "manifest.toml");
    SourceCache cache;
    for (const auto& p : m.programs)
      for (const auto& t : m.targets_of(p)) {
        StrippedProgram sp{p.name, t, {}, {}, {}};
        Defines defs = m.defines;
        defs.insert(defs.end(), p.defines.begin(), p.defines.end());
        for (auto [path, stage] : {std::pair{p.vertex, Stage::Vertex}, std::pair{p.fragment, Stage::Fragment}}) {
          VariantRequest rq{path, stage, t, m.include_dirs, defs};
          rq.cache = &cache;
          sp.full.push_back(generate_variant(rq));
          StripOutcome so = strip_variant(sp.full.back());
          sp.stripped.push_back(so.variant);
          sp.strip_diags.push_back(so.diags);
        }
        out.push_back(std::move(sp));
      }
    return out;
  }();
  return all;
}

Variant generate_text(const std::string& source, Stage stage, const Target& t) {
  SourceFile f;
  f.path = fs::path(SHADEKIT_SOURCE_DIR) / "tests/strip/inline.glsl";
  f.display = "inline.glsl";
  f.text = source;
  VariantRequest rq;
  rq.source = f.path;
  rq.stage = stage;
  rq.target = t;
  rq.include_dirs = {fs::path(SHADEKIT_SOURCE_DIR) / "glsl"};
  rq.source_text = &f;
  return generate_variant(rq);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    out.push_back(text.substr(pos, nl - pos));
    pos = nl + 1;
  }
  return out;
}

std::string size_table(const std::vector<StrippedProgram>& programs) {
  std::string out = fmt::format("{:<32} {:<6} {:<8} {:>7} {:>6} {:>7} {:>6} {:>6}\n", "program", "target", "stage",
                                "bytes", "lines", "bytes", "lines", "ratio");
  out += fmt::format("{:<48} {:>14} {:>14}\n", "", "full", "stripped");
  for (const auto& p : programs)
    for (std::size_t s = 0; s < p.full.size(); ++s) {
      const Variant& f = p.full[s];
      const Variant& x = p.stripped[s];
      auto lines = [](const std::string& t) { return std::count(t.begin(), t.end(), '\n'); };
      out += fmt::format("{:<32} {:<6} {:<8} {:>7} {:>6} {:>7} {:>6} {:>6.2f}\n", p.program, p.target.name(),
                         stage_name(f.stage), f.text.size(), lines(f.text), x.text.size(), lines(x.text),
                         static_cast<double>(x.text.size()) / static_cast<double>(f.text.size()));
    }
  return out;
}

}  // namespace sk::test
