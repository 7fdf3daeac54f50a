// Turns compiler info logs (glslang's and Mesa's) into diagnostics at module:line:col,
// through the line map of the variant that was compiled.
#pragma once
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/line_map.h"

namespace sk {

// glslang: "ERROR: 0:12: 'x' : undeclared identifier", "WARNING: 0:3:7: ...".
// Lines without a location are attached to fallback_file.
std::vector<Diagnostic> parse_glslang_log(const std::string& log, const LineMap* map,
                                          const std::string& fallback_file);

// Mesa: "0:12(5): error: `x' undeclared", "0:3(1): warning: ...", or bare link messages.
std::vector<Diagnostic> parse_mesa_log(const std::string& log, const LineMap* map,
                                       const std::string& fallback_file);

}  // namespace sk
