// The std140 blocks of one target as C++ structs: every member at its std140 offset with the
// padding written out, each struct's size padded to its alignment, then static_asserts that
// tie sizeof and every offsetof to the offsets glslang reflected.
#include <fmt/format.h>

#include <map>
#include <set>

#include "header/cpp_header.h"
#include "header/cpp_structs.h"

namespace sk {

namespace {

int round_up(int v, int a) { return (v + a - 1) / a * a; }

std::string ctype(const LayoutType& t) {
  if (t.kind == LayoutType::Kind::Struct) return t.glsl;
  if (t.scalar == "int") return "std::int32_t";
  if (t.scalar == "uint" || t.scalar == "bool") return "std::uint32_t";  // std140 bool: 4 bytes
  return "float";
}

// The array part of a field's C++ declaration; the element layout in a comment.
std::string dims(const LayoutType::Field& f, std::string* note) {
  const LayoutType& t = f.type;
  std::string d;
  if (f.array_size) {
    d = fmt::format("[{}]", f.array_size);
    // Arrays of scalars, vec2 and vec3 keep a vec4's stride (rule 4): each element sits in
    // the first components of a 4-wide row.
    if ((t.kind == LayoutType::Kind::Scalar || t.kind == LayoutType::Kind::Vector) && t.components < 4) {
      *note = fmt::format("  // {}[i] in {}[i][0..{}]", t.glsl, f.name, t.components - 1);
      return d + "[4]";
    }
  }
  if (t.kind == LayoutType::Kind::Vector) d += fmt::format("[{}]", t.components);
  if (t.kind == LayoutType::Kind::Matrix) {
    d += fmt::format("[{}][4]", t.size / 16);
    *note = fmt::format("  // {}: {} {} of 4 floats (std140 stride 16){}", t.glsl, t.size / 16,
                        t.size / 16 == t.columns ? "columns" : "rows",
                        t.components < 4 ? fmt::format(", the first {} used", t.components) : "");
  }
  return d;
}

class Emitter {
 public:
  explicit Emitter(std::string indent) : in_(std::move(indent)) {}

  void type(const LayoutType& t) {  // nested structs first, each once
    if (t.kind != LayoutType::Kind::Struct || !done_.insert(t.glsl).second) return;
    for (const auto& f : t.fields) type(f.type);
    body(t.glsl, t.fields, t.size, fmt::format("std140 struct {}: {} bytes", t.glsl, t.size));
  }

  void block(const ReflectedBlock& b) {
    for (const auto& f : b.layout) type(f.type);
    int end = 0;
    for (const auto& f : b.layout)
      end = f.offset + (f.array_size ? f.array_stride * f.array_size : f.type.size);
    const int size = round_up(std::max(end, b.buffer_size), 16);
    body(b.name, b.layout, size,
         fmt::format("uniform block {}, binding {}{}: {} bytes (glslang: {})", b.name, b.binding,
                     b.binding_in_source ? " (in the source)" : " (set it with glUniformBlockBinding)", size, b.size));
  }

  std::string text() const { return out_; }

 private:
  void body(const std::string& name, const std::vector<LayoutType::Field>& fields, int size,
            const std::string& what) {
    out_ += fmt::format("{}// {}.\n{}struct alignas(16) {} {{\n", in_, what, in_, name);
    int cursor = 0, pad = 0;
    for (const auto& f : fields) {
      if (f.offset > cursor) out_ += fmt::format("{}  std::uint8_t pad{}_[{}];\n", in_, pad++, f.offset - cursor);
      std::string note;
      std::string d = dims(f, &note);
      out_ += fmt::format("{}  {} {}{};{}\n", in_, ctype(f.type), f.name, d, note);
      cursor = f.offset + (f.array_size ? f.array_stride * f.array_size : f.type.size);
    }
    if (size > cursor) out_ += fmt::format("{}  std::uint8_t pad{}_[{}];\n", in_, pad, size - cursor);
    out_ += fmt::format("{}}};\n", in_);
    out_ += fmt::format("{}static_assert(sizeof({}) == {}, \"std140 size of {}\");\n", in_, name, size, name);
  }

  std::string in_, out_;
  std::set<std::string> done_;
};

// (GL name, C++ offset expression) of every leaf, in the order std140_leaves gives them.
void leaf_exprs(const std::vector<LayoutType::Field>& fields, const std::string& owner, const std::string& prefix,
                const std::string& base, std::vector<std::pair<std::string, std::string>>* out) {
  for (const auto& f : fields) {
    std::string at = fmt::format("{}offsetof({}, {})", base, owner, f.name);
    if (f.type.kind != LayoutType::Kind::Struct) {
      out->emplace_back(prefix + f.name + (f.array_size ? "[0]" : ""), at);
    } else if (!f.array_size) {
      leaf_exprs(f.type.fields, f.type.glsl, prefix + f.name + ".", at + " + ", out);
    } else {
      for (int i = 0; i < f.array_size; ++i)
        leaf_exprs(f.type.fields, f.type.glsl, fmt::format("{}{}[{}].", prefix, f.name, i),
                   fmt::format("{} + {} * sizeof({}) + ", at, i, f.type.glsl), out);
    }
  }
}

}  // namespace

std::string cpp_block_structs(const std::vector<ReflectedBlock>& blocks, const std::string& indent) {
  Emitter e(indent);
  for (const auto& b : blocks) e.block(b);
  std::string out = e.text();
  for (const auto& b : blocks) {
    std::vector<std::pair<std::string, std::string>> leaves;
    leaf_exprs(b.layout, b.name, "", "", &leaves);
    std::map<std::string, int> reflected;
    for (const auto& m : b.members) reflected[m.name] = m.offset;
    out += fmt::format("{}// Every member of {}: its GL name and its offset in the struct, each checked\n"
                       "{}// against glslang's reflection of the linked program.\n",
                       indent, b.name, indent);
    for (const auto& [name, expr] : leaves) {
      auto it = reflected.find(name);
      if (it == reflected.end()) continue;  // reflect_program already made sure none is missing
      out += fmt::format("{}static_assert({} == {}, \"{}\");\n", indent, expr, it->second, name);
    }
    out += fmt::format("{}inline constexpr BlockMember {}_members[] = {{\n", indent, b.name);
    for (const auto& [name, expr] : leaves) out += fmt::format("{}    {{\"{}\", {}}},\n", indent, name, expr);
    out += fmt::format("{}}};\n", indent);
  }
  out += fmt::format("{}// The blocks, for code that handles any program's blocks alike.\n", indent);
  out += fmt::format("{}inline constexpr std::array<BlockInfo, {}> blocks = {{{{\n", indent, blocks.size());
  for (const auto& b : blocks)
    out += fmt::format("{}    {{\"{}\", binding::{}, sizeof({}), {}_members, std::size({}_members)}},\n", indent, b.name,
                       b.name, b.name, b.name, b.name);
  out += fmt::format("{}}}}};\n", indent);
  return out;
}

}  // namespace sk
