// Reports: once per location across targets, SARIF 2.1.0 structure, suppressions (source and
// manifest), rule levels.
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "lint_helpers.h"

namespace sk::lint::test {

namespace {

const char* kHazard =
    "uniform vec3 u_n;\nuniform vec3 u_l;\n"
    "void main() {\n  float c = acos(dot(u_n, u_l));\n  SK_FRAG_COLOR = vec4(c);\n}\n";

TEST(lint_report, OneFindingPerLocationAcrossTargets) {
  auto r = lint_text("once.frag", kHazard, {"120", "150", "330", "450", "100es", "300es"});
  ASSERT_EQ(count(r, "acos-domain"), 1) << dump(r);
  const Finding& f = r.findings[0];
  EXPECT_NE(f.file.find("once.frag"), std::string::npos);
  EXPECT_EQ(f.line, 4);
  EXPECT_EQ(f.column, 13);
  EXPECT_EQ(f.level, Level::Error);
  EXPECT_NE(format_text(r).find("once.frag:4:13: error: acos of a dot product"), std::string::npos) << format_text(r);
}

TEST(lint_report, SarifHasTheRequiredFields) {
  auto r = lint_text("sarif.frag", kHazard);
  auto j = nlohmann::json::parse(format_sarif(r));
  EXPECT_EQ(j["version"], "2.1.0");
  EXPECT_TRUE(j["$schema"].is_string());
  ASSERT_TRUE(j["runs"].is_array());
  ASSERT_EQ(j["runs"].size(), 1u);
  const auto& run = j["runs"][0];
  const auto& drv = run["tool"]["driver"];
  EXPECT_TRUE(drv["name"].is_string());
  ASSERT_TRUE(drv["rules"].is_array());
  EXPECT_EQ(drv["rules"].size(), rules().size());
  for (const auto& rule : drv["rules"]) {
    EXPECT_TRUE(rule["id"].is_string());
    EXPECT_TRUE(rule["shortDescription"]["text"].is_string());
    EXPECT_TRUE(rule["help"]["text"].is_string());
  }
  ASSERT_TRUE(run["results"].is_array());
  ASSERT_FALSE(run["results"].empty());
  for (const auto& res : run["results"]) {
    EXPECT_TRUE(res["ruleId"].is_string());
    std::string level = res["level"];
    EXPECT_TRUE(level == "error" || level == "warning" || level == "note" || level == "none");
    EXPECT_TRUE(res["message"]["text"].is_string());
    ASSERT_TRUE(res["locations"].is_array());
    const auto& pl = res["locations"][0]["physicalLocation"];
    EXPECT_TRUE(pl["artifactLocation"]["uri"].is_string());
    EXPECT_GE(pl["region"]["startLine"].get<int>(), 1);
    EXPECT_GE(pl["region"]["startColumn"].get<int>(), 1);
  }
  auto js = nlohmann::json::parse(format_json(r));
  EXPECT_EQ(js["errors"], 1);
}

TEST(lint_suppress, SameLineAndNextLineWithReason) {
  std::string same = std::string(kHazard).replace(std::string(kHazard).find("u_l));") + 6, 0,
                                                   "  // shadekit-lint: ignore acos-domain unit vectors by contract");
  auto r = lint_text("sup_same.frag", same);
  EXPECT_EQ(count(r, "acos-domain"), 0) << dump(r);
  EXPECT_EQ(count(r, "unused-suppression"), 0) << dump(r);
  std::string next = std::string(kHazard).replace(std::string(kHazard).find("  float c"), 0,
                                                   "  // shadekit-lint: ignore acos-domain checked by the caller\n");
  r = lint_text("sup_next.frag", next);
  EXPECT_EQ(count(r, "acos-domain"), 0) << dump(r);
  EXPECT_TRUE(r.findings.empty()) << dump(r);
}

TEST(lint_suppress, WithoutReasonSuppressesNothing) {
  std::string s = std::string(kHazard).replace(std::string(kHazard).find("  float c"), 0,
                                                "  // shadekit-lint: ignore acos-domain\n");
  auto r = lint_text("sup_noreason.frag", s);
  EXPECT_EQ(count(r, "acos-domain"), 1) << dump(r);
  EXPECT_EQ(count(r, "bad-suppression"), 1) << dump(r);
}

TEST(lint_suppress, UnusedSuppressionIsReported) {
  std::string s = "// shadekit-lint: ignore div-by-zero nothing to see\nvoid main() { SK_FRAG_COLOR = vec4(1.0); }\n";
  auto r = lint_text("sup_unused.frag", s);
  ASSERT_EQ(count(r, "unused-suppression"), 1) << dump(r);
  EXPECT_EQ(r.findings[0].line, 1);
}

TEST(lint_suppress, ManifestSuppressionAndRuleLevels) {
  write("mpkg/p.vert", "void main() { gl_Position = SK_FTRANSFORM(); }\n");
  write("mpkg/p.frag", kHazard);
  write("mpkg/manifest.toml",
        "[package]\nname = \"t\"\nversion = \"1\"\n[build]\ntargets = [\"330\"]\n"
        "[[program]]\nname = \"p\"\nvertex = \"p.vert\"\nfragment = \"p.frag\"\n"
        "[lint]\nsuppress = [{ rule = \"acos-domain\", file = \"p.frag\", reason = \"unit by contract\" },\n"
        "            { rule = \"tan-pole\", file = \"p.frag\", reason = \"stale\" }]\n"
        "rules = { unused-suppression = \"error\" }\n");
  Manifest m = load_manifest(temp_dir() / "mpkg/manifest.toml");
  ASSERT_EQ(m.lint_suppress.size(), 2u);
  ASSERT_EQ(m.lint_rules.size(), 1u);
  LintOptions o;
  o.levels["unused-suppression"] = Level::Error;
  auto r = lint_manifest(m, {}, {}, o);
  EXPECT_EQ(count(r, "acos-domain"), 0) << dump(r);
  ASSERT_EQ(count(r, "unused-suppression"), 1) << dump(r);
  EXPECT_EQ(r.errors(), 1);
  o.levels["unused-suppression"] = Level::Off;
  o.levels["acos-domain"] = Level::Warning;
  m.lint_suppress.clear();
  r = lint_manifest(m, {}, {}, o);
  EXPECT_EQ(r.errors(), 0) << dump(r);
  EXPECT_EQ(count(r, "acos-domain"), 1) << dump(r);
}

TEST(lint_manifest_parse, RejectsUnknownLintKeys) {
  write("mbad/p.frag", kHazard);
  write("mbad/manifest.toml",
        "[package]\nname = \"t\"\nversion = \"1\"\n[[program]]\nname = \"p\"\nvertex = \"p.frag\"\n"
        "fragment = \"p.frag\"\n[lint]\nsupress = []\n");
  EXPECT_THROW(load_manifest(temp_dir() / "mbad/manifest.toml"), InputError);
}

}  // namespace

}  // namespace sk::lint::test
