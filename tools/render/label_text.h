// Small text drawn into an Image on the CPU (contact-sheet labels), with stb_easy_font's
// quad font: about 7 pixels high at scale 1, no texture, no GL.
#pragma once
#include <string>

#include <glm/glm.hpp>

#include "render/draw.h"

namespace sk {

// Draws text with its top-left corner at (x, y) counted from the image's TOP edge (as a
// picture is read), `scale` pixels per font unit. Pixels outside the image are clipped.
void draw_label(Image& img, int x, int y, const std::string& text, glm::vec3 color, int scale = 1);

// Width and height in pixels of the text at `scale`.
int label_width(const std::string& text, int scale = 1);
int label_height(const std::string& text, int scale = 1);

// Fills a rectangle (top-left origin, as draw_label) with a colour.
void fill_rect(Image& img, int x, int y, int w, int h, glm::vec3 color);

}  // namespace sk
