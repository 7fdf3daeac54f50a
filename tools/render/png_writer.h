// PNG files of rendered images through stb: 8-bit RGB, top row first (Image rows are in GL
// order, bottom first, and are flipped here), written atomically. read_png decodes one back
// (golden images in the tests).
#pragma once
#include <filesystem>
#include <string>

#include "render/draw.h"

namespace sk {

// The PNG bytes of an image: channels clamped to [0, 1] and rounded to 8 bits (NaN -> 0).
std::string encode_png(const Image& img);

// encode_png written through write_file_atomic. False with *err set.
bool write_png(const std::filesystem::path& path, const Image& img, std::string* err);

// Decodes a PNG (any channel count) into an Image with alpha 1 where absent. False with *err.
bool read_png(const std::filesystem::path& path, Image* out, std::string* err);

// An image rounded through 8 bits as encode_png stores it (for comparing with a PNG).
Image quantize8(const Image& img);

}  // namespace sk
