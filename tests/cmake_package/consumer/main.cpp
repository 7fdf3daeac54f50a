// Includes a generated header from the consumer's include path, as an engine would.
#include <cstdio>

#include "lambert.h"

int main() {
  namespace sk = shadekit::lambert;
  const auto vertex = sk::source(sk::Target::glsl450, sk::Stage::vertex);
  const auto fragment = sk::source(sk::Target::glsl450, sk::Stage::fragment);
  std::printf("lambert 450: vertex %zu bytes, fragment %zu bytes\n", vertex.size(), fragment.size());
  return vertex.empty() || fragment.empty();
}
