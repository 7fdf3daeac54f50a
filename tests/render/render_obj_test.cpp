// OBJ files: the forms the loader accepts (v, vn, vt; f with v, v//vn, v/vt/vn; polygons
// triangulated; normals computed when absent) and errors that name FILE:LINE.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "render/obj_loader.h"

namespace sk {
namespace {

const std::filesystem::path kRoot = SHADEKIT_SOURCE_DIR;

TEST(renderObj, CubeOfQuadsIsTriangulatedWithComputedNormals) {
  Diagnostic err;
  auto m = load_obj(kRoot / "tests/render/data/cube.obj", &err);
  ASSERT_TRUE(m) << format_gcc(err);
  EXPECT_EQ(m->indices.size(), 36u);  // 6 quads -> 12 triangles
  EXPECT_EQ(m->vertex_count(), 8u);   // no normals in the file: one vertex per position
  ASSERT_EQ(m->normals.size(), m->positions.size());
  for (std::size_t v = 0; v < m->vertex_count(); ++v) {
    glm::vec3 p(m->positions[3 * v], m->positions[3 * v + 1], m->positions[3 * v + 2]);
    glm::vec3 n(m->normals[3 * v], m->normals[3 * v + 1], m->normals[3 * v + 2]);
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    // A corner's smooth normal points outwards along the diagonal.
    EXPECT_GT(glm::dot(n, glm::normalize(p)), 0.9f) << "vertex " << v;
  }
}

TEST(renderObj, FaceFormsWithNormalsAndTexcoords) {
  const char* text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\n"
      "f 1/1/1 2/2/1 3/3/1\nf 2/2/1 4/1/1 3/3/1\n";
  Diagnostic err;
  auto m = parse_obj(text, "quad.obj", &err);
  ASSERT_TRUE(m) << format_gcc(err);
  EXPECT_EQ(m->indices.size(), 6u);
  for (std::size_t v = 0; v < m->vertex_count(); ++v) EXPECT_FLOAT_EQ(m->normals[3 * v + 2], 1.0f);
  auto n = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nf 1//1 2//1 3//1\n", "n.obj", &err);
  ASSERT_TRUE(n) << format_gcc(err);
  EXPECT_FLOAT_EQ(n->normals[2], 1.0f);  // normalized
  auto neg = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n", "neg.obj", &err);
  ASSERT_TRUE(neg) << format_gcc(err);
  EXPECT_EQ(neg->indices.size(), 3u);
}

struct BadCase {
  const char* text;
  int line;
  const char* words;
};

TEST(renderObj, ErrorsNameTheLine) {
  const BadCase cases[] = {
      {"v 0 0 0\nv 1 x 0\n", 2, "not a number"},
      {"v 0 0 0\nv 1 0\n", 2, "3"},
      {"# c\nv 0 0 0\nv 1 0 0\nf 1 2\n", 4, "at least 3"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", 4, "bad face vertex"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2/ 3/\n", 4, "bad face vertex"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1//1 2//1 3//1\n", 5, "mixes"},
      {"v 0 0 0\nbogus 1 2\n", 2, "unknown statement"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 9\n", 5, "vertex index 9 out of bounds"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\nvn 0 0 1\n", 4, "normal index 1 out of bounds"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 -2 -1\n", 4, "out of bounds"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    Diagnostic err;
    auto m = parse_obj(c.text, "bad.obj", &err);
    ASSERT_FALSE(m);
    EXPECT_EQ(err.file, "bad.obj");
    EXPECT_EQ(err.line, c.line) << err.message;
    EXPECT_NE(err.message.find(c.words), std::string::npos) << err.message;
  }
  Diagnostic err;
  EXPECT_FALSE(parse_obj("v 0 0 0\n", "empty.obj", &err));
  EXPECT_NE(err.message.find("no faces"), std::string::npos);
  auto f = load_obj(kRoot / "tests/render/data/bad_number.obj", &err);
  ASSERT_FALSE(f);
  EXPECT_EQ(err.line, 3);
  EXPECT_NE(format_gcc(err).find("bad_number.obj:3:"), std::string::npos) << format_gcc(err);
}

}  // namespace
}  // namespace sk
