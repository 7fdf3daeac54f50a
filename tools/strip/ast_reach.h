// What glslang's AST says about a flattened stage: its functions (where each is defined,
// whom it calls, which names its body reads or writes) and its global pipeline outputs.
#pragma once
#include <set>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "common/line_map.h"
#include "common/target.h"

namespace sk::strip {

struct AstFunction {
  std::string mangled;  // "sk_lambert(vf3;vf3;"
  std::string name;     // "sk_lambert"
  int line = 0;         // line of the text where glslang saw the definition's name
  std::set<std::string> calls;  // mangled names of the user functions it calls
  // Symbols it references (variables, uniforms, block instances) plus the struct and block
  // type names of everything it touches (a block read through its members names the block).
  std::set<std::string> names;
};

struct AstFacts {
  bool parsed = false;
  std::vector<Diagnostic> diags;       // glslang's messages when it did not parse
  std::vector<AstFunction> functions;  // in the order of the text
  std::set<std::string> outputs;       // global out/varying variables (and output blocks)
};

// Parses `text` (a variant's text_plain) for the target and stage, as the validators do
// (no setEnv* calls: they break targets below 330); `map` translates messages.
AstFacts ast_facts(const Target& t, Stage stage, const std::string& text, const LineMap& map,
                   const std::string& label);

}  // namespace sk::strip
