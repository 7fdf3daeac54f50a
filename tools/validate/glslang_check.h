// In-process validation with the glslang C++ API: parse each stage for its stage and
// version (ES as ES), link the program, optionally emit SPIR-V for targets >= 330.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/line_map.h"
#include "common/target.h"

namespace glslang {
class TProgram;
}

namespace sk {

struct StageText {
  Stage stage;
  const std::string* text;  // compiled as given (use Variant::text_plain)
  const LineMap* map;       // translates reported lines; may be null
  std::string label;        // file name used when a message has no location
};

struct GlslangOutcome {
  bool ok = false;  // every stage parsed and the program linked
  std::vector<Diagnostic> diags;
  std::vector<std::vector<std::uint32_t>> spirv;  // one per stage when asked and ok
};

// glslang::InitializeProcess once per process (FinalizeProcess at exit).
//
// Threads: every function here may be called from several threads at once. Each call makes
// its own TShader and TProgram, and glslang 12 keeps its pool allocator per thread (set by
// each parse and link, so SPIR-V is generated on the thread that linked). What glslang shares
// between threads is the table of built-ins per version, profile and SPIR-V client: built on
// the first parse of each under one process-wide lock, which serializes those first parses
// (the larger part of a build's glslang time) whatever the thread count.
void glslang_init();

// Which built-in table a parse needs: plain validation, SPIR-V for OpenGL, SPIR-V for Vulkan.
enum class GlslangRules { Plain, OpenGL, Vulkan };

// Builds glslang's built-in table for one target and rules now (a parse of an empty main), so
// that a thread can prepare the tables the later parses of other threads will use.
void glslang_prepare(const Target& t, GlslangRules rules);

GlslangOutcome glslang_validate(const Target& t, const std::vector<StageText>& stages,
                                bool want_spirv);

// The active uniforms of a linked program (glslang reflection), sorted by name. Empty when
// the program does not link.
// Parses and links the stages (no SPIR-V rules) and calls fn with the linked program, or with
// null when a stage does not parse or the program does not link. For reflection.
void with_glslang_program(const Target& t, const std::vector<StageText>& stages,
                          const std::function<void(glslang::TProgram*)>& fn);

// "glslang 12.0.0", from the headers the toolchain was built with.
std::string glslang_version();

// SPIR-V for Vulkan 1.0 (set/binding decorations from the source, locations of in/out mapped
// automatically), one module per stage, each checked by SPIRV-Tools' validator for
// vulkan1.0. Needs every non-opaque uniform in a block: the uniform-block build. False with
// diagnostics on any failure.
bool glslang_vulkan_spirv(const Target& t, const std::vector<StageText>& stages,
                          std::vector<std::vector<std::uint32_t>>* out, std::vector<Diagnostic>* diags);

std::vector<std::string> glslang_active_uniforms(const Target& t,
                                                 const std::vector<StageText>& stages);

}  // namespace sk
