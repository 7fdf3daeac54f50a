// A labelled scatter plot written as SVG by hand (no plotting library): one <circle
// class="point"> and one <text> per point, log or linear axes with decade ticks.
#pragma once
#include <string>
#include <vector>

#include "common/xml_escape.h"

namespace sk {

struct PlotPoint {
  std::string label;
  double x = 0, y = 0;
  std::string group;  // colour key ("shadekit", "lygia", "stackgl", ...)
};

struct PlotSpec {
  std::string title, x_label, y_label;
  bool log_x = true, log_y = true;
  int width = 960, height = 640;
};

// Non-positive values on a log axis are drawn at the axis floor (a decade below the smallest
// positive value) and their label gets " (<= floor)". Non-finite values go to the top/right edge.
std::string svg_scatter(const std::vector<PlotPoint>& points, const PlotSpec& spec);


}  // namespace sk
