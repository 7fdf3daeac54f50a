#include "sphere.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace engine {

Mesh make_sphere(int slices, int stacks, float radius) {
  constexpr float kPi = 3.14159265358979f;
  Mesh m;
  for (int i = 0; i <= stacks; ++i) {
    float theta = static_cast<float>(i) / static_cast<float>(stacks) * kPi;  // from -y up
    for (int j = 0; j <= slices; ++j) {
      float phi = static_cast<float>(j) / static_cast<float>(slices) * 2.0f * kPi;
      float x = -std::sin(theta) * std::cos(phi), y = -std::cos(theta), z = std::sin(theta) * std::sin(phi);
      m.positions.insert(m.positions.end(), {radius * x, radius * y, radius * z});
      m.normals.insert(m.normals.end(), {x, y, z});
    }
  }
  // Two counter-clockwise triangles per cell of the (slices + 1) x (stacks + 1) grid.
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      auto a = static_cast<std::uint32_t>(i * (slices + 1) + j), b = a + 1;
      auto d = a + static_cast<std::uint32_t>(slices + 1), e = d + 1;
      m.indices.insert(m.indices.end(), {a, b, e, a, e, d});
    }
  return m;
}

glm::mat3 Transforms::normal_matrix() const { return glm::inverseTranspose(glm::mat3(modelview)); }

Transforms preview_camera(const Mesh& mesh, float yaw_degrees, float pitch_degrees, float aspect) {
  // Fit: bounding-box centre at the origin, farthest vertex at distance 1.
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (std::size_t i = 0; i + 2 < mesh.positions.size(); i += 3) {
    glm::vec3 p(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  glm::vec3 c = 0.5f * (lo + hi);
  float r = 0;
  for (std::size_t i = 0; i + 2 < mesh.positions.size(); i += 3)
    r = std::max(r, glm::length(glm::vec3(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]) - c));
  float s = r > 0 ? 1.0f / r : 1.0f;
  glm::mat4 model = glm::translate(glm::scale(glm::mat4(1.0f), glm::vec3(s)), -c);

  const float distance = 3.2f;
  glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(pitch_degrees), glm::vec3(1, 0, 0)) *
                   glm::rotate(glm::mat4(1.0f), glm::radians(yaw_degrees), glm::vec3(0, 1, 0));
  glm::mat4 view = glm::lookAt(glm::vec3(0, 0, distance), glm::vec3(0), glm::vec3(0, 1, 0));
  Transforms t;
  t.modelview = view * turn * model;
  // Near and far hug the unit sphere: most of the depth buffer's precision on the mesh.
  t.projection = glm::perspective(glm::radians(40.0f), aspect, std::max(0.05f, distance - 1.5f), distance + 1.5f);
  return t;
}

}  // namespace engine
