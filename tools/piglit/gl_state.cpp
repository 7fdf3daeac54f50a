// Fixed-function state and texture commands of .shader_test files, as piglit's
// shader_runner and its utility library (piglit-util-gl.c) set them: ortho and frustum
// projections, enable/disable, user clip planes, shade model, hints, the current color, and
// the generated textures (rgbw quadrants, an r/g/b/w miptree, a checkerboard, depth ramps
// for the shadow samplers) with their parameters.
#include <fmt/format.h>

#include <cstring>

#include "piglit/gl_state.h"

namespace sk::piglit::detail {

namespace {

constexpr GLenum kClipPlane0 = 0x3000, kMaxClipPlanes = 0x0D32, kTexture1D = 0x0DE0, kTexture3D = 0x806F;
constexpr GLenum kWrapR = 0x8072, kLodBias = 0x8501;
constexpr GLenum kDepthComponent = 0x1902, kCompareMode = 0x884C, kCompareRefToTexture = 0x884E;
constexpr GLenum kCompareFunc = 0x884D, kClampToBorder = 0x812D, kBorderColor = 0x1004;
constexpr GLenum kSmooth = 0x1D01, kDontCare = 0x1100;
constexpr GLenum kCaps[] = {0x8643 /* VERTEX_PROGRAM_TWO_SIDE */, 0x8642 /* PROGRAM_POINT_SIZE */,
                            0x864F /* DEPTH_CLAMP */, GL_DEPTH_TEST};
constexpr GLenum kHintTargets[] = {0x0C52, 0x0C53, 0x84EF, 0x8B8B};

using ClipPlaneFn = void (*)(GLenum, const double*);
using HintFn = void (*)(GLenum, GLenum);
using Color4fvFn = void (*)(const float*);
using TexImage1DFn = void (*)(GLenum, GLint, GLint, GLsizei, GLint, GLenum, GLenum, const void*);
using TexImage3DFn = void (*)(GLenum, GLint, GLint, GLsizei, GLsizei, GLsizei, GLint, GLenum, GLenum,
                              const void*);
using TexParameterfvFn = void (*)(GLenum, GLenum, const float*);
using TexParameterfFn = void (*)(GLenum, GLenum, float);

template <typename Fn>
Fn proc(gl::Context& ctx, const char* name) {
  return reinterpret_cast<Fn>(get_proc(ctx.backend(), name));
}

bool fixed_function(gl::Context& ctx) {
  const gl::Functions& g = ctx.gl();
  return ctx.profile() == gl::Profile::Compatibility && g.MatrixMode && g.LoadMatrixf;
}

void load_projection(const gl::Functions& g, const float m[16]) {
  g.MatrixMode(GL_PROJECTION);
  g.LoadMatrixf(m);
  g.MatrixMode(GL_MODELVIEW);
  g.LoadIdentity();
}

}  // namespace

void reset_fixed_state(gl::Context& ctx) {
  const gl::Functions& g = ctx.gl();
  for (GLenum cap : kCaps) g.Disable(cap);
  if (!fixed_function(ctx)) return;
  GLint planes = 0;
  g.GetIntegerv(kMaxClipPlanes, &planes);
  auto clip = proc<ClipPlaneFn>(ctx, "glClipPlane");
  const double zero[4] = {0, 0, 0, 0};  // the initial plane equations
  for (GLint k = 0; k < planes && k < 8; ++k) {
    g.Disable(kClipPlane0 + static_cast<GLenum>(k));
    if (clip) clip(kClipPlane0 + static_cast<GLenum>(k), zero);
  }
  if (g.ShadeModel) g.ShadeModel(kSmooth);
  const float white[4] = {1, 1, 1, 1};
  if (auto color = proc<Color4fvFn>(ctx, "glColor4fv")) color(white);
  if (auto hint = proc<HintFn>(ctx, "glHint"))
    for (GLenum t : kHintTargets) hint(t, kDontCare);
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  load_projection(g, identity);
  for (int k = 0; k < 16 && g.GetError() != GL_NO_ERROR; ++k) {
  }
}

Step apply_state(const Command& c, gl::Context& ctx, int width, int height) {
  const gl::Functions& g = ctx.gl();
  bool ff = fixed_function(ctx);
  switch (c.kind) {
    case CmdKind::Ortho: {  // glOrtho(l, r, b, t, -1, 1); no numbers: window coordinates
      if (!ff) return Step::skipped("'ortho' needs the compatibility profile");
      float l = 0, r = static_cast<float>(width), b = 0, t = static_cast<float>(height);
      if (c.f.size() == 4) { l = c.f[0]; r = c.f[1]; b = c.f[2]; t = c.f[3]; }
      const float m[16] = {2 / (r - l), 0, 0, 0, 0, 2 / (t - b), 0, 0, 0, 0, -1, 0,
                           -(r + l) / (r - l), -(t + b) / (t - b), 0, 1};
      load_projection(g, m);
      return {};
    }
    case CmdKind::Frustum: {  // glFrustum(l, r, b, t, n, f)
      if (!ff) return Step::skipped("'frustum' needs the compatibility profile");
      double l = c.f[0], r = c.f[1], b = c.f[2], t = c.f[3], n = c.f[4], f = c.f[5];
      const double m[16] = {2 * n / (r - l), 0, 0, 0, 0, 2 * n / (t - b), 0, 0,
                            (r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1,
                            0, 0, -2 * f * n / (f - n), 0};
      float mf[16];
      for (int k = 0; k < 16; ++k) mf[k] = static_cast<float>(m[k]);
      load_projection(g, mf);
      return {};
    }
    case CmdKind::Enable:
    case CmdKind::Disable:
      if (c.cap >= kClipPlane0 && c.cap < kClipPlane0 + 8 && !ff)
        return Step::skipped("user clip planes need the compatibility profile");
      (c.kind == CmdKind::Enable ? g.Enable : g.Disable)(c.cap);
      return {};
    case CmdKind::ClipPlane: {
      auto clip = proc<ClipPlaneFn>(ctx, "glClipPlane");
      if (!ff || !clip) return Step::skipped("'clip plane' needs the compatibility profile");
      GLint planes = 0;
      g.GetIntegerv(kMaxClipPlanes, &planes);
      if (c.i[0] < 0 || c.i[0] >= planes) return Step::failed(fmt::format("clip plane id {} out of range", c.i[0]));
      clip(kClipPlane0 + static_cast<GLenum>(c.i[0]), c.d.data());
      return {};
    }
    case CmdKind::ShadeModel:
      if (!ff || !g.ShadeModel) return Step::skipped("'shade model' needs the compatibility profile");
      g.ShadeModel(static_cast<GLenum>(c.i[0]));
      return {};
    case CmdKind::Hint:
      if (auto hint = proc<HintFn>(ctx, "glHint")) hint(static_cast<GLenum>(c.i[0]), static_cast<GLenum>(c.i[1]));
      return {};
    case CmdKind::Color: {
      auto color = proc<Color4fvFn>(ctx, "glColor4fv");
      if (!ff || !color) return Step::skipped("'color' needs the compatibility profile");
      color(c.f.data());
      return {};
    }
    default: return Step::failed("not a state command: " + c.text);
  }
}

TextureSet::~TextureSet() {
  const gl::Functions& g = ctx_.gl();
  for (GLuint unit : units_) {
    g.ActiveTexture(GL_TEXTURE0 + unit);
    g.BindTexture(GL_TEXTURE_2D, 0);
    g.BindTexture(kTexture1D, 0);
    g.BindTexture(kTexture3D, 0);
  }
  g.ActiveTexture(GL_TEXTURE0);
  if (!names_.empty()) g.DeleteTextures(static_cast<GLsizei>(names_.size()), names_.data());
}

Step TextureSet::make(const Command& c) {
  const gl::Functions& g = ctx_.gl();
  int unit = static_cast<int>(c.i[0]), w = static_cast<int>(c.i[1]), h = static_cast<int>(c.i[2]);
  GLint units = 0;
  g.GetIntegerv(0x8B4D /* MAX_COMBINED_TEXTURE_IMAGE_UNITS */, &units);
  if (unit < 0 || unit >= units || unit >= 32) return Step::failed(fmt::format("Invalid texture index {}", unit));
  if (w <= 0 || h <= 0 || w > 8192 || h > 8192) return Step::failed(fmt::format("bad texture size {}x{}", w, h));
  bool one_d = c.tex == TexKind::Shadow1D || c.tex == TexKind::Rgbw1D, three_d = c.tex == TexKind::Rgbw3D;
  GLenum target = one_d ? kTexture1D : three_d ? kTexture3D : GL_TEXTURE_2D;
  auto image_1d = proc<TexImage1DFn>(ctx_, "glTexImage1D");
  auto image_3d = proc<TexImage3DFn>(ctx_, "glTexImage3D");
  if ((one_d && !image_1d) || (three_d && !image_3d)) return Step::skipped("1D or 3D textures unavailable");
  GLuint tex = 0;
  g.ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  g.GenTextures(1, &tex);
  names_.push_back(tex);
  units_.push_back(static_cast<GLuint>(unit));
  g.BindTexture(target, tex);
  auto param = [&](GLenum p, GLint v) { g.TexParameteri(target, p, v); };
  std::vector<float> data;
  auto fill = [&](int tw, int th, auto color_of) {
    data.assign(static_cast<std::size_t>(tw) * th * 4, 0.0f);
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x) std::memcpy(&data[(static_cast<std::size_t>(y) * tw + x) * 4], color_of(x, y), 16);
  };
  static const float red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1}, blue[4] = {0, 0, 1, 1},
                     white[4] = {1, 1, 1, 1};
  switch (c.tex) {
    case TexKind::Rgbw:  // piglit_rgbw_texture(GL_RGBA, w, h, no mipmaps, alpha 1)
      param(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      param(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      param(GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      param(GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      fill(w, h, [&](int x, int y) {
        return x < w / 2 && y < h / 2 ? red : y < h / 2 ? green : x < w / 2 ? blue : white;
      });
      g.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_FLOAT, data.data());
      break;
    case TexKind::Rgbw1D:    // piglit_rgbw_texture_1d: texels red, green, blue, white
    case TexKind::Rgbw3D: {  // piglit_rgbw_texture_3d: 2x2x2, r g b w, yellow magenta cyan black
      static const float img[32] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1,
                                    1, 1, 0, 1, 1, 0, 1, 1, 0, 1, 1, 1, 0, 0, 0, 1};
      param(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      param(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      if (three_d) param(kWrapR, GL_CLAMP_TO_EDGE);
      param(GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      param(GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      if (three_d) image_3d(kTexture3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_FLOAT, img);
      else image_1d(kTexture1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_FLOAT, img);
      break;
    }
    case TexKind::Miptree: {  // piglit_miptree_texture: 8x8, levels red, green, blue, white
      param(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      param(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      param(GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      param(GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
      const float* wheel[4] = {red, green, blue, white};
      for (int level = 0; level < 4; ++level) {
        int s = 8 >> level;
        fill(s, s, [&](int, int) { return wheel[level]; });
        g.TexImage2D(GL_TEXTURE_2D, level, GL_RGBA, s, s, 0, GL_RGBA, GL_FLOAT, data.data());
      }
      break;
    }
    case TexKind::Checkerboard: {  // piglit_checkerboard_texture: squares of w/2 x h/2
      param(GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      param(GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      param(GL_TEXTURE_WRAP_S, static_cast<GLint>(kClampToBorder));
      param(GL_TEXTURE_WRAP_T, static_cast<GLint>(kClampToBorder));
      if (auto fv = proc<TexParameterfvFn>(ctx_, "glTexParameterfv")) fv(GL_TEXTURE_2D, kBorderColor, red);
      const float* black_c = c.f.data();
      const float* white_c = c.f.data() + 4;
      int sw = std::max(w / 2, 1), sh = std::max(h / 2, 1);
      fill(w, h, [&](int x, int y) { return ((y / sh) & 1) == ((x / sw) & 1) ? black_c : white_c; });
      g.TexImage2D(GL_TEXTURE_2D, static_cast<GLint>(c.i[3]), GL_RGBA, w, h, 0, GL_RGBA, GL_FLOAT, data.data());
      break;
    }
    case TexKind::Shadow2D:
    case TexKind::Shadow1D: {  // piglit_depth_texture: depth x / (w - 1); compare GREATER
      param(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      param(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      param(GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      param(GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      std::vector<float> depth(static_cast<std::size_t>(w) * h);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) depth[static_cast<std::size_t>(y) * w + x] = static_cast<float>(x) / static_cast<float>(w - 1);
      if (one_d) image_1d(kTexture1D, 0, static_cast<GLint>(kDepthComponent), w, 0, kDepthComponent, GL_FLOAT, depth.data());
      else g.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(kDepthComponent), w, h, 0, kDepthComponent, GL_FLOAT, depth.data());
      param(kCompareMode, static_cast<GLint>(kCompareRefToTexture));
      param(kCompareFunc, GL_GREATER);
      break;
    }
  }
  if (GLenum e = g.GetError(); e != GL_NO_ERROR)
    return Step::failed(fmt::format("GL error 0x{:x} making the texture of '{}'", e, c.text));
  return {};
}

Step TextureSet::parameter(const Command& c) {
  const gl::Functions& g = ctx_.gl();
  if (c.pname == kLodBias) {
    auto fn = proc<TexParameterfFn>(ctx_, "glTexParameterf");
    if (!fn || ctx_.profile() == gl::Profile::ES) return Step::skipped("lod_bias feature is only available in desktop GL");
    fn(c.target, c.pname, c.f[0]);
  } else {
    g.TexParameteri(c.target, c.pname, static_cast<GLint>(c.i[0]));
  }
  if (GLenum e = g.GetError(); e != GL_NO_ERROR)
    return Step::failed(fmt::format("GL error 0x{:x} at '{}'", e, c.text));
  return {};
}

}  // namespace sk::piglit::detail
