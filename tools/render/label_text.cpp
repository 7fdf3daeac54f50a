#include "render/label_text.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wconversion"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>
#include <vector>

namespace sk {

void fill_rect(Image& img, int x, int y, int w, int h, glm::vec3 color) {
  int x0 = std::max(0, x), x1 = std::min(img.width, x + w);
  int y0 = std::max(0, y), y1 = std::min(img.height, y + h);
  for (int yy = y0; yy < y1; ++yy)
    for (int xx = x0; xx < x1; ++xx) {
      float* p = &img.rgba[(static_cast<std::size_t>(img.height - 1 - yy) * img.width + xx) * 4];
      p[0] = color.r, p[1] = color.g, p[2] = color.b, p[3] = 1.0f;
    }
}

void draw_label(Image& img, int x, int y, const std::string& text, glm::vec3 color, int scale) {
  std::string t = text;  // stb_easy_font takes a mutable char*
  std::vector<char> buf(t.size() * 270 + 16);  // ~270 bytes per character in the worst case
  int quads = stb_easy_font_print(0, 0, t.data(), nullptr, buf.data(), static_cast<int>(buf.size()));
  // Each quad: 4 vertices of (x, y, z float; colour 4 bytes) = 16 bytes; axis-aligned.
  for (int q = 0; q < quads; ++q) {
    const float* v = reinterpret_cast<const float*>(buf.data() + q * 64);
    float qx0 = v[0], qy0 = v[1], qx1 = v[0], qy1 = v[1];
    for (int k = 1; k < 4; ++k) {
      qx0 = std::min(qx0, v[k * 4]), qx1 = std::max(qx1, v[k * 4]);
      qy0 = std::min(qy0, v[k * 4 + 1]), qy1 = std::max(qy1, v[k * 4 + 1]);
    }
    int rx = x + static_cast<int>(std::lround(qx0 * scale)), ry = y + static_cast<int>(std::lround(qy0 * scale));
    int rw = static_cast<int>(std::lround((qx1 - qx0) * scale)), rh = static_cast<int>(std::lround((qy1 - qy0) * scale));
    fill_rect(img, rx, ry, std::max(rw, 1), std::max(rh, 1), color);
  }
}

int label_width(const std::string& text, int scale) {
  std::string t = text;
  return stb_easy_font_width(t.data()) * scale;
}

int label_height(const std::string& text, int scale) {
  std::string t = text;
  return stb_easy_font_height(t.data()) * scale;
}

}  // namespace sk
