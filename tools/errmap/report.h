// What `shadekit errmap` writes per map (docs/errmap.md): the CSV of the grid, the two PNGs
// (log10 E and the value, one pixel per cell, theta_h to the right and theta_d up), the SVG
// that shows both with axes and colour bars, and the one-line summary. Everything is a pure
// function of the map, so the same run on the same renderer gives the same bytes.
#pragma once
#include <string>
#include <vector>

#include "errmap/errmap.h"

namespace sk::errmap {

struct Context {
  const Request* req = nullptr;
  const Prepared* prep = nullptr;
  std::string renderer;
};

// "sk_cook_torrance_roughness-0.1_F0-0.04": the file name of a map without extension.
std::string stem(const Request& req, const std::vector<double>& params);
// "roughness=0.1 F0=0.04" ("" without parameters).
std::string params_label(const Request& req, const std::vector<double>& params);

// The worst cell of a map: the largest E (the first in row-major order on ties); -1 when no
// cell is inside.
struct Worst {
  long cell = -1;
  double E = 0;
  int above = 0;       // inside cells with E > 16 (non-finite included)
  int inside = 0;
  double max_value = 0;
};
Worst worst(const Context& c, const Map& m);

std::string csv_text(const Context& c, const Map& m);
std::string summary_line(const Context& c, const Map& m);
std::string e_png(const Context& c, const Map& m);       // PNG bytes
std::string value_png(const Context& c, const Map& m);   // PNG bytes
// Both images (embedded as data URIs, so the file stands alone), axes, colour bars, legend.
std::string svg_text(const Context& c, const Map& m, const std::string& e_png_bytes,
                     const std::string& value_png_bytes);

// Number formatting: "nan", "inf", "-inf", else {:.<digits>g}.
std::string num(double v, int digits);

}  // namespace sk::errmap
