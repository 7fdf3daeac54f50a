// strip_variant on small in-memory stages: what goes, what stays, and why.
#include <gtest/gtest.h>

#include "strip_support.h"

namespace sk::test {
namespace {

bool has(const std::string& text, const std::string& s) { return text.find(s) != std::string::npos; }

Variant stripped(const std::string& src, const char* target = "450", Stage st = Stage::Fragment) {
  Variant full = generate_text(src, st, *parse_target(target));
  EXPECT_TRUE(full.ok()) << (full.diags.empty() ? "" : format_gcc(full.diags.front()));
  StripOutcome so = strip_variant(full);
  for (const auto& d : so.diags) ADD_FAILURE() << format_gcc(d);
  return so.variant;
}

const char* const kStage = R"(// A stage with something of every kind to keep or drop.
float unused_fn(float x);
float helper(float x);
uniform float u_used;
uniform float u_unused;  // read only by unused_fn
const float K_USED = 0.5;
const float K_UNUSED = 0.25;
#define INNER 3.0
#define OUTER (INNER * 2.0)
#define SCALE(x) ((x) * OUTER)
#define UNUSED_MACRO 7.0
struct Used { float a; };
struct Unused { float b; };
/* A block comment
   over two lines. */
float helper(float x) { return x * K_USED; }
float unused_fn(float x) {
  return x + u_unused + UNUSED_MACRO + K_UNUSED;
}
// Reached only through `through`, which main calls.
float through(float x) {
  Used u;
  u.a = helper(x);
  return u.a;
}

void main() {
  SK_FRAG_COLOR = vec4(SCALE(through(u_used)));
}
)";

TEST(stripUnit, DropsWhatMainDoesNotReach) {
  for (const char* t : {"120", "450", "100es", "300es"}) {
    SCOPED_TRACE(t);
    Variant v = stripped(kStage, t);
    EXPECT_FALSE(has(v.text, "unused_fn")) << v.text;  // the function and its prototype
    EXPECT_TRUE(has(v.text, "float helper(float x);"));  // a kept function's prototype stays
    EXPECT_TRUE(has(v.text, "float helper(float x) {"));
    EXPECT_TRUE(has(v.text, "float through(float x) {"));
    EXPECT_TRUE(has(v.text, "uniform float u_used;"));
    EXPECT_FALSE(has(v.text, "u_unused"));
    EXPECT_TRUE(has(v.text, "const float K_USED = 0.5;"));  // folded by glslang, kept by name
    EXPECT_FALSE(has(v.text, "K_UNUSED"));
    EXPECT_TRUE(has(v.text, "#define INNER 3.0"));  // used only by OUTER, a kept macro's value
    EXPECT_TRUE(has(v.text, "#define OUTER"));
    EXPECT_TRUE(has(v.text, "#define SCALE(x)"));
    EXPECT_FALSE(has(v.text, "UNUSED_MACRO"));
    EXPECT_TRUE(has(v.text, "struct Used"));  // a local of that type, no initializer
    EXPECT_FALSE(has(v.text, "struct Unused"));
    EXPECT_FALSE(has(v.text, "//"));
    EXPECT_FALSE(has(v.text, "/*"));
    EXPECT_FALSE(has(v.text, "\n\n"));
    EXPECT_FALSE(has(v.text, "SK_LEGACY_BUILTINS"));  // prelude macros nothing uses
  }
}

TEST(stripUnit, IsDeterministic) {
  Variant full = generate_text(kStage, Stage::Fragment, *parse_target("450"));
  StripOutcome a = strip_variant(full), b = strip_variant(full);
  EXPECT_EQ(a.variant.text, b.variant.text);
  EXPECT_EQ(a.variant.text_plain, b.variant.text_plain);
  EXPECT_EQ(a.variant.map.to_json("x"), b.variant.map.to_json("x"));
  // Stripping a stripped stage changes nothing but the prelude's numbering.
  StripOutcome c = strip_variant(a.variant);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c.variant.text, a.variant.text);
}

TEST(stripUnit, KeepsWholeBlocksAndTheirTypes) {
  const char* src = R"(struct Light {
  vec4 color;
  vec4 position;
};
layout(std140) uniform LightBlock {
  Light light;
  vec4 unused_member;
};
layout(std140) uniform OtherBlock {
  vec4 other;
};
layout(std140) uniform Named {
  float gain;
} named;
void main() {
  SK_FRAG_COLOR = light.color * named.gain;
}
)";
  for (const char* t : {"330", "450", "300es"}) {
    SCOPED_TRACE(t);
    Variant v = stripped(src, t);
    EXPECT_TRUE(has(v.text, "uniform LightBlock {\n  Light light;\n  vec4 unused_member;\n};")) << v.text;
    EXPECT_TRUE(has(v.text, "struct Light {"));
    EXPECT_TRUE(has(v.text, "} named;"));
    EXPECT_FALSE(has(v.text, "OtherBlock"));
  }
}

TEST(stripUnit, KeepsOutputsAndWhatGlobalInitializersRead) {
  const char* vert = R"(SK_VARYING vec3 v_written;
SK_VARYING vec3 v_never_written;  // the other stage may still declare it
SK_VARYING vec3 v_dropped_in;
float twice(float x) { return 2.0 * x; }
float base = 1.5;
float derived = twice(base);
void main() {
  v_written = vec3(derived);
  gl_Position = SK_VERTEX;
}
)";
  Variant v = stripped(vert, "450", Stage::Vertex);
  EXPECT_TRUE(has(v.text, "v_written;"));
  EXPECT_TRUE(has(v.text, "v_never_written;"));
  EXPECT_TRUE(has(v.text, "float base = 1.5;"));
  EXPECT_TRUE(has(v.text, "float twice(float x)"));
  EXPECT_TRUE(has(v.text, "in vec4 sk_Vertex;"));
  EXPECT_FALSE(has(v.text, "sk_Normal"));
  const char* frag = R"(SK_VARYING vec3 v_read;
SK_VARYING vec3 v_unread;
void main() { SK_FRAG_COLOR = vec4(v_read, 1.0); }
)";
  Variant f = stripped(frag, "450");
  EXPECT_TRUE(has(f.text, "v_read;"));
  EXPECT_FALSE(has(f.text, "v_unread"));
  EXPECT_TRUE(has(f.text, "out vec4 sk_FragColor;"));
}

TEST(stripUnit, KeepsThePreludesPrecisionGroupsOnEs100) {
  Variant v = stripped(kStage, "100es");
  EXPECT_TRUE(has(v.text, "#ifdef GL_FRAGMENT_PRECISION_HIGH\nprecision highp float;\n#else\nprecision mediump float;\n#endif"))
      << v.text;
}

TEST(stripUnit, WritesTheLineConventionOfTheGenerator) {
  // main is line 27 of the module; 1.20 names the line after "#line N" N+1, 4.50 N.
  EXPECT_TRUE(has(stripped(kStage, "120").text, "\n#line 26 1\nvoid main() {\n"));
  EXPECT_TRUE(has(stripped(kStage, "450").text, "\n#line 27 1\nvoid main() {\n"));
  Variant v = stripped(kStage, "450");
  auto t = lines_of(v.text), p = lines_of(v.text_plain);
  ASSERT_EQ(t.size(), p.size());
  ASSERT_EQ(static_cast<int>(t.size()), v.map.output_lines());
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(p[i], t[i].starts_with("#line ") ? "" : t[i]);
}

TEST(stripUnit, AFailureHandsBackTheFullStage) {
  Variant full = generate_text("void main() { SK_FRAG_COLOR = undefined_name; }\n", Stage::Fragment, *parse_target("450"));
  StripOutcome so = strip_variant(full);
  EXPECT_FALSE(so.ok());
  EXPECT_EQ(so.variant.text, full.text);
  bool located = false;
  for (const auto& d : so.diags) located = located || (d.file == "inline.glsl" && d.line == 1);
  EXPECT_TRUE(located);
}

}  // namespace
}  // namespace sk::test
