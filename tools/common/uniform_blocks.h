// The package's vertex inputs and std140 uniform blocks and their binding points: one table for the prelude that
// declares them, the render code that fills them, and the header and reflection that hand
// them to engines. A binding is written into the source where the version allows it
// (Target::block_binding()); below that, engines call glUniformBlockBinding with these numbers.
#pragma once
#include <string_view>

namespace sk {

struct UniformBlockInfo {
  std::string_view name;  // the block name (glGetUniformBlockIndex)
  int binding;
  std::string_view holds;
};

inline constexpr UniformBlockInfo kUniformBlocks[] = {
    {"sk_LightBlock", 0, "sk_LightSource[SK_MAX_LIGHTS] (gl_LightSource's fields)"},
    {"sk_MaterialBlock", 1, "sk_FrontMaterial, sk_LightModel"},
    {"sk_TransformBlock", 2, "the modelview, projection, modelview-projection and normal matrices"},
    {"sk_ParamBlock", 3, "the package's own uniforms: model selectors, roughness, F0, nu, nv"},
};

// The package's binding for a block name; -1 for a block the package does not declare.
inline int package_block_binding(std::string_view name) {
  for (const auto& b : kUniformBlocks)
    if (b.name == name) return b.binding;
  return -1;
}

// The vertex inputs of targets without built-in ones, at these locations: written in the
// source where the version allows it (Target::explicit_locations()), else for
// glBindAttribLocation.
struct AttributeInfo {
  std::string_view type, name;
  int location;
};

inline constexpr AttributeInfo kAttributes[] = {
    {"vec4", "sk_Vertex", 0}, {"vec3", "sk_Normal", 1}, {"vec4", "sk_MultiTexCoord0", 2}};

inline int package_attribute_location(std::string_view name) {
  for (const auto& a : kAttributes)
    if (a.name == name) return a.location;
  return -1;
}

}  // namespace sk
