// shadekit::Watcher on a copy of the bundled package: exactly the programs that read an
// edited file, for in-place writes and for saves by rename-over; rebuilt sources.
#include <gtest/gtest.h>

#include <algorithm>

#include "api_util.h"
#include "shadekit/watch.h"

namespace {

namespace fs = std::filesystem;
using Programs = std::vector<std::string>;

const Programs kAll{"lambert", "uber", "uber-oren-nayar-cook-torrance", "gouraud", "toon"};

struct Fixture {
  ft::TempDir dir;
  shadekit::Package package;
  fs::path glsl;
  explicit Fixture() : package(shadekit::Package::from_manifest(apitest::copy_package(dir).string())) {
    glsl = dir / "glsl";
  }
  std::string text(const std::string& rel) const { return ft::read_file(glsl / rel); }
};

// Every wait is bounded: a missed event fails the test instead of hanging it.
shadekit::WatchUpdate next_update(shadekit::Watcher& w) {
  std::optional<shadekit::WatchUpdate> u = w.wait(10000);
  if (!u) {
    ADD_FAILURE() << "no update within 10 s";
    return {};
  }
  return *u;
}

shadekit::WatchOptions report_only() {
  shadekit::WatchOptions o;
  o.rebuild = false;
  return o;
}

TEST(apiWatch, WatchesEveryDependency) {
  Fixture f;
  shadekit::Watcher w(f.package, report_only());
  ASSERT_TRUE(w.ok()) << w.error();
  auto files = w.watched_files();
  auto has = [&](const std::string& rel) {
    return std::find(files.begin(), files.end(), (f.glsl / rel).lexically_normal().string()) != files.end();
  };
  EXPECT_TRUE(has("shadekit/common.glsl"));
  EXPECT_TRUE(has("programs/lambert/lambert.vert"));
  EXPECT_TRUE(has("programs/include/models.glsl"));
  EXPECT_EQ(w.affected_by((f.glsl / "shadekit/common.glsl").string()), kAll);
}

TEST(apiWatch, AffectedProgramsInPlaceAndByRename) {
  Fixture f;
  shadekit::Watcher w(f.package, report_only());
  ASSERT_TRUE(w.ok()) << w.error();
  // common.glsl: every program reads it.
  apitest::save_in_place(f.glsl / "shadekit/common.glsl", f.text("shadekit/common.glsl") + "// edit 1\n");
  shadekit::WatchUpdate u = next_update(w);
  EXPECT_EQ(u.programs, kAll);
  EXPECT_EQ(u.changed_files, (std::vector<std::string>{(f.glsl / "shadekit/common.glsl").string()}));
  EXPECT_TRUE(u.results.empty());  // report only
  apitest::save_by_rename(f.glsl / "shadekit/common.glsl", f.text("shadekit/common.glsl") + "// edit 2\n");
  EXPECT_EQ(next_update(w).programs, kAll);

  // Modules only some programs read (the depfiles of `shadekit build --depfile` agree).
  const std::vector<std::pair<std::string, Programs>> cases{
      {"shadekit/toon.glsl", Programs{"uber", "toon"}},
      {"shadekit/lambert.glsl", Programs{"lambert", "uber", "gouraud"}},
      {"shadekit/cook_torrance.glsl", Programs{"uber", "uber-oren-nayar-cook-torrance"}},
      {"programs/include/light_vector.glsl", Programs{"uber", "uber-oren-nayar-cook-torrance", "gouraud"}},
  };
  for (const auto& [rel, expected] : cases) {
    SCOPED_TRACE(rel);
    apitest::save_by_rename(f.glsl / rel, f.text(rel) + "// renamed over\n");
    EXPECT_EQ(next_update(w).programs, expected);
    apitest::save_in_place(f.glsl / rel, f.text(rel) + "// in place\n");
    EXPECT_EQ(next_update(w).programs, expected);
  }
  // A file no program reads, and an editor's temporary file: nothing to report.
  f.dir.write("glsl/shadekit/notes.txt", "not a module\n");
  f.dir.write("glsl/shadekit/.common.glsl.swp", "x");
  EXPECT_FALSE(w.wait(300).has_value());
}

TEST(apiWatch, RebuildsWithNewSources) {
  Fixture f;
  shadekit::WatchOptions o;
  o.targets = {"450", "120"};
  shadekit::Watcher w(f.package, o);
  ASSERT_TRUE(w.ok()) << w.error();
  apitest::save_by_rename(f.glsl / "shadekit/toon.glsl", f.text("shadekit/toon.glsl") + "// marker 1234\n");
  shadekit::WatchUpdate u = next_update(w);
  ASSERT_EQ(u.results.size(), u.programs.size() * 2);
  for (const auto& r : u.results) {
    SCOPED_TRACE(r.program + " " + r.target);
    ASSERT_TRUE(r.ok);
    bool seen = false;
    for (const auto& s : r.stages) seen = seen || s.text.find("// marker 1234") != std::string::npos;
    EXPECT_TRUE(seen);
  }
  // A broken edit: diagnostics, no sources; fixing it brings the sources back.
  std::string good = f.text("shadekit/toon.glsl");
  apitest::save_by_rename(f.glsl / "shadekit/toon.glsl", good + "float sk_oops() { return sk_undefined_name; }\n");
  u = next_update(w);
  ASSERT_FALSE(u.results.empty());
  for (const auto& r : u.results) {
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.stages.empty());
    EXPECT_FALSE(r.diagnostics.empty());
  }
  apitest::save_by_rename(f.glsl / "shadekit/toon.glsl", good);
  u = next_update(w);
  for (const auto& r : u.results) EXPECT_TRUE(r.ok) << r.program << " " << r.target;
}

TEST(apiWatch, RemovedAndRecreatedFileStaysWatched) {
  Fixture f;
  shadekit::Watcher w(f.package, report_only());
  std::string text = f.text("shadekit/toon.glsl");
  fs::remove(f.glsl / "shadekit/toon.glsl");
  EXPECT_EQ(next_update(w).programs, (Programs{"uber", "toon"}));
  apitest::save_in_place(f.glsl / "shadekit/toon.glsl", text);
  EXPECT_EQ(next_update(w).programs, (Programs{"uber", "toon"}));
}

TEST(apiWatch, InMemoryPackageIsNotWatched) {
  shadekit::Sources s;
  s.files = {{"a.vert", "void main() { gl_Position = SK_FTRANSFORM(); }\n"},
             {"a.frag", "void main() { SK_FRAG_COLOR = vec4(1.0); }\n"}};
  s.programs = {{"a", "a.vert", "a.frag", {}, {}}};
  shadekit::Package p = shadekit::Package::from_sources(s);
  shadekit::Watcher w(p);
  EXPECT_FALSE(w.ok());
  EXPECT_FALSE(w.error().empty());
  EXPECT_FALSE(w.wait(10).has_value());
}

}  // namespace
