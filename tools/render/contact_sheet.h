// Contact sheets: a grid of renders over one or two parameters, composed into one labelled
// image. The spec is PARAM=FROM:TO:STEPS[:log][,PARAM2=FROM:TO:STEPS[:log]]: the first
// parameter runs along the columns, the second down the rows; ":log" spaces the values
// geometrically (for the Ashikhmin-Shirley exponents, 10 .. 10000).
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/draw.h"

namespace sk {

struct SheetAxis {
  std::string name;  // as written: a uniform (roughness, sk_nu, ...) or "shininess"
  double from = 0, to = 1;
  int steps = 2;
  bool log = false;
  std::vector<double> values() const;
};

// Parses the --sheet value. False with *err (naming the faulty piece) on bad input:
// 1 or 2 axes, steps 1..16, log needs FROM and TO > 0.
bool parse_sheet_spec(const std::string& text, std::vector<SheetAxis>* axes, std::string* err);

// A value as a label shows it: up to 5 significant digits ("0.3", "5000").
std::string format_value(double v);

// Composes cells (row-major, all the same size) into cols x rows with a label strip under
// each cell and a title strip above the grid. Images are in GL order (row 0 at the bottom).
Image compose_sheet(const std::vector<Image>& cells, int cols, int rows,
                    const std::vector<std::string>& labels, const std::string& title,
                    glm::vec3 background);

// One render with a caption strip under it (the gallery's single pictures).
Image add_caption(const Image& img, const std::string& caption, glm::vec3 background);

}  // namespace sk
