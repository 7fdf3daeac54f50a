// The preview camera (GLM): the mesh fitted into the unit sphere at the origin, turned by
// yaw/pitch, seen from (0, 0, distance) looking at the origin with y up, perspective
// projection. The modelview and projection go into a ShadingState, which derives the normal
// matrix (inverse transpose of the modelview's 3x3) for the core variants; the fixed pipeline
// derives the same one for 1.20.
#pragma once
#include <glm/glm.hpp>

#include "render/mesh.h"
#include "render/shading_state.h"

namespace sk {

struct Camera {
  float distance = 3.2f;      // eye to origin
  float fov_degrees = 40.0f;  // vertical field of view
  float yaw_degrees = 0.0f;   // about y, then
  float pitch_degrees = 0.0f; // about x (positive tips the top towards the viewer)
};

// Translation and uniform scale that put the mesh's bounding box centre at the origin and its
// farthest vertex at distance 1. Identity for an empty mesh.
glm::mat4 fit_model(const Mesh& mesh);

// The model turned by the camera's yaw and pitch, then the view and a perspective projection
// for the aspect ratio width/height.
void set_camera(ShadingState& state, const Camera& cam, const glm::mat4& model, float aspect);

}  // namespace sk
