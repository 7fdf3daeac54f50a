// run_shader_tests: one isolated child, per-file watchdog, a fresh child after a timeout.
#include <gtest/gtest.h>

#include "piglit/piglit.h"
#include "test_util.h"

using namespace sk::piglit;

TEST(piglit_isolation, InfiniteLoopTimesOutAndTheNextFileRuns) {
  PiglitOptions o;
  o.timeout_seconds = 2;
  std::vector<std::filesystem::path> files = {piglit_test::fixture("solid_green.shader_test"),
                                              piglit_test::fixture("infinite_loop.shader_test"),
                                              piglit_test::fixture("solid_green.shader_test"),
                                              piglit_test::fixture("wrong_probe.shader_test")};
  auto results = run_shader_tests(files, o);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(results[0].verdict, Verdict::Pass) << results[0].message;
  EXPECT_EQ(results[1].verdict, Verdict::Fail);
  EXPECT_TRUE(results[1].timed_out);
  EXPECT_NE(results[1].message.find("timeout"), std::string::npos) << results[1].message;
  EXPECT_EQ(results[2].verdict, Verdict::Pass) << results[2].message;
  EXPECT_EQ(results[3].verdict, Verdict::Fail);
  EXPECT_NE(results[3].message.find("Observed"), std::string::npos);
  EXPECT_EQ(results[3].path, files[3]);
}

TEST(piglit_isolation, ResultsComeBackInOrderWithTimes) {
  std::vector<std::filesystem::path> files = {
      piglit_test::fixture("vertex_data.shader_test"),
      piglit_test::write_test("iso_skip", "[require]\nGL_ARB_nonexistent_extension\n[fragment shader]\n"),
      piglit_test::write_test("iso_bad", "[fragment shader]\n[test]\nfrobnicate 1\n")};
  auto results = run_shader_tests(files, {});
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].verdict, Verdict::Pass) << results[0].message;
  EXPECT_GT(results[0].seconds, 0);
  EXPECT_EQ(results[1].verdict, Verdict::Skip);
  EXPECT_EQ(results[2].verdict, Verdict::Fail);
  EXPECT_TRUE(results[2].malformed);
  EXPECT_EQ(results[2].line, 3);
}
