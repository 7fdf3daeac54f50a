// The variant generator: one version-neutral stage source -> one flattened file per target,
// with #version, the target's prelude, numeric #line directives and a line map.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "common/diagnostic.h"
#include "common/line_map.h"
#include "common/target.h"
#include "resolve/resolver.h"

namespace sk {

struct VariantRequest {
  std::filesystem::path source;
  Stage stage = Stage::Fragment;
  Target target;
  std::vector<std::filesystem::path> include_dirs;
  std::vector<std::pair<std::string, std::string>> defines;  // -D and manifest, in order
  int max_lights = 8;
  bool uniform_blocks = false;  // std140 blocks where the target has them (Target::uniform_blocks)
  SourceCache* cache = nullptr;
  const SourceFile* source_text = nullptr;  // when set, used instead of reading `source`
};

struct Variant {
  Target target;
  Stage stage = Stage::Fragment;
  std::string text;        // the file as written: with #line N S directives
  std::string text_plain;  // the same lines with the generated #line directives blanked, so
                           // compilers report physical lines that the map translates
  LineMap map;
  std::vector<std::filesystem::path> dependencies;  // every file read, entry first
  std::vector<std::pair<std::string, std::string>> macros;  // object-like macros after the source
  std::vector<Diagnostic> diags;
  bool ok() const { return !has_errors(diags); }
};

Variant generate_variant(const VariantRequest& req);

// Rewrites "LINE:" references of a compiler message through the map (see validate/).
SourceLoc map_line(const LineMap& map, int out_line);

}  // namespace sk
