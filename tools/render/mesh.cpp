#include "render/mesh.h"

#include <cmath>

namespace sk {

namespace {

constexpr float kPi = 3.14159265358979f;

void push3(std::vector<float>& v, float x, float y, float z) {
  v.push_back(x);
  v.push_back(y);
  v.push_back(z);
}

// Two triangles per cell of a (cols+1) x (rows+1) vertex grid.
void grid_indices(Mesh& m, int cols, int rows) {
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      std::uint32_t a = static_cast<std::uint32_t>(r * (cols + 1) + c), b = a + 1;
      std::uint32_t d = a + static_cast<std::uint32_t>(cols + 1), e = d + 1;
      m.indices.insert(m.indices.end(), {a, b, e, a, e, d});
    }
}

}  // namespace

Mesh make_sphere(int slices, int stacks, float radius) {
  Mesh m;
  for (int i = 0; i <= stacks; ++i) {
    float v = static_cast<float>(i) / static_cast<float>(stacks);
    float theta = v * kPi;  // from the south pole (-y) up
    for (int j = 0; j <= slices; ++j) {
      float u = static_cast<float>(j) / static_cast<float>(slices);
      float phi = u * 2.0f * kPi;
      float x = -std::sin(theta) * std::cos(phi), y = -std::cos(theta), z = std::sin(theta) * std::sin(phi);
      push3(m.positions, radius * x, radius * y, radius * z);
      push3(m.normals, x, y, z);
      push3(m.tangents, std::sin(phi), 0.0f, std::cos(phi));
    }
  }
  grid_indices(m, slices, stacks);
  return m;
}

Mesh make_torus(int slices, int rings, float major, float minor) {
  Mesh m;
  for (int i = 0; i <= rings; ++i) {
    float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(rings);
    for (int j = 0; j <= slices; ++j) {
      float b = 2.0f * kPi * static_cast<float>(j) / static_cast<float>(slices);
      float cx = std::cos(a), cz = std::sin(a);
      float nx = std::cos(b) * cx, ny = std::sin(b), nz = std::cos(b) * cz;
      push3(m.positions, major * cx + minor * nx, minor * ny, major * cz + minor * nz);
      push3(m.normals, nx, ny, nz);
      push3(m.tangents, -cz, 0.0f, cx);
    }
  }
  grid_indices(m, slices, rings);
  return m;
}

Mesh make_plane(int divisions, float size) {
  Mesh m;
  for (int i = 0; i <= divisions; ++i)
    for (int j = 0; j <= divisions; ++j) {
      float x = size * (static_cast<float>(j) / static_cast<float>(divisions) - 0.5f);
      float y = size * (static_cast<float>(i) / static_cast<float>(divisions) - 0.5f);
      push3(m.positions, x, y, 0.0f);
      push3(m.normals, 0.0f, 0.0f, 1.0f);
      push3(m.tangents, 1.0f, 0.0f, 0.0f);
    }
  grid_indices(m, divisions, divisions);
  return m;
}

}  // namespace sk
