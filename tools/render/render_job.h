// Runs the draws of one `shadekit render` (one image, or every cell of a contact sheet) in a
// forked child that creates the GL context, under a watchdog, as tools/run/gpu_batch does: a
// shader that never terminates, or a driver that crashes, costs a message and an exit code,
// never a hung or dead shadekit. The parent prepares the shader texts; the child links the
// program, checks every named uniform against the program's active uniforms (type and arity
// from glGetActiveUniform, which is authoritative for the driver that draws), draws each
// frame and passes the float images back through shared memory.
#pragma once
#include <string>
#include <vector>

#include "gl/context.h"
#include "render/draw.h"
#include "render/mesh.h"
#include "render/render_config.h"
#include "render/shading_state.h"

namespace sk {

struct RenderFrame {
  ShadingState state;               // light, material, matrices
  std::vector<UniformArg> uniforms; // checked and set by name; a later one wins
};

struct RenderJob {
  std::string vertex, fragment;  // complete shader texts
  bool legacy_builtins = false;  // the variant reads gl_LightSource & co (1.20, compat)
  Mesh mesh;
  RenderTarget target;
  std::vector<RenderFrame> frames;
  gl::ContextRequest context;
  double timeout_seconds = 60;   // per frame
  bool isolate = true;           // false: draw in this process (tests, debugging)
};

enum class RenderStatus {
  Ok,
  NoContext,    // no GL context could be created (exit 2)
  BadUniform,   // unknown uniform, wrong type or arity (exit 2)
  Failed,       // link/compile/GL error, NaN in the image, crash (exit 1)
  TimedOut,     // the watchdog killed the draw (exit 1)
};

struct RenderResult {
  RenderStatus status = RenderStatus::Failed;
  std::string message;
  std::string renderer;
  std::vector<Image> images;  // one per frame when Ok
};

// Defaults set when the program has the uniform and the caller does not name it:
// sk_roughness 0.3, sk_F0 -1 (F0 = M_s, the notes' binding), sk_nu = sk_nv = 100,
// sk_specular_model 2 (Blinn-Phong). Exposed for the docs and the tests.
const std::vector<UniformArg>& default_uniforms();

RenderResult run_render(const RenderJob& job);

// "N pixels are NaN (first at x, y from the top-left)" or "" when none is.
std::string describe_nan(const Image& img);

}  // namespace sk
