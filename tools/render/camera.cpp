#include "render/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace sk {

glm::mat4 fit_model(const Mesh& mesh) {
  if (mesh.positions.empty()) return glm::mat4(1.0f);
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
  return glm::translate(glm::scale(glm::mat4(1.0f), glm::vec3(s)), -c);
}

void set_camera(ShadingState& state, const Camera& cam, const glm::mat4& model, float aspect) {
  glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(cam.pitch_degrees), glm::vec3(1, 0, 0)) *
                   glm::rotate(glm::mat4(1.0f), glm::radians(cam.yaw_degrees), glm::vec3(0, 1, 0));
  glm::mat4 view = glm::lookAt(glm::vec3(0, 0, cam.distance), glm::vec3(0), glm::vec3(0, 1, 0));
  state.modelview = view * turn * model;
  float near_plane = std::max(0.05f, cam.distance - 1.5f), far_plane = cam.distance + 1.5f;
  state.projection = glm::perspective(glm::radians(cam.fov_degrees), aspect, near_plane, far_plane);
}

}  // namespace sk
