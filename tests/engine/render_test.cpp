// A block-mode program renders the same image, exactly, on llvmpipe, as the loose-uniform one:
// with its blocks filled by name through Mesa's introspection, and with them uploaded from
// the generated C++ structs (typed member access, glBufferData, glBindBufferBase at the
// header's bindings, glUniformBlockBinding where the source has none).
#include <fmt/format.h>

#include <glm/gtc/matrix_inverse.hpp>
#include <type_traits>

#include "engine_util.h"
#include "headers.h"
#include "render/mesh.h"
#include "validate/glslang_check.h"

namespace sk::engine_test {
namespace {

void copy4(float (&dst)[4], const glm::vec4& v) {
  for (int i = 0; i < 4; ++i) dst[i] = v[i];
}

template <class B>
void fill_light_block(B& b, const ShadingState& s) {
  for (std::size_t i = 0; i < s.lights.size() && i < std::size(b.sk_LightSource); ++i) {
    auto& L = b.sk_LightSource[i];
    copy4(L.ambient, s.lights[i].ambient);
    copy4(L.diffuse, s.lights[i].diffuse);
    copy4(L.specular, s.lights[i].specular);
    copy4(L.position, s.lights[i].position);
    copy4(L.halfVector, glm::vec4(glm::normalize(glm::vec3(s.lights[i].position) + glm::vec3(0, 0, 1)), 0));
  }
}

template <class B>
void fill_material_block(B& b, const ShadingState& s) {
  copy4(b.sk_FrontMaterial.emission, s.material.emission);
  copy4(b.sk_FrontMaterial.ambient, s.material.ambient);
  copy4(b.sk_FrontMaterial.diffuse, s.material.diffuse);
  copy4(b.sk_FrontMaterial.specular, s.material.specular);
  b.sk_FrontMaterial.shininess = s.material.shininess;
  copy4(b.sk_LightModel.ambient, s.light_model_ambient);
}

template <int C, int R, class M>
void copy_matrix(float (&dst)[C][4], const M& m) {
  for (int c = 0; c < C; ++c)
    for (int r = 0; r < R; ++r) dst[c][r] = m[c][r];
}

template <class B>
void fill_transform_block(B& b, const ShadingState& s) {
  copy_matrix<4, 4>(b.sk_ModelViewMatrix, s.modelview);
  copy_matrix<4, 4>(b.sk_ProjectionMatrix, s.projection);
  copy_matrix<4, 4>(b.sk_ModelViewProjectionMatrix, s.projection * s.modelview);
  copy_matrix<3, 3>(b.sk_NormalMatrix, glm::inverseTranspose(glm::mat3(s.modelview)));
}

// The parameter block's members differ per program: each is set where the struct has it.
#define SK_MEMBER_SETTER(member, map)                                                       \
  template <class B>                                                                        \
  auto set_##member(B& b, const ShadingState& s, int) -> decltype(b.member, void()) {       \
    auto it = s.map.find(#member);                                                          \
    if (it != s.map.end()) b.member = it->second[0];                                        \
  }                                                                                         \
  template <class B>                                                                        \
  void set_##member(B&, const ShadingState&, long) {}
SK_MEMBER_SETTER(sk_diffuse_model, uniforms_i)
SK_MEMBER_SETTER(sk_specular_model, uniforms_i)
SK_MEMBER_SETTER(sk_roughness, uniforms_f)
SK_MEMBER_SETTER(sk_F0, uniforms_f)
SK_MEMBER_SETTER(sk_nu, uniforms_f)
SK_MEMBER_SETTER(sk_nv, uniforms_f)

template <class B>
void fill_param_block(B& b, const ShadingState& s) {
  set_sk_diffuse_model(b, s, 0);
  set_sk_specular_model(b, s, 0);
  set_sk_roughness(b, s, 0);
  set_sk_F0(b, s, 0);
  set_sk_nu(b, s, 0);
  set_sk_nv(b, s, 0);
}

// Uploads one struct as its block: the buffers live in *keep until the draw is done.
template <class B>
bool upload(const gl::Functions& g, GLuint p, const B& data, const char* name, unsigned binding, bool in_source,
            std::vector<GLuint>* keep, std::string* error) {
  GLuint index = g.GetUniformBlockIndex(p, name);
  if (index == GL_INVALID_INDEX) return true;  // the program does not use this block
  if (!in_source) g.UniformBlockBinding(p, index, binding);
  GLuint buf = 0;
  g.GenBuffers(1, &buf);
  keep->push_back(buf);
  g.BindBuffer(GL_UNIFORM_BUFFER, buf);
  g.BufferData(GL_UNIFORM_BUFFER, sizeof(B), &data, GL_STATIC_DRAW);
  g.BindBufferBase(GL_UNIFORM_BUFFER, binding, buf);
  g.BindBuffer(GL_UNIFORM_BUFFER, 0);
  if (g.GetError() != GL_NO_ERROR) {
    *error = fmt::format("GL error uploading {}", name);
    return false;
  }
  return true;
}

// A setter for program `ns`, target namespace `tns`, from typed structs; with_params is
// SK_PARAMS where the program has the parameter block, SK_NO_PARAMS where not.
#define SK_STRUCT_SETTER(ns, tns, with_params)                                                                 \
  [&](const gl::Functions& g, GLuint p, std::string* error) {                                                 \
    namespace h = shadekit::ns::tns;                                                                           \
    constexpr bool src = h::bindings_in_source;                                                                \
    h::sk_LightBlock light{};                                                                                  \
    h::sk_MaterialBlock material{};                                                                            \
    h::sk_TransformBlock transform{};                                                                          \
    fill_light_block(light, state);                                                                            \
    fill_material_block(material, state);                                                                      \
    fill_transform_block(transform, state);                                                                    \
    bool ok = upload(g, p, light, "sk_LightBlock", h::binding::sk_LightBlock, src, &buffers, error) &&         \
              upload(g, p, material, "sk_MaterialBlock", h::binding::sk_MaterialBlock, src, &buffers, error) && \
              upload(g, p, transform, "sk_TransformBlock", h::binding::sk_TransformBlock, src, &buffers, error); \
    with_params                                                                                                \
    return ok;                                                                                                 \
  }
// The parameter block, for the programs that have one.
#define SK_PARAMS                                                                                  \
  h::sk_ParamBlock params{};                                                                       \
  fill_param_block(params, state);                                                                 \
  ok = ok && upload(g, p, params, "sk_ParamBlock", h::binding::sk_ParamBlock, src, &buffers, error);
#define SK_NO_PARAMS

UniformSetter struct_setter(const std::string& program, const std::string& target, const ShadingState& state,
                            std::vector<GLuint>& buffers) {
#define SK_TARGETS(ns, with_params)                                            \
  if (program == shadekit::ns::program) {                                      \
    if (target == "330") return SK_STRUCT_SETTER(ns, glsl330, with_params);    \
    if (target == "450") return SK_STRUCT_SETTER(ns, glsl450, with_params);    \
    if (target == "300es") return SK_STRUCT_SETTER(ns, glsl300es, with_params); \
  }
  SK_TARGETS(lambert, SK_NO_PARAMS)
  SK_TARGETS(gouraud, SK_NO_PARAMS)
  SK_TARGETS(toon, SK_NO_PARAMS)
  SK_TARGETS(uber, SK_PARAMS)
  SK_TARGETS(uber_oren_nayar_cook_torrance, SK_PARAMS)
#undef SK_TARGETS
  return {};
}

TEST(engineRender, BlockProgramsRenderTheLooseProgramsImageExactly) {
  const Mesh sphere = make_sphere(48, 32);
  RenderTarget rt;
  rt.width = rt.height = 96;
  int compared = 0;
  for (const HeaderProgram& hp : header_programs()) {
    for (const Target& t : block_targets()) {
      SCOPED_TRACE(fmt::format("{} {}", hp.name, t.name()));
      gl::Context* ctx = context_for(t);
      ASSERT_TRUE(ctx);
      const ProgramSpec& spec = program(hp.name);
      ShadingState state = scene_state();
      set_parameters(state, reflection(hp.name, t.name()));
      // Loose: only the parameters the loose program has active.
      std::string lv = variant(spec, Stage::Vertex, t, false), lf = variant(spec, Stage::Fragment, t, false);
      ShadingState loose_state = state;
      std::vector<std::string> active =
          glslang_active_uniforms(t, {{Stage::Vertex, &lv, nullptr, "v"}, {Stage::Fragment, &lf, nullptr, "f"}});
      std::erase_if(loose_state.uniforms_f, [&](const auto& kv) { return std::find(active.begin(), active.end(), kv.first) == active.end(); });
      std::erase_if(loose_state.uniforms_i, [&](const auto& kv) { return std::find(active.begin(), active.end(), kv.first) == active.end(); });
      Image loose, by_name, from_structs;
      std::string err;
      ASSERT_TRUE(render_with_program(*ctx, lv, lf, false, sphere, loose_state, rt, &loose, &err)) << err;
      const std::string bv(hp.source(t.name(), true)), bf(hp.source(t.name(), false));
      ASSERT_TRUE(render_with_program(*ctx, bv, bf, false, sphere, state, rt, &by_name, &err)) << err;
      std::vector<GLuint> buffers;
      UniformSetter setter = struct_setter(hp.name, t.name(), state, buffers);
      ASSERT_TRUE(setter) << "no struct setter for this program";
      ASSERT_TRUE(render_with_program(*ctx, bv, bf, false, sphere, state, rt, &from_structs, &err, setter)) << err;
      if (!buffers.empty()) ctx->gl().DeleteBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
      EXPECT_FALSE(has_nan(loose));
      double lit = 0;
      for (float v : loose.rgba) lit = std::max(lit, static_cast<double>(v));
      EXPECT_GT(lit, 0.2) << "the sphere is lit";
      EXPECT_EQ(max_channel_difference(loose, by_name), 0.0) << "blocks filled by name";
      EXPECT_EQ(max_channel_difference(loose, from_structs), 0.0) << "blocks uploaded from the header's structs";
      ++compared;
    }
  }
  EXPECT_EQ(compared, static_cast<int>(header_programs().size() * block_targets().size()));
}

}  // namespace
}  // namespace sk::engine_test
