// The std140 layout of a glslang type (OpenGL 4.5 spec, section 7.6.2.2, rules 1-9): the
// type tree the C++ header mirrors. Offsets computed here are checked against glslang's own
// reflection for every member (reflect_program) and, in the tests, against Mesa's.
#pragma once
#include <optional>
#include <string>

#include "reflect/reflection.h"

namespace glslang {
class TType;
}

namespace sk {

// The GLSL spelling of a type without its array part: "vec3", "mat4", "sampler2D", or the
// struct's name.
std::string glsl_type_name(const glslang::TType& t);

// The layout of t's element type (t's array part ignored). nullopt with *error for what
// std140 blocks of this package never hold (arrays of arrays, doubles, opaque types).
std::optional<LayoutType> std140_layout(const glslang::TType& t, std::string* error);

// The fields of a block or struct type laid out from offset 0.
std::optional<std::vector<LayoutType::Field>> std140_fields(const glslang::TType& block, std::string* error);

// Every leaf of a laid-out field list under GL's names ("a[1].b", "c[0]" for an array of a
// basic type) with its offset from base.
void std140_leaves(const std::vector<LayoutType::Field>& fields, const std::string& prefix, int base,
                   std::vector<std::pair<std::string, int>>* out);

}  // namespace sk
