#include "generate/prelude.h"

#include <fmt/format.h>

#include "common/uniform_blocks.h"

namespace sk {

namespace {

// Field-for-field mirrors of gl_LightSourceParameters, gl_MaterialParameters and
// gl_LightModelParameters (GLSL 1.20 spec, section 7.5), for targets without them.
const char* const kMirroredTypes[] = {
    "struct sk_LightSourceParameters {",
    "  vec4 ambient;",
    "  vec4 diffuse;",
    "  vec4 specular;",
    "  vec4 position;",
    "  vec4 halfVector;",
    "  vec3 spotDirection;",
    "  float spotExponent;",
    "  float spotCutoff;",
    "  float spotCosCutoff;",
    "  float constantAttenuation;",
    "  float linearAttenuation;",
    "  float quadraticAttenuation;",
    "};",
    "struct sk_MaterialParameters {",
    "  vec4 emission;",
    "  vec4 ambient;",
    "  vec4 diffuse;",
    "  vec4 specular;",
    "  float shininess;",
    "};",
    "struct sk_LightModelParameters {",
    "  vec4 ambient;",
    "};",
};

// The state itself, as loose uniforms...
const char* const kLooseState[] = {
    "uniform sk_LightSourceParameters sk_LightSource[SK_MAX_LIGHTS];",
    "uniform sk_MaterialParameters sk_FrontMaterial;",
    "uniform sk_LightModelParameters sk_LightModel;",
    "uniform mat4 sk_ModelViewMatrix;",
    "uniform mat4 sk_ProjectionMatrix;",
    "uniform mat4 sk_ModelViewProjectionMatrix;",
    "uniform mat3 sk_NormalMatrix;",
};

// ... or in std140 blocks without instance names, so sources read the same names either way
// (block names and bindings: common/uniform_blocks.h). %L is the block's layout qualifier.
const char* const kBlockState[] = {
    "%L(0) uniform sk_LightBlock {",
    "  sk_LightSourceParameters sk_LightSource[SK_MAX_LIGHTS];",
    "};",
    "%L(1) uniform sk_MaterialBlock {",
    "  sk_MaterialParameters sk_FrontMaterial;",
    "  sk_LightModelParameters sk_LightModel;",
    "};",
    "%L(2) uniform sk_TransformBlock {",
    "  mat4 sk_ModelViewMatrix;",
    "  mat4 sk_ProjectionMatrix;",
    "  mat4 sk_ModelViewProjectionMatrix;",
    "  mat3 sk_NormalMatrix;",
    "};",
};

}  // namespace

Prelude make_prelude(const Target& t, Stage stage, int max_lights, bool uniform_blocks) {
  Prelude p;
  const bool blocks = uniform_blocks && t.uniform_blocks();
  auto def = [&](std::string n, std::string v) { p.macros.emplace_back(std::move(n), std::move(v)); };
  const bool vert = stage == Stage::Vertex;
  def("SK_GLSL_VERSION", fmt::format("{}", t.version));
  def("SK_ES", t.es ? "1" : "0");
  def("SK_LEGACY_BUILTINS", t.legacy_builtins() ? "1" : "0");
  def(vert ? "SK_VERTEX_STAGE" : "SK_FRAGMENT_STAGE", "1");
  def("SK_MAX_LIGHTS", fmt::format("{}", max_lights));
  // Blocks for the package's own uniforms too (glsl/programs/include/models.glsl).
  def("SK_UNIFORM_BLOCKS", blocks ? "1" : "0");
  if (blocks)
    def("SK_STD140(n)", t.block_binding() ? "layout(std140, binding = n)" : "layout(std140)");

  // Stage keywords.
  if (t.legacy_keywords()) {
    def("SK_ATTRIBUTE", "attribute");
    def("SK_VARYING", "varying");
    def("SK_TEXTURE2D(s, uv)", "texture2D(s, uv)");
  } else {
    def("SK_ATTRIBUTE", "in");
    def("SK_VARYING", vert ? "out" : "in");
    def("SK_TEXTURE2D(s, uv)", "texture(s, uv)");
  }
  if (!vert) def("SK_FRAG_COLOR", t.legacy_keywords() ? "gl_FragColor" : "sk_FragColor");

  // Transform, light and material state.
  if (t.legacy_builtins()) {
    def("SK_LIGHT_SOURCE(i)", "gl_LightSource[i]");
    def("SK_FRONT_MATERIAL", "gl_FrontMaterial");
    def("SK_LIGHT_MODEL", "gl_LightModel");
    def("SK_MODELVIEW_MATRIX", "gl_ModelViewMatrix");
    def("SK_PROJECTION_MATRIX", "gl_ProjectionMatrix");
    def("SK_MODELVIEW_PROJECTION_MATRIX", "gl_ModelViewProjectionMatrix");
    def("SK_NORMAL_MATRIX", "gl_NormalMatrix");
    if (vert) {
      def("SK_VERTEX", "gl_Vertex");
      def("SK_NORMAL", "gl_Normal");
      def("SK_MULTI_TEXCOORD0", "gl_MultiTexCoord0");
      def("SK_FTRANSFORM()", "ftransform()");
    }
  } else {
    def("SK_LIGHT_SOURCE(i)", "sk_LightSource[i]");
    def("SK_FRONT_MATERIAL", "sk_FrontMaterial");
    def("SK_LIGHT_MODEL", "sk_LightModel");
    def("SK_MODELVIEW_MATRIX", "sk_ModelViewMatrix");
    def("SK_PROJECTION_MATRIX", "sk_ProjectionMatrix");
    def("SK_MODELVIEW_PROJECTION_MATRIX", "sk_ModelViewProjectionMatrix");
    def("SK_NORMAL_MATRIX", "sk_NormalMatrix");
    if (vert) {
      def("SK_VERTEX", "sk_Vertex");
      def("SK_NORMAL", "sk_Normal");
      def("SK_MULTI_TEXCOORD0", "sk_MultiTexCoord0");
      def("SK_FTRANSFORM()", "(sk_ModelViewProjectionMatrix * sk_Vertex)");
    }
  }

  // Declarations.
  auto& d = p.declarations;
  if (t.es) {
    if (vert || t.version >= 300) {
      d.push_back("precision highp float;");
    } else {
      // ES 1.00 fragment shaders may lack highp (GLSL ES 1.00, section 4.5.4).
      d.push_back("#ifdef GL_FRAGMENT_PRECISION_HIGH");
      d.push_back("precision highp float;");
      d.push_back("#else");
      d.push_back("precision mediump float;");
      d.push_back("#endif");
    }
    d.push_back("precision highp int;");
    // Samplers default to lowp in ES fragment shaders, and a lowp sampler returns lowp
    // texels (Mesa evaluates them in 16-bit floats): ask for highp where it exists.
    if (!vert) {
      if (t.version < 300) d.push_back("#ifdef GL_FRAGMENT_PRECISION_HIGH");
      d.push_back("precision highp sampler2D;");
      if (t.version < 300) d.push_back("#endif");
    }
  }
  if (!t.legacy_builtins()) {
    for (const char* l : kMirroredTypes) d.push_back(l);
    if (blocks) {
      for (std::string l : kBlockState) {
        if (l.starts_with("%L(")) l = fmt::format("SK_STD140({}", l.substr(3));
        d.push_back(l);
      }
    } else {
      for (const char* l : kLooseState) d.push_back(l);
    }
    if (vert) {
      for (const auto& a : kAttributes) {
        std::string layout = t.explicit_locations() ? fmt::format("layout(location = {}) ", a.location) : "";
        d.push_back(fmt::format("{}{} {} {};", layout, t.legacy_keywords() ? "attribute" : "in", a.type, a.name));
      }
    }
  }
  if (!vert && !t.legacy_keywords())
    d.push_back(fmt::format("{}out vec4 sk_FragColor;",
                            t.explicit_locations() ? "layout(location = 0) " : ""));
  return p;
}

}  // namespace sk
