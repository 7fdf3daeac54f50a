// The main of every gtest binary (tests/CMakeLists.txt, shadekit_gtest): gtest's own, except
// that a process which made a GL context in process leaves without running exit handlers.
// Mesa 22.3.6's OSMesa/llvmpipe exit handler can deadlock: it joins a rasterizer thread that
// waits at a barrier (seen 1 run in ~40 of piglit_runner.LinkErrorWithBadShaderPasses on a
// loaded 2-core machine: the test passed, the process never ended). Under the sanitizers the
// leak check, which runs at exit, is run here first.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>

#include "gl/context.h"

extern "C" int __lsan_do_recoverable_leak_check() __attribute__((weak));

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  int rc = RUN_ALL_TESTS();
  if (!sk::gl::process_has_context()) return rc;
  if (__lsan_do_recoverable_leak_check && __lsan_do_recoverable_leak_check() != 0) rc = 1;
  std::fflush(nullptr);
  _exit(rc);
}
