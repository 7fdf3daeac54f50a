// The C++17 header of one program: for every target the stage sources as constexpr character
// arrays, the SPIR-V words, the std140 blocks as C++ structs with their layout explicit and
// checked (static_assert on sizeof and every offsetof against glslang's reflection), attribute
// locations, block bindings, the model selectors as scoped enums (with a name -> value table)
// and source(target, stage).
// It includes nothing but the standard library (docs/engine-outputs.md).
//
// One header per program rather than per package: an engine includes what it draws, an edit
// to one program's modules rebuilds the files that include that program's header only, and
// each header stays small enough to read.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "reflect/reflection.h"

namespace sk {

struct HeaderTarget {
  ProgramReflection reflection;
  std::string vertex, fragment;  // the sources as written
  std::vector<std::vector<std::uint32_t>> spirv, vulkan_spirv;  // per stage, or empty
};

struct HeaderInput {
  std::string program;   // "uber-oren-nayar-cook-torrance"
  std::string manifest;  // how the header names where it came from
  std::vector<HeaderTarget> targets;
};

// "uber-oren-nayar-cook-torrance" -> "uber_oren_nayar_cook_torrance" (the namespace).
std::string cpp_identifier(const std::string& program);
// "450" -> "glsl450", "100es" -> "glsl100es" (Target's enumerators and namespaces).
std::string cpp_target_name(const Target& t);

std::string cpp_header(const HeaderInput& in);

}  // namespace sk
