// Compiled as C++17 (tests/api/CMakeLists.txt): the public headers must not need C++20 or
// any header outside the standard library and include/shadekit/.
#include "shadekit/shadekit.h"
#include "shadekit/watch.h"

static_assert(__cplusplus == 201703L, "this file checks the headers under C++17");

int shadekit_cxx17_check() {
  shadekit::WatchOptions o;
  shadekit::ProgramResult r;
  return static_cast<int>(o.build.defines.size() + r.stages.size());
}
