// The version-neutral shaders of `shadekit albedo` (then generated per target like every
// test shader): a full-screen quad, and a fragment shader that integrates the function over
// the nodes of one rule (albedo/quadrature.h) for the case of its pixel.
#pragma once
#include <string>

#include "common/target.h"
#include "run/signature.h"

namespace sk::albedo {

struct ShaderSpec {
  std::string module;        // included: "shadekit/phong.glsl"
  const FunctionSig* fn = nullptr;
  Target target;
  int width = 1;             // texture and framebuffer row length
  int pixels = 0;            // cases x chunks: pixel i = row-major index i
  int chunks = 1;            // per case: pixel i integrates azimuthal nodes
  int per_chunk = 1;         //   [(i % chunks) * per_chunk, + per_chunk) of case i / chunks
  int case_textures = 1;     // sk_in0..: case c at texel c: (cos theta_v, sin theta_v, p0, p1), (p2, ...)
  int n_phi = 0, n_t = 0, n_u = 0;  // node counts; the node table is the last texture
  bool double_sum = true;    // accumulate in double (desktop GLSL >= 4.00)
};

// Azimuthal nodes per pixel: llvmpipe ends any loop after 65535 iterations per invocation
// (gallivm's loop limiter), so a pixel runs at most 32768 radial nodes; the rest of a case's
// azimuthal nodes go to further pixels, summed on the CPU in double.
int nodes_per_chunk(int n_t, int n_u, int n_phi);

const char* vertex_source();
// Output per pixel: (sum as float, the rest of the double sum, sum of |terms|, nodes evaluated).
// A NaN or Inf term makes the sum NaN or Inf.
std::string fragment_source(const ShaderSpec& s);

}  // namespace sk::albedo
