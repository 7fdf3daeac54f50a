// manifest.toml (manifest/manifest.h): read from a file in the private temporary folder,
// beside the sources that the repository's own manifests name (empty files), so a mutated
// manifest gets past the "does not exist" checks. Bad input must be one InputError with a
// message and a place in the manifest; anything else thrown is a finding.
#include <algorithm>
#include <string>

#include "common/diagnostic.h"
#include "fuzz_support.h"
#include "manifest/manifest.h"

namespace {

const std::filesystem::path& manifest_folder() {
  static const std::filesystem::path dir = [] {
    for (const char* f : {"glsl/programs/lambert/lambert.vert", "glsl/programs/lambert/lambert.frag",
                          "glsl/programs/uber/uber.vert", "glsl/programs/uber/uber.frag",
                          "glsl/programs/gouraud/gouraud.vert", "glsl/programs/gouraud/gouraud.frag",
                          "glsl/programs/toon/toon.vert", "glsl/programs/toon/toon.frag",
                          "glsl/a.frag", "glsl/b.vert", "a.vert", "a.frag"})
      skfuzz::touch_temp(std::string("manifest/") + f);
    return skfuzz::temp_dir() / "manifest";
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (64u << 10)) return 0;
  manifest_folder();
  std::filesystem::path p = skfuzz::write_temp("manifest/manifest.toml", skfuzz::as_text(data, size));
  try {
    sk::Manifest m = sk::load_manifest(p);
    SKFUZZ_CHECK(!m.programs.empty(), "a manifest without programs loaded");
    SKFUZZ_CHECK(!m.targets.empty(), "a manifest without targets loaded");
    for (const auto& prog : m.programs) {
      SKFUZZ_CHECK(!prog.name.empty() && prog.line >= 1, "program '" + prog.name + "'");
      SKFUZZ_CHECK(!m.targets_of(prog).empty(), "program '" + prog.name + "' has no targets");
      for (const auto& [k, v] : prog.defines) {
        std::pair<std::string, std::string> d;
        SKFUZZ_CHECK(sk::parse_define(k, &d), "define name '" + k + "' is not a macro name");
      }
    }
    for (const auto& s : m.lint_suppress) SKFUZZ_CHECK(!s.reason.empty(), "suppression without reason");
  } catch (const sk::InputError& e) {
    SKFUZZ_CHECK(!e.diag.message.empty(), "InputError without a message");
    SKFUZZ_CHECK(e.diag.line >= 0 && e.diag.column >= 0, sk::format_gcc(e.diag));
    SKFUZZ_CHECK(e.diag.severity == sk::Severity::Error, sk::format_gcc(e.diag));
  }
  // The -D syntax, on the input's first line.
  std::string_view in = skfuzz::as_text(data, size);
  std::string first(in.substr(0, std::min<std::size_t>(in.find('\n'), 256)));
  std::pair<std::string, std::string> d;
  if (sk::parse_define(first, &d)) SKFUZZ_CHECK(!d.first.empty(), "-D " + first);
  return 0;
}
