// Stripped stages: a generated variant cut down to what its main() reaches: the functions
// of glslang's call graph from main, the declarations their code references, the macros
// that code (or another kept macro) uses, with comments, blank lines and resolved #if
// lines gone, and #line directives and the line map written anew.
#pragma once
#include <vector>

#include "common/diagnostic.h"
#include "generate/variant.h"

namespace sk {

struct StripOutcome {
  Variant variant;                 // same target/stage/dependencies; new text, text_plain, map
  std::vector<Diagnostic> diags;   // why stripping failed (module:line where possible)
  bool ok() const { return !has_errors(diags); }
};

// Keeps only what main() reaches. `full` is a generated variant that glslang accepts. On
// failure `variant` is a copy of `full` (still a valid stage to ship) and diags say why.
StripOutcome strip_variant(const Variant& full);

}  // namespace sk
