#include "reflect/std140.h"

#include <fmt/format.h>
#include <glslang/Include/Types.h>

#include <algorithm>

namespace sk {

namespace {

int round_up(int v, int a) { return (v + a - 1) / a * a; }

const char* scalar_name(glslang::TBasicType b) {
  switch (b) {
    case glslang::EbtFloat: return "float";
    case glslang::EbtInt: return "int";
    case glslang::EbtUint: return "uint";
    case glslang::EbtBool: return "bool";
    default: return nullptr;
  }
}

const char* vector_prefix(glslang::TBasicType b) {
  switch (b) {
    case glslang::EbtInt: return "ivec";
    case glslang::EbtUint: return "uvec";
    case glslang::EbtBool: return "bvec";
    default: return "vec";
  }
}

}  // namespace

std::string glsl_type_name(const glslang::TType& t) {
  if (t.isStruct()) return std::string(t.getTypeName().c_str());
  if (t.getBasicType() == glslang::EbtSampler) return std::string(t.getSampler().getString().c_str());
  if (t.isMatrix()) {
    int c = t.getMatrixCols(), r = t.getMatrixRows();
    return c == r ? fmt::format("mat{}", c) : fmt::format("mat{}x{}", c, r);
  }
  if (t.isVector()) return fmt::format("{}{}", vector_prefix(t.getBasicType()), t.getVectorSize());
  const char* s = scalar_name(t.getBasicType());
  return s ? s : std::string(t.getBasicTypeString().c_str());
}

std::optional<std::vector<LayoutType::Field>> std140_fields(const glslang::TType& block, std::string* error) {
  std::vector<LayoutType::Field> out;
  int cursor = 0;
  for (const auto& tl : *block.getStruct()) {
    const glslang::TType& ft = *tl.type;
    LayoutType::Field f;
    f.name = ft.getFieldName().c_str();
    if (ft.isArrayOfArrays()) {
      *error = fmt::format("'{}': arrays of arrays are not laid out", f.name);
      return std::nullopt;
    }
    auto elem = std140_layout(ft, error);
    if (!elem) return std::nullopt;
    f.type = std::move(*elem);
    int align = f.type.align, size = f.type.size;
    if (ft.isArray()) {
      // Rule 4 / 10: an array's stride is its element's size rounded up to the element's
      // alignment, itself rounded up to a vec4's.
      f.array_size = ft.getOuterArraySize();
      align = round_up(align, 16);
      f.array_stride = round_up(f.type.size, align);
      size = f.array_stride * f.array_size;
    }
    f.offset = round_up(cursor, align);
    cursor = f.offset + size;
    out.push_back(std::move(f));
  }
  return out;
}

std::optional<LayoutType> std140_layout(const glslang::TType& t, std::string* error) {
  LayoutType l;
  l.glsl = glsl_type_name(t);
  if (t.isStruct()) {
    l.kind = LayoutType::Kind::Struct;
    auto fields = std140_fields(t, error);
    if (!fields) return std::nullopt;
    l.fields = std::move(*fields);
    // Rule 9: a struct aligns as its most aligned member, rounded up to a vec4's, and its
    // size is padded to that alignment.
    int align = 16, end = 0;
    for (const auto& f : l.fields) {
      align = std::max(align, f.array_size ? round_up(f.type.align, 16) : f.type.align);
      end = f.offset + (f.array_size ? f.array_stride * f.array_size : f.type.size);
    }
    l.align = round_up(align, 16);
    l.size = round_up(end, l.align);
    return l;
  }
  const char* s = scalar_name(t.getBasicType());
  if (!s) {
    *error = fmt::format("'{}': type {} has no std140 layout here", t.getFieldName().c_str(), l.glsl);
    return std::nullopt;
  }
  l.scalar = s;
  if (t.isMatrix()) {
    // Rules 5 and 7: a column-major matrix is an array of column vectors, each at a vec4's
    // stride; row-major, an array of row vectors.
    const bool row_major = t.getQualifier().layoutMatrix == glslang::ElmRowMajor;
    l.kind = LayoutType::Kind::Matrix;
    l.columns = t.getMatrixCols();
    l.components = t.getMatrixRows();
    l.matrix_stride = 16;
    l.align = 16;
    l.size = 16 * (row_major ? l.components : l.columns);
  } else if (t.isVector()) {
    // Rules 2 and 3: vec2 aligns as 2 scalars, vec3 and vec4 as 4.
    l.kind = LayoutType::Kind::Vector;
    l.components = t.getVectorSize();
    l.size = 4 * l.components;
    l.align = l.components == 2 ? 8 : 16;
  } else {
    l.kind = LayoutType::Kind::Scalar;  // rule 1; a bool takes a uint's 4 bytes
    l.size = l.align = 4;
  }
  return l;
}

void std140_leaves(const std::vector<LayoutType::Field>& fields, const std::string& prefix, int base,
                   std::vector<std::pair<std::string, int>>* out) {
  for (const auto& f : fields) {
    const int at = base + f.offset;
    if (f.type.kind != LayoutType::Kind::Struct) {
      out->emplace_back(prefix + f.name + (f.array_size ? "[0]" : ""), at);
      continue;
    }
    if (!f.array_size) {
      std140_leaves(f.type.fields, prefix + f.name + ".", at, out);
      continue;
    }
    for (int i = 0; i < f.array_size; ++i)
      std140_leaves(f.type.fields, fmt::format("{}{}[{}].", prefix, f.name, i), at + i * f.array_stride, out);
  }
}

}  // namespace sk
