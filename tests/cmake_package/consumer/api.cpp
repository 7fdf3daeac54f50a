// Links the run-time API library through the imported target shadekit::shadekit.
#include <cstdio>

#include <shadekit/shadekit.h>

int main() {
  shadekit::Diagnostic d;
  d.file = "shadekit/common.glsl";
  d.line = 3;
  d.column = 7;
  d.message = "example";
  std::printf("%s\n", shadekit::format_diagnostic(d).c_str());
  return 0;
}
