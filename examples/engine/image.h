// PNG output: 8-bit RGB, top row first, each channel clamped to [0, 1] and rounded, written
// to a temporary file and renamed over the target, so a reader never sees half a picture.
#pragma once
#include <string>

#include "renderer.h"

namespace engine {

bool write_png(const std::string& path, const Image& img, std::string* error);

}  // namespace engine
