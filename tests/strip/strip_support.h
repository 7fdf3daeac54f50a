// The package's programs, generated and stripped for every target of manifest.toml, shared
// by the strip tests (generated once per process: the Mesa and render tests reuse them).
#pragma once
#include <string>
#include <vector>

#include "common/target.h"
#include "generate/variant.h"
#include "strip/strip.h"

namespace sk::test {

struct StrippedProgram {
  std::string program;
  Target target;
  std::vector<Variant> full, stripped;  // vertex, fragment
  std::vector<std::vector<Diagnostic>> strip_diags;
};

// Every program x target of manifest.toml.
const std::vector<StrippedProgram>& stripped_programs();

// An in-memory stage (module text) generated for a target, then stripped.
Variant generate_text(const std::string& source, Stage stage, const Target& t);

// Lines of a text without their '\n'.
std::vector<std::string> lines_of(const std::string& text);

// "full B bytes / L lines -> stripped B / L" rows, one per program, target and stage.
std::string size_table(const std::vector<StrippedProgram>& programs);

}  // namespace sk::test
