// Reflection of one linked program for one target, from glslang: what an engine binds
// (attributes, varyings, outputs, loose uniforms, std140 blocks with every member's offset,
// samplers, the model selectors and their named values). Written as
// <target>/<program>.reflect.json (docs/reflection.md) and turned into the C++ header.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/target.h"
#include "validate/glslang_check.h"

namespace sk {

// A std140 type as laid out in a block: the tree the C++ header mirrors.
struct LayoutType {
  enum class Kind { Scalar, Vector, Matrix, Struct } kind = Kind::Scalar;
  std::string glsl;    // "float", "vec3", "mat3", or the struct's name
  std::string scalar;  // "float", "int", "uint", "bool" (Scalar, Vector, Matrix)
  int components = 1;  // vector size; a matrix's rows
  int columns = 0;     // Matrix only
  int size = 0, align = 0;  // bytes, std140 (OpenGL 4.5 spec, section 7.6.2.2)
  int matrix_stride = 0;
  struct Field;
  std::vector<Field> fields;  // Struct only
};

struct LayoutType::Field {
  std::string name;
  LayoutType type;
  int array_size = 0;  // 0: not an array
  int offset = 0;      // from the start of the enclosing block or struct
  int array_stride = 0;
};

struct ReflectedMember {  // one leaf of a block, as GL names it ("sk_LightSource[1].diffuse")
  std::string name, type;
  int offset = 0;
  int size = 0;        // bytes it occupies under std140 (an array: stride x elements)
  int array_size = 1;  // elements (GL_UNIFORM_SIZE)
  int array_stride = 0, matrix_stride = 0;
  bool row_major = false;
};

struct ReflectedBlock {
  std::string name;
  int binding = 0;               // the package's (common/uniform_blocks.h) or the source's
  bool binding_in_source = false;  // layout(binding = N) written (4.20+, ES 3.10+)
  int size = 0;         // bytes up to the end of the last member (glslang's block size)
  int buffer_size = 0;  // size rounded up to a vec4, as std140 pads a struct (rule 9): what to
                        // allocate; Mesa's GL_UNIFORM_BLOCK_DATA_SIZE, and sizeof the C++ struct
  std::vector<std::string> stages;
  std::vector<ReflectedMember> members;  // by offset
  std::vector<LayoutType::Field> layout;  // the block's top-level members as a type tree
};

struct ReflectedVariable {
  std::string name, type;
  int array_size = 1;
  std::optional<int> location;  // where the source gives it
};

struct ReflectedVarying {
  std::string name, type;
  int array_size = 1;
  bool read_by_fragment = false;  // false: written by the vertex stage only
};

struct Selector {  // a uniform that picks a model at run time, with its named values
  std::string uniform;
  std::vector<std::pair<std::string, int>> values;  // ("lambert", 0), ...
};

struct ProgramReflection {
  std::string program;
  Target target;
  std::string version_line;
  std::vector<ReflectedVariable> attributes, outputs, uniforms, samplers;
  std::vector<ReflectedVarying> varyings;
  std::vector<ReflectedBlock> blocks;
  std::vector<Selector> selectors;
  std::vector<std::pair<std::string, std::string>> defines;  // what the program was built with
  std::string glslang, mesa;  // the validators' versions ("" for Mesa when it did not run)
};

struct ReflectInput {
  std::string program;
  Target target;
  std::vector<StageText> stages;  // vertex, fragment
  std::vector<std::pair<std::string, std::string>> defines;
  // Object-like macros of the fragment stage (Variant::macros): the selectors' named values.
  std::vector<std::pair<std::string, std::string>> macros;
};

// Reflects a program that glslang accepts; nullopt with *error otherwise.
std::optional<ProgramReflection> reflect_program(const ReflectInput& in, std::string* error);

// The JSON of docs/reflection.md (schema: docs/reflection.schema.json).
std::string reflection_json(const ProgramReflection& r);

}  // namespace sk
