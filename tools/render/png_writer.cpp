#include "render/png_writer.h"

// The one translation unit with stb's implementations.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

#include <cmath>
#include <cstdint>
#include <vector>

#include "common/source_file.h"

namespace sk {

namespace {

std::uint8_t to8(float v) {
  if (!(v > 0.0f)) return 0;  // NaN and negatives
  if (v >= 1.0f) return 255;
  return static_cast<std::uint8_t>(std::lround(v * 255.0f));
}

void append(void* ctx, void* data, int size) {
  static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

std::string encode_png(const Image& img) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(img.width) * img.height * 3);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float* s = &img.rgba[(static_cast<std::size_t>(img.height - 1 - y) * img.width + x) * 4];
      std::uint8_t* d = &px[(static_cast<std::size_t>(y) * img.width + x) * 3];
      for (int c = 0; c < 3; ++c) d[c] = to8(s[c]);
    }
  std::string out;
  stbi_write_png_compression_level = 9;
  stbi_write_png_to_func(append, &out, img.width, img.height, 3, px.data(), img.width * 3);
  return out;
}

bool write_png(const std::filesystem::path& path, const Image& img, std::string* err) {
  std::string bytes = encode_png(img);
  if (bytes.empty()) {
    *err = "cannot encode the PNG";
    return false;
  }
  return write_file_atomic(path, bytes, err);
}

bool read_png(const std::filesystem::path& path, Image* out, std::string* err) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.string().c_str(), &w, &h, &n, 4);
  if (!data) {
    *err = std::string("cannot read PNG: ") + stbi_failure_reason();
    return false;
  }
  out->width = w;
  out->height = h;
  out->rgba.assign(static_cast<std::size_t>(w) * h * 4, 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c)
        out->rgba[(static_cast<std::size_t>(h - 1 - y) * w + x) * 4 + c] =
            static_cast<float>(data[(static_cast<std::size_t>(y) * w + x) * 4 + c]) / 255.0f;
  stbi_image_free(data);
  return true;
}

Image quantize8(const Image& img) {
  Image q = img;
  for (std::size_t i = 0; i < q.rgba.size(); ++i)
    q.rgba[i] = (i % 4 == 3) ? 1.0f : static_cast<float>(to8(q.rgba[i])) / 255.0f;
  return q;
}

}  // namespace sk
