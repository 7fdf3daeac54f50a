// png_compare A.png B.png [--tolerance N]: compares two 8-bit PNGs channel by channel.
// Prints the largest difference (in 1/255 steps), how many channels differ and where the
// largest is; exits 0 when the sizes match and no channel differs by more than N (default 1),
// 1 when they differ more, 2 when a file cannot be read.
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

namespace {

struct Png {
  int w = 0, h = 0;
  std::unique_ptr<unsigned char, decltype(&stbi_image_free)> px{nullptr, stbi_image_free};
};

bool load(const char* path, Png* p) {
  int n = 0;
  p->px.reset(stbi_load(path, &p->w, &p->h, &n, 3));
  if (!p->px) std::fprintf(stderr, "png_compare: %s: %s\n", path, stbi_failure_reason());
  return p->px != nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && !(argc == 5 && std::strcmp(argv[3], "--tolerance") == 0)) {
    std::fprintf(stderr, "usage: png_compare A.png B.png [--tolerance N]\n");
    return 2;
  }
  const int tolerance = argc == 5 ? std::atoi(argv[4]) : 1;
  Png a, b;
  if (!load(argv[1], &a) || !load(argv[2], &b)) return 2;
  if (a.w != b.w || a.h != b.h) {
    std::printf("png_compare: %s is %dx%d, %s is %dx%d\n", argv[1], a.w, a.h, argv[2], b.w, b.h);
    return 1;
  }
  int worst = 0, wx = 0, wy = 0;
  long differing = 0;
  for (int y = 0; y < a.h; ++y)
    for (int x = 0; x < a.w; ++x)
      for (int c = 0; c < 3; ++c) {
        std::size_t i = (static_cast<std::size_t>(y) * a.w + x) * 3 + c;
        int d = std::abs(a.px.get()[i] - b.px.get()[i]);
        if (d) ++differing;
        if (d > worst) {
          worst = d;
          wx = x;
          wy = y;
        }
      }
  std::printf("png_compare: %dx%d, largest difference %d/255 (at %d,%d from the top left), %ld of %ld channels differ\n",
              a.w, a.h, worst, wx, wy, differing, 3L * a.w * a.h);
  return worst <= tolerance ? 0 : 1;
}
