// The scene of `shadekit render`'s preview (docs/render.md, "Scene"): a 96 x 48 UV sphere fitted
// into the unit sphere, seen from (0, 0, 3.2) with a 40 degree perspective. Drawing the same
// geometry through the same matrices is what lets a test compare the engine's picture with
// `shadekit render` pixel by pixel.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace engine {

struct Mesh {
  std::vector<float> positions, normals;  // xyz per vertex
  std::vector<std::uint32_t> indices;     // triangles
};

// slices around y, stacks from the south pole up; positions on the sphere of `radius`.
Mesh make_sphere(int slices = 96, int stacks = 48, float radius = 1.0f);

struct Transforms {
  glm::mat4 modelview, projection;
  glm::mat4 mvp() const { return projection * modelview; }
  glm::mat3 normal_matrix() const;  // inverse transpose of the modelview's upper 3x3
};

// The mesh's bounding-box centre moved to the origin and its farthest vertex to distance 1,
// turned by yaw (about y) then pitch (about x), seen from (0, 0, 3.2).
Transforms preview_camera(const Mesh& mesh, float yaw_degrees, float pitch_degrees, float aspect);

}  // namespace engine
