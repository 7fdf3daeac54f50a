// Defect for mirror_tangent: Ashikhmin-Shirley's frame built from the y axis instead of the
// lecture's x axis (sk_tangent_frame). The lobe's axes are then not those of the documented
// frame, and the mirror through the plane of N and t1 (or t2) changes the value.
#define PLANTED_FRAME(N, t1, t2) t1 = normalize(cross(N, vec3(0.0, 1.0, 0.0))); t2 = cross(N, t1)
#include "meta_bodies.glsl"
