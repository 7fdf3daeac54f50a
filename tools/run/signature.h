// Function signatures read from a module through glslang's AST: names, parameter names,
// types and qualifiers, so tests and `shadekit eval` never rely on hand-written lists.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/diagnostic.h"

namespace sk {

struct GlslType {
  char base = 'f';     // 'f' float, 'i' int, 'u' uint, 'b' bool
  int components = 1;  // 1..4 (vectors); matrices and structs are not supported here
  std::string glsl() const;  // "float", "vec3", "ivec2", ...
};

struct ParamSig {
  std::string name;
  GlslType type;
  bool out = false;  // out or inout
};

struct FunctionSig {
  std::string name;
  GlslType result;
  bool void_result = false;
  std::vector<ParamSig> params;
  bool supported = true;  // false when a parameter or the result is not float/int/vecN
  int input_components() const;
};

// Parses `#include "module"` + an empty main for target 450 and lists every function
// defined (module and its includes). Errors land in *diags.
std::vector<FunctionSig> read_signatures(const std::string& module,
                                         const std::vector<std::filesystem::path>& include_dirs,
                                         std::vector<Diagnostic>* diags);

// For commands that set N, L (and V) themselves (albedo, errmap): fn returns a float and takes
// vec3 N and L, optionally V, and otherwise float in-parameters, whose names go to *params in
// signature order. False with *error (one line, naming `command`) otherwise.
bool check_nlv_signature(const FunctionSig& fn, const std::string& command, std::vector<std::string>* params,
                         std::string* error);

// Every combination of one value from each list, the last list varying fastest.
std::vector<std::vector<double>> value_combinations(const std::vector<std::vector<double>>& lists);

}  // namespace sk
