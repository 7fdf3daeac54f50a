// Built-in meshes with normals and tangents: sphere, torus, plane (indexed triangles).
#pragma once
#include <cstdint>
#include <vector>

namespace sk {

struct Mesh {
  std::vector<float> positions;  // xyz per vertex
  std::vector<float> normals;    // xyz per vertex, unit
  std::vector<float> tangents;   // xyz per vertex, unit, along increasing u
  std::vector<std::uint32_t> indices;
  std::size_t vertex_count() const { return positions.size() / 3; }
};

Mesh make_sphere(int slices, int stacks, float radius = 1.0f);
Mesh make_torus(int slices, int rings, float major = 0.7f, float minor = 0.3f);
Mesh make_plane(int divisions, float size = 2.0f);

}  // namespace sk
