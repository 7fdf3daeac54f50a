// Every member of every uniform block of every program and block target sits at the same
// offset three ways: glslang's reflection (the .reflect.json the build wrote), Mesa's
// glGetActiveUniformsiv(GL_UNIFORM_OFFSET) on the linked program, and offsetof in the
// generated C++ struct (the header's member tables, compiled into this test). Strides and
// block sizes too.
#include <fmt/format.h>

#include "engine_util.h"
#include "gl/program.h"
#include "headers.h"

namespace sk::engine_test {
namespace {

TEST(engineOffsets, ReflectionMesaAndHeaderAgreeOnEveryMember) {
  int members = 0, blocks = 0;
  for (const HeaderProgram& hp : header_programs()) {
    for (const Target& t : block_targets()) {
      SCOPED_TRACE(fmt::format("{} {}", hp.name, t.name()));
      nlohmann::json refl = reflection(hp.name, t.name());
      // Every program reads the light, material and transform state.
      ASSERT_GE(refl["blocks"].size(), 3u);
      gl::Context* ctx = context_for(t);
      ASSERT_TRUE(ctx);
      const gl::Functions& g = ctx->gl();
      gl::BuildResult b = gl::build_program(
          g, {{GL_VERTEX_SHADER, std::string(hp.source(t.name(), true))}, {GL_FRAGMENT_SHADER, std::string(hp.source(t.name(), false))}},
          true);
      ASSERT_TRUE(b.ok) << b.failure() << b.link_log;
      std::vector<HeaderBlock> hblocks = hp.blocks(t.name());
      ASSERT_EQ(hblocks.size(), refl["blocks"].size());
      GLint active = 0;
      g.GetProgramiv(b.program, GL_ACTIVE_UNIFORM_BLOCKS, &active);
      EXPECT_EQ(static_cast<std::size_t>(active), refl["blocks"].size()) << "Mesa's active blocks";
      for (std::size_t bi = 0; bi < hblocks.size(); ++bi) {
        const nlohmann::json& jb = refl["blocks"][bi];
        const HeaderBlock& hb = hblocks[bi];
        ASSERT_EQ(hb.name, jb["name"].get<std::string>());
        EXPECT_EQ(hb.binding, jb["binding"].get<unsigned>());
        GLuint index = g.GetUniformBlockIndex(b.program, hb.name.c_str());
        ASSERT_NE(index, GL_INVALID_INDEX) << hb.name;
        GLint size = 0, binding = -1;
        g.GetActiveUniformBlockiv(b.program, index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
        g.GetActiveUniformBlockiv(b.program, index, GL_UNIFORM_BLOCK_BINDING, &binding);
        // GL_UNIFORM_BLOCK_DATA_SIZE may be the members' extent or that padded to a vec4
        // (Mesa pads); sizeof the struct is the padded size, enough either way.
        EXPECT_GE(size, jb["size"].get<int>()) << hb.name << ": Mesa's GL_UNIFORM_BLOCK_DATA_SIZE";
        EXPECT_LE(size, jb["buffer_size"].get<int>()) << hb.name << ": Mesa's GL_UNIFORM_BLOCK_DATA_SIZE";
        EXPECT_EQ(hb.size, jb["buffer_size"].get<std::size_t>()) << hb.name << ": sizeof the struct";
        EXPECT_EQ(hb.size % 16, 0u) << hb.name;
        if (jb["binding_in_source"].get<bool>()) {
          EXPECT_EQ(binding, jb["binding"].get<int>()) << hb.name;
        }
        ASSERT_EQ(hb.members.size(), jb["members"].size()) << hb.name;
        for (std::size_t mi = 0; mi < hb.members.size(); ++mi) {
          const nlohmann::json& jm = jb["members"][mi];
          const std::string name = jm["name"];
          ASSERT_EQ(hb.members[mi].name, name);
          const char* cname = name.c_str();
          GLuint ui = GL_INVALID_INDEX;
          g.GetUniformIndices(b.program, 1, &cname, &ui);
          ASSERT_NE(ui, GL_INVALID_INDEX) << name << " is not an active uniform for Mesa";
          GLint offset = -1, astride = -1, mstride = -1, block = -1;
          g.GetActiveUniformsiv(b.program, 1, &ui, GL_UNIFORM_OFFSET, &offset);
          g.GetActiveUniformsiv(b.program, 1, &ui, GL_UNIFORM_ARRAY_STRIDE, &astride);
          g.GetActiveUniformsiv(b.program, 1, &ui, GL_UNIFORM_MATRIX_STRIDE, &mstride);
          g.GetActiveUniformsiv(b.program, 1, &ui, GL_UNIFORM_BLOCK_INDEX, &block);
          EXPECT_EQ(block, static_cast<GLint>(index)) << name;
          EXPECT_EQ(offset, jm["offset"].get<int>()) << name << ": Mesa against glslang";
          EXPECT_EQ(static_cast<std::size_t>(offset), hb.members[mi].offset) << name << ": Mesa against offsetof";
          EXPECT_EQ(astride, jm["array_stride"].get<int>()) << name;
          EXPECT_EQ(mstride, jm["matrix_stride"].get<int>()) << name;
          ++members;
        }
        ++blocks;
      }
      g.DeleteProgram(b.program);
    }
  }
  EXPECT_GE(blocks, 3 * static_cast<int>(header_programs().size() * block_targets().size()));
  std::cout << fmt::format("{} members of {} blocks agree three ways\n", members, blocks);
}

}  // namespace
}  // namespace sk::engine_test
