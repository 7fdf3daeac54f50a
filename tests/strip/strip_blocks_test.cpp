// The programs with the prelude's std140 uniform blocks (VariantRequest::uniform_blocks),
// stripped: a block stays whole when the stage reads any member, goes when it reads none,
// and both validators accept the result with the same active uniforms.
#include <gtest/gtest.h>

#include <regex>

#include "manifest/manifest.h"
#include "strip_support.h"
#include "validate/glslang_check.h"
#include "validate/mesa_check.h"

namespace sk::test {
namespace {

TEST(stripBlocks, BlocksStayWholeOrGo) {
  Manifest m = load_manifest(std::filesystem::path(SHADEKIT_SOURCE_DIR) / "manifest.toml");
  MesaValidator mesa;
  int programs = 0, blocks = 0;
  for (const auto& p : m.programs)
    for (const auto& t : m.targets_of(p)) {
      if (!t.uniform_blocks()) continue;
      SCOPED_TRACE(p.name + " " + t.name());
      Defines defs = m.defines;
      defs.insert(defs.end(), p.defines.begin(), p.defines.end());
      std::vector<Variant> full, stripped;
      for (auto [path, stage] : {std::pair{p.vertex, Stage::Vertex}, std::pair{p.fragment, Stage::Fragment}}) {
        VariantRequest rq{path, stage, t, m.include_dirs, defs};
        rq.uniform_blocks = true;
        full.push_back(generate_variant(rq));
        StripOutcome so = strip_variant(full.back());
        for (const auto& d : so.diags) ADD_FAILURE() << format_gcc(d);
        stripped.push_back(so.variant);
        // Every block left is the full one, member for member: both texts compared without
        // preprocessor lines (the resolver's #ifdef lines sit between the module block's
        // members) and with each line trimmed and joined to the next.
        auto flat = [](const std::string& text) {
          std::string o;
          for (const auto& l : lines_of(text)) {
            auto b = l.find_first_not_of(" ");
            if (b == std::string::npos || l[b] == '#') continue;
            o += (o.empty() ? "" : " ") + l.substr(b);
          }
          return o;
        };
        static const std::regex block(R"(uniform (sk_\w+Block) \{[^}]*\};)");
        const std::string joined = flat(full.back().text), kept = flat(so.variant.text);
        for (std::sregex_iterator it(kept.begin(), kept.end(), block), end; it != end; ++it) {
          EXPECT_NE(joined.find(it->str()), std::string::npos) << it->str();
          ++blocks;
        }
      }
      // The fragment stages read no transform; the vertex stages read no material.
      EXPECT_EQ(stripped[1].text.find("sk_TransformBlock"), std::string::npos);
      std::vector<StageText> fs, ss;
      for (const auto& v : full) fs.push_back({v.stage, &v.text_plain, &v.map, "stage"});
      for (const auto& v : stripped) ss.push_back({v.stage, &v.text_plain, &v.map, "stage"});
      GlslangOutcome g = glslang_validate(t, ss, false);
      EXPECT_TRUE(g.ok) << (g.diags.empty() ? "" : format_gcc(g.diags.front()));
      EXPECT_EQ(glslang_active_uniforms(t, ss), glslang_active_uniforms(t, fs));
      EXPECT_EQ(mesa.validate(t, ss).status, Check::Pass);
      ++programs;
    }
  EXPECT_GE(blocks, 2 * programs);  // light and material, or light and transform, at least
  EXPECT_EQ(programs, 5 * 3);  // 330, 450 and 300es have blocks
}

}  // namespace
}  // namespace sk::test
