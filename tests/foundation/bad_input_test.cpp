// Bad input: each a clear error with the file (and line), a non-zero exit, never a crash.
#include <gtest/gtest.h>

#include "common/source_file.h"
#include "generate/variant.h"
#include "resolve/resolver.h"
#include "validate/glslang_check.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using ft::run_cli;
using ft::shell_quote;

std::string disp(const fs::path& p) { return sk::display_path(fs::absolute(p).lexically_normal()); }

sk::ResolveResult resolve(const fs::path& entry) { return sk::resolve_file(entry, {}); }

const sk::Diagnostic* first_error(const std::vector<sk::Diagnostic>& ds) {
  for (const auto& d : ds)
    if (d.severity == sk::Severity::Error) return &d;
  return nullptr;
}

// Runs `validate --no-mesa --target 450 FILE` in the file's folder.
ft::CliResult validate(const fs::path& file, const std::string& extra = "") {
  return run_cli("validate --no-mesa --target 450 " + extra + " " +
                     shell_quote(file.filename().string()),
                 file.parent_path());
}

TEST(foundationBadInput, MissingFile) {
  ft::TempDir t;
  auto r = resolve(t / "absent.frag");
  const auto* d = first_error(r.diags);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->file, disp(t / "absent.frag"));
  EXPECT_EQ(d->message, "no such file");
  auto c = validate(t / "absent.frag");
  EXPECT_EQ(c.code, 2);
  EXPECT_EQ(c.err, "absent.frag: error: no such file\n");
  // A folder is not a file.
  fs::create_directories(t / "dir.frag");
  auto dir = resolve(t / "dir.frag");
  ASSERT_NE(first_error(dir.diags), nullptr);
  EXPECT_EQ(first_error(dir.diags)->message, "is a folder, not a file");
}

TEST(foundationBadInput, IncludeCycle) {
  ft::TempDir t;
  t.write("a.glsl", "#include \"b.glsl\"\n");
  t.write("b.glsl", "\n\n#include \"a.glsl\"\n");
  fs::path f = t.write("m.frag", "#include \"a.glsl\"\nvoid main() {}\n");
  auto c = validate(f);
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.err.find("b.glsl:3:10: error: include cycle: a.glsl -> b.glsl -> a.glsl"),
            std::string::npos)
      << c.err;
}

TEST(foundationBadInput, EmptyFile) {
  ft::TempDir t;
  fs::path f = t.write("empty.frag", "");
  auto r = resolve(f);
  const auto* d = first_error(r.diags);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->file, disp(f));
  EXPECT_NE(d->message.find("file is empty"), std::string::npos);
  auto c = validate(f);
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.err.find("empty.frag: error: file is empty"), std::string::npos) << c.err;
  fs::path ws = t.write("blank.frag", "\n  \n\t\n");
  EXPECT_NE(first_error(resolve(ws).diags), nullptr);
}

TEST(foundationBadInput, CrlfAcceptedWithRightLines) {
  ft::TempDir t;
  t.write("inc.glsl", "// one\r\n// two\r\n\r\nfloat inc_ok = 1.0;\r\nfloat inc_bad() { return crlf_undeclared5; }\r\n");
  fs::path f = t.write("crlf.frag",
                       "// crlf\r\n\r\n\r\nvoid main() {\r\n"
                       "  SK_FRAG_COLOR = vec4(crlf_main5);\r\n}\r\n");
  fs::path g = t.write("crlf2.frag", "// crlf\r\n#include \"inc.glsl\"\r\nvoid main() {}\r\n");
  sk::Diagnostic err;
  auto src = sk::read_source(f, &err);
  ASSERT_TRUE(src);
  EXPECT_EQ(src->text.find('\r'), std::string::npos);
  EXPECT_EQ(src->text, "// crlf\n\n\nvoid main() {\n  SK_FRAG_COLOR = vec4(crlf_main5);\n}\n");
  for (const fs::path& entry : {f, g}) {
    sk::VariantRequest rq;
    rq.source = entry;
    rq.target = *sk::parse_target("450");
    sk::Variant v = sk::generate_variant(rq);
    ASSERT_TRUE(v.ok());
    std::vector<sk::StageText> st{{sk::Stage::Fragment, &v.text_plain, &v.map, "x"}};
    auto g2 = sk::glslang_validate(rq.target, st, false);
    bool at5 = false;
    for (const auto& d : g2.diags)
      if (d.message.find("crlf_") != std::string::npos)
        at5 = at5 || (d.file == disp(entry == f ? f : t / "inc.glsl") && d.line == 5);
    EXPECT_TRUE(at5) << entry;
  }
  auto c = validate(f);
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.err.find("crlf.frag:5: error: 'crlf_main5' : undeclared identifier"), std::string::npos) << c.err;
  auto c1 = validate(g);
  EXPECT_EQ(c1.code, 1);
  EXPECT_NE(c1.err.find("inc.glsl:5: error: 'crlf_undeclared5'"), std::string::npos) << c1.err;
  // Lone CR too.
  fs::path cr = t.write("cr.frag", "// a\r// b\r\rvoid main() {\r  SK_FRAG_COLOR = vec4(cr_bad5);\r}\r");
  auto c2 = validate(cr);
  EXPECT_EQ(c2.code, 1);
  EXPECT_NE(c2.err.find("cr.frag:5:"), std::string::npos) << c2.err;
  // A clean CRLF file passes.
  fs::path ok = t.write("ok.frag", "void main() {\r\n  SK_FRAG_COLOR = vec4(1.0);\r\n}\r\n");
  EXPECT_EQ(validate(ok).code, 0);
}

TEST(foundationBadInput, NulByte) {
  ft::TempDir t;
  fs::path f = t.write("bin.frag", std::string("void main() {}\n// x\nab\0cd\n", 25));
  auto r = resolve(f);
  const auto* d = first_error(r.diags);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->file, disp(f));
  EXPECT_EQ(d->line, 3);
  EXPECT_EQ(d->column, 3);
  EXPECT_NE(d->message.find("NUL byte"), std::string::npos);
  auto c = validate(f);
  EXPECT_NE(c.code, 0);
  EXPECT_LT(c.code, 128);
  EXPECT_NE(c.err.find("bin.frag:3:3: error: NUL byte"), std::string::npos) << c.err;
}

TEST(foundationBadInput, FiftyMegabyteFile) {
  ft::TempDir t;
  std::string line = "// padding line of a file far too large to be a shader source......\n";
  std::string big;
  big.reserve(50u << 20);
  while (big.size() < (50u << 20)) big += line;
  fs::path f = t.write("big.frag", big);
  big.clear();
  auto r = resolve(f);
  const auto* d = first_error(r.diags);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->file, disp(f));
  EXPECT_NE(d->message.find("file is too large"), std::string::npos);
  EXPECT_NE(d->message.find("the limit is 16777216 bytes"), std::string::npos);
  auto c = validate(f);
  EXPECT_NE(c.code, 0);
  EXPECT_LT(c.code, 128);
  EXPECT_NE(c.err.find("big.frag: error: file is too large"), std::string::npos) << c.err;
  // Included, it is reported with the #include that pulled it in.
  fs::path m = t.write("m.frag", "\n#include \"big.frag\"\n");
  auto rm = resolve(m);
  ASSERT_GE(rm.diags.size(), 2u);
  EXPECT_EQ(rm.diags[0].file, disp(f));
  EXPECT_EQ(rm.diags[1].file, disp(m));
  EXPECT_EQ(rm.diags[1].line, 2);
}

TEST(foundationBadInput, OneMegabyteLine) {
  ft::TempDir t;
  fs::path f = t.write("long.frag", "void main() {}\n// ok\n//" + std::string(1u << 20, 'x') + "\n");
  auto r = resolve(f);
  const auto* d = first_error(r.diags);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->file, disp(f));
  EXPECT_EQ(d->line, 3);
  EXPECT_NE(d->message.find("line is too long"), std::string::npos);
  auto c = validate(f);
  EXPECT_NE(c.code, 0);
  EXPECT_LT(c.code, 128);
  EXPECT_NE(c.err.find("long.frag:3: error: line is too long"), std::string::npos) << c.err;
}

TEST(foundationBadInput, IncludeWithoutClosingQuote) {
  ft::TempDir t;
  fs::path f = t.write("q.frag", "// q\n\n  #include \"b.glsl\nvoid main() {}\n");
  auto c = validate(f);
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.err.find("q.frag:3:19: error: missing closing '\"' in #include"), std::string::npos)
      << c.err;
}

TEST(foundationBadInput, NonUtf8FileNameIsEscaped) {
  ft::TempDir t;
  std::string name = "bad\xFFname.frag";
  fs::path f = t.write(name, "// x\n#include \"nowhere.glsl\"\nvoid main() {}\n");
  ASSERT_TRUE(fs::exists(f));
  auto r = resolve(f);
  const auto* d = first_error(r.diags);
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->file.find("bad\\xFFname.frag"), std::string::npos) << d->file;
  EXPECT_TRUE(sk::is_utf8(d->file));
  EXPECT_EQ(d->line, 2);
  EXPECT_TRUE(sk::is_utf8(sk::format_json(r.diags)));
  auto c = validate(f);
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.err.find("bad\\xFFname.frag:2:10: error: cannot find \"nowhere.glsl\""),
            std::string::npos)
      << c.err;
  // A missing file with such a name, and a JSON report, stay printable.
  auto m = run_cli("validate --no-mesa " + shell_quote("gone\xFF.frag"), t.path());
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.err.find("gone\\xFF.frag: error: no such file"), std::string::npos) << m.err;
  auto j = run_cli("--format json validate --no-mesa --target 450 " + shell_quote(name), t.path());
  EXPECT_EQ(j.code, 1);
  EXPECT_NE(j.out.find("bad\\\\xFFname.frag"), std::string::npos) << j.out;
}

TEST(foundationBadInput, NonUtf8Content) {
  ft::TempDir t;
  fs::path f = t.write("latin1.frag", "void main() {}\n// caf\xE9 au lait\n");
  auto r = resolve(f);
  const auto* d = first_error(r.diags);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->file, disp(f));
  EXPECT_EQ(d->line, 2);
  EXPECT_EQ(d->column, 7);
  EXPECT_NE(d->message.find("invalid UTF-8"), std::string::npos);
  auto c = validate(f);
  EXPECT_NE(c.code, 0);
  EXPECT_LT(c.code, 128);
  EXPECT_NE(c.err.find("latin1.frag:2:7: error: invalid UTF-8"), std::string::npos) << c.err;
  // Valid multi-byte UTF-8 in a comment is fine; truncated sequences are not.
  EXPECT_TRUE(sk::is_utf8("caf\xC3\xA9"));
  EXPECT_FALSE(sk::is_utf8("caf\xC3"));
  EXPECT_FALSE(sk::is_utf8("\xED\xA0\x80"));  // surrogate
  EXPECT_FALSE(sk::is_utf8("\xC0\xAF"));      // overlong
}

}  // namespace
