// Small multiples for the bench pages: one panel per model, each implementation of it (ours,
// its variants, the naive twin, the peers) a point of cost against error, on axes shared by
// every panel so panels compare at a glance. Labels sit in a column beside each panel's plot
// area, in the order of their points' heights, joined to them by leader lines: they never cover
// a point or each other, however close the points are.
#pragma once
#include <string>
#include <vector>

#include "bench/svg_plot.h"

namespace sk {

struct Panel {
  std::string title;
  std::vector<PlotPoint> points;
};

struct PanelSpec {
  std::string title, x_label, y_label, note;
  int columns = 2;
  int plot_width = 230, plot_height = 190, label_width = 190;
  double label_step = 11;  // px between label baselines (font 9 px)
};

std::string svg_panels(const std::vector<Panel>& panels, const PanelSpec& spec);

// Label baselines for points at heights ys (px, top = small), in [top, bottom]: each as close to
// its point as the others allow, at least `step` apart, in the points' order. Exposed for tests.
std::vector<double> spread_labels(const std::vector<double>& ys, double top, double bottom, double step);

}  // namespace sk
