// GLSL targets: "120", "330", "450", "450compat", "100es", "300es", ...
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sk {

enum class Stage { Vertex, Fragment };

const char* stage_extension(Stage s);  // "vert" / "frag"
const char* stage_name(Stage s);       // "vertex" / "fragment"

struct Target {
  int version = 450;    // 120, 150, 330, 400 ... 460 desktop; 100, 300, 310, 320 ES
  bool es = false;
  bool compat = false;  // desktop >= 150 with the compatibility profile
  std::string name() const;           // as written in manifests: "450", "100es", "450compat"
  std::string version_line() const;   // "#version 450 core", "#version 300 es", "#version 120"
  // Legacy built-ins (gl_LightSource, gl_FrontMaterial, gl_ModelViewMatrix, ftransform).
  bool legacy_builtins() const { return !es && (version < 150 || compat); }
  // attribute/varying/gl_FragColor/texture2D instead of in/out/declared output/texture.
  bool legacy_keywords() const { return es ? version < 300 : version < 130; }
  // Line after "#line N" is N+1 below desktop 330; N from 330 up and in every ES version.
  bool line_directive_names_next_line() const { return es || version >= 330; }
  bool explicit_locations() const { return es ? version >= 300 : version >= 330; }
  // std140 uniform blocks can hold the mirrored state: core 1.40+ (no legacy built-ins to
  // mirror in compatibility profiles) and ES 3.00+.
  bool uniform_blocks() const { return es ? version >= 300 : version >= 140 && !compat; }
  // layout(binding = N) on a block: GLSL 4.20 and ES 3.10 (ARB_shading_language_420pack).
  bool block_binding() const { return es ? version >= 310 : version >= 420; }
  // SPIR-V for Vulkan: desktop core targets that can carry bindings in the source.
  bool vulkan_spirv() const { return !es && !compat && version >= 420; }
  bool operator==(const Target&) const = default;
};

// Parses a target name; nullopt for anything not in known_target_names().
std::optional<Target> parse_target(std::string_view name);
const std::vector<std::string>& known_target_names();

}  // namespace sk
