#include "bench/svg_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace sk {

namespace {

struct Axis {
  bool log;
  double lo, hi;  // in axis units (log10 when log)
  double map(double v, double a, double b) const {
    double u = log ? std::log10(v) : v;
    return a + (u - lo) / (hi - lo) * (b - a);
  }
};

Axis make_axis(const std::vector<double>& vs, bool log) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : vs) {
    if (!std::isfinite(v) || (log && v <= 0)) continue;
    double u = log ? std::log10(v) : v;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (log) {
    lo = std::floor(lo) - 1;  // one decade of room: the floor for non-positive values
    hi = std::ceil(hi + 1e-9);
    if (hi <= lo + 1) hi = lo + 2;
  } else {
    double pad = (hi - lo) * 0.05 + (hi == lo ? 1 : 0);
    lo -= pad;
    hi += pad;
  }
  return {log, lo, hi};
}

double place(double v, const Axis& a, bool* clamped) {
  *clamped = false;
  if (!std::isfinite(v)) {
    *clamped = true;
    return a.log ? std::pow(10.0, a.hi) : a.hi;
  }
  if (a.log && v <= std::pow(10.0, a.lo)) {
    *clamped = true;
    return std::pow(10.0, a.lo);
  }
  return v;
}

}  // namespace

std::string svg_scatter(const std::vector<PlotPoint>& pts, const PlotSpec& sp) {
  std::vector<double> xs, ys;
  for (const auto& p : pts) {
    xs.push_back(p.x);
    ys.push_back(p.y);
  }
  Axis ax = make_axis(xs, sp.log_x), ay = make_axis(ys, sp.log_y);
  const double L = 90, R = sp.width - 30.0, T = 50, B = sp.height - 60.0;
  std::string s = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n"
      "<rect x=\"0\" y=\"0\" width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"24\" font-size=\"15\" text-anchor=\"middle\">{3}</text>\n",
      sp.width, sp.height, sp.width / 2, xml_escape(sp.title));
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", L, T, R - L, B - T);
  auto ticks = [&](const Axis& a, bool xaxis) {
    double step = a.log ? 1 : std::pow(10.0, std::floor(std::log10((a.hi - a.lo) / 2)));
    for (double u = std::ceil(a.lo / step) * step; u <= a.hi + 1e-9; u += step) {
      double v = a.log ? std::pow(10.0, u) : u;
      std::string lab = a.log ? fmt::format("1e{}", static_cast<int>(std::lround(u))) : fmt::format("{:g}", v);
      if (xaxis) {
        double x = a.map(v, L, R);
        s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/>"
                         "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n", x, T, B, B + 16, lab);
      } else {
        double y = a.map(v, B, T);
        s += fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>"
                         "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n", L, y, R, L - 6, y + 4, lab);
      }
    }
  };
  ticks(ax, true);
  ticks(ay, false);
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", (L + R) / 2, sp.height - 20, xml_escape(sp.x_label));
  s += fmt::format("<text x=\"20\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 20 {0})\">{1}</text>\n",
                   (T + B) / 2, xml_escape(sp.y_label));
  static const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  std::map<std::string, std::string> colour;
  for (const auto& p : pts)
    if (!colour.count(p.group)) colour[p.group] = palette[colour.size() % 6];
  int i = 0;
  for (const auto& p : pts) {
    bool cx = false, cy = false;
    double x = ax.map(place(p.x, ax, &cx), L, R), y = ay.map(place(p.y, ay, &cy), B, T);
    std::string lab = p.label + (cy ? " (y <= floor)" : "") + (cx ? " (x <= floor)" : "");
    s += fmt::format("<circle class=\"point\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"><title>{}: x={:g}, y={:g}</title></circle>\n",
                     x, y, colour[p.group], xml_escape(lab), p.x, p.y);
    s += fmt::format("<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"9\">{}</text>\n", x + 6,
                     y - 4 + (i % 3) * 4.0, xml_escape(lab));
    ++i;
  }
  int k = 0;
  for (const auto& [g, c] : colour) {
    s += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"{}\"/><text x=\"{}\" y=\"{}\">{}</text>\n", R - 110,
                     T + 14 + 16 * k, c, R - 100, T + 18 + 16 * k, xml_escape(g));
    ++k;
  }
  s += "</svg>\n";
  return s;
}

}  // namespace sk
