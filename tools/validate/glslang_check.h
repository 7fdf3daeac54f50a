// In-process validation with the glslang C++ API: parse each stage for its stage and
// version (ES as ES), link the program, optionally emit SPIR-V for targets >= 330.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/line_map.h"
#include "common/target.h"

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
void glslang_init();

// Thread-compatible: call from one thread at a time.
GlslangOutcome glslang_validate(const Target& t, const std::vector<StageText>& stages,
                                bool want_spirv);

// The active uniforms of a linked program (glslang reflection), sorted by name. Empty when
// the program does not link.
std::vector<std::string> glslang_active_uniforms(const Target& t,
                                                 const std::vector<StageText>& stages);

}  // namespace sk
