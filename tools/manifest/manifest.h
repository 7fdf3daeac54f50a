// manifest.toml: the package description (parsed with toml++). Every error names
// manifest.toml:LINE:COL: unknown keys, wrong types, missing files, unknown targets.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "common/diagnostic.h"
#include "common/target.h"

namespace sk {

using Defines = std::vector<std::pair<std::string, std::string>>;

struct ProgramSpec {
  std::string name;
  std::filesystem::path vertex, fragment;  // absolute
  Defines defines;                         // program-specific, after the package's
  std::vector<Target> targets;             // empty: the package's
  int line = 0;                            // where [[program]] starts in the manifest
};

// [lint]: suppress = [{ rule, file, reason }], rules = { id = "off|warn|error" }.
struct LintSuppressSpec {
  std::string rule, file, reason;
  int line = 0;
};

// What the build writes besides the stage files ([build] keys; each also a build option).
struct OutputOptions {
  bool uniform_blocks = false;  // std140 blocks on targets that have them (Target::uniform_blocks)
  bool strip = false;           // stages with only what main() reaches
  bool reflection = false;      // <target>/<program>.reflect.json
  bool header = false;          // include/<program>.h (C++17)
  bool vulkan = false;          // <program>.<stage>.vk.spv for Vulkan (needs uniform_blocks)
};

struct Manifest {
  std::filesystem::path path;  // absolute path of manifest.toml
  std::filesystem::path root;  // its folder
  std::string display;         // manifest path as diagnostics show it
  std::string name, version, license, description;
  std::vector<std::filesystem::path> include_dirs;  // absolute
  std::vector<Target> targets;
  Defines defines;
  bool spirv = false;
  OutputOptions outputs;
  std::vector<ProgramSpec> programs;
  std::vector<LintSuppressSpec> lint_suppress;
  std::vector<std::pair<std::string, std::string>> lint_rules;  // rule id -> level

  const std::vector<Target>& targets_of(const ProgramSpec& p) const {
    return p.targets.empty() ? targets : p.targets;
  }
};

// Throws InputError (with file:line:col) on any problem.
Manifest load_manifest(const std::filesystem::path& path);

// Parses "NAME" or "NAME=VALUE" (the -D syntax); false when NAME is not an identifier.
bool parse_define(const std::string& arg, std::pair<std::string, std::string>* out);

}  // namespace sk
