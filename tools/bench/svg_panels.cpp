#include "bench/svg_panels.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace sk {

namespace {

// A shared log axis over the finite positive values, a decade of room below (the floor for
// zero errors) and whole decades.
struct LogAxis {
  double lo = -8, hi = 0;
  double u(double v) const {
    if (!std::isfinite(v)) return hi;    // inf / nan error: the top edge
    if (v <= 0) return lo;               // exact: the floor
    return std::clamp(std::log10(v), lo, hi);
  }
};

// y: relative errors above 1 (100 %: another function, or a NaN) sit on the top edge, labelled.
constexpr double kErrorCeiling = 0;  // log10

LogAxis shared_axis(const std::vector<Panel>& ps, bool x) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : ps)
    for (const auto& q : p.points) {
      double v = x ? q.x : q.y;
      if (std::isfinite(v) && v > 0) lo = std::min(lo, std::log10(v)), hi = std::max(hi, std::log10(v));
    }
  if (!std::isfinite(lo)) return {};
  LogAxis a{std::floor(lo) - 1, std::ceil(hi + 1e-9)};
  if (!x) a.hi = std::min(a.hi, kErrorCeiling), a.lo = std::min(a.lo, a.hi - 2);
  if (a.hi <= a.lo + 1) a.hi = a.lo + 2;
  return a;
}

}  // namespace

std::vector<double> spread_labels(const std::vector<double>& ys, double top, double bottom, double step) {
  std::vector<double> out(ys.size());
  if (ys.empty()) return out;
  // Each label wants its point's height; walk down pushing apart, then up from the bottom.
  for (std::size_t i = 0; i < ys.size(); ++i)
    out[i] = std::max(std::clamp(ys[i], top, bottom), i ? out[i - 1] + step : top);
  for (std::size_t i = ys.size(); i-- > 0;) {
    double limit = i + 1 < ys.size() ? out[i + 1] - step : bottom;
    out[i] = std::min(out[i], limit);
  }
  return out;  // in [top, bottom] whenever (n - 1) step fits, which svg_panels sizes the panel for
}

std::string svg_panels(const std::vector<Panel>& panels, const PanelSpec& sp) {
  const LogAxis ax = shared_axis(panels, true), ay = shared_axis(panels, false);
  std::size_t most = 1;
  for (const auto& p : panels) most = std::max(most, p.points.size());
  const double plot_h = std::max<double>(sp.plot_height, (static_cast<double>(most) - 1) * sp.label_step + 20);
  const double pad_l = 52, pad_t = 24, pad_b = 34;
  // The label column as wide as the longest label (9 px sans-serif: <= 5.6 px a character), so a
  // label never reaches into the next panel.
  double label_w = sp.label_width;
  for (const auto& p : panels)
    for (const auto& q : p.points) label_w = std::max(label_w, 5.6 * static_cast<double>(q.label.size() + 24));
  const double cell_w = pad_l + sp.plot_width + 14 + label_w, cell_h = pad_t + plot_h + pad_b;
  const int cols = std::max(1, sp.columns);
  const int rows = static_cast<int>((panels.size() + static_cast<std::size_t>(cols) - 1) / static_cast<std::size_t>(cols));
  const double head = 64, foot = 40;
  const double W = cols * cell_w + 20, H = head + rows * cell_h + foot;
  static const char* palette[] = {"#1f77b4", "#7f7f7f", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};
  std::map<std::string, std::string> colour;
  for (const auto& p : panels)
    for (const auto& q : p.points)
      if (!colour.count(q.group)) colour[q.group] = palette[colour.size() % 6];

  std::string s = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"10\">\n<rect x=\"0\" y=\"0\" width=\"{0:.0f}\" height=\"{1:.0f}\" fill=\"white\"/>\n"
      "<text x=\"10\" y=\"20\" font-size=\"14\">{2}</text>\n<text x=\"10\" y=\"38\">{3}</text>\n",
      W, H, xml_escape(sp.title), xml_escape(sp.note));
  double lx = 10;
  for (const auto& [g, c] : colour) {
    s += fmt::format("<circle cx=\"{:.0f}\" cy=\"52\" r=\"4\" fill=\"{}\"/><text x=\"{:.0f}\" y=\"56\">{}</text>\n", lx + 4, c,
                     lx + 12, xml_escape(g));
    lx += 22 + 7.0 * static_cast<double>(g.size());
  }
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Panel& p = panels[k];
    const double ox = 10 + static_cast<double>(static_cast<int>(k) % cols) * cell_w;
    const double oy = head + static_cast<double>(static_cast<int>(k) / cols) * cell_h;
    const double L = ox + pad_l, R = L + sp.plot_width, T = oy + pad_t, B = T + plot_h;
    auto X = [&](double v) { return L + (ax.u(v) - ax.lo) / (ax.hi - ax.lo) * (R - L); };
    auto Y = [&](double v) { return B - (ay.u(v) - ay.lo) / (ay.hi - ay.lo) * (B - T); };
    s += fmt::format("<g class=\"panel\"><text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"12\">{}</text>\n", L, T - 8,
                     xml_escape(p.title));
    s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"black\"/>\n", L, T,
                     R - L, B - T);
    for (double u = ax.lo; u <= ax.hi + 1e-9; u += 1) {
      double x = L + (u - ax.lo) / (ax.hi - ax.lo) * (R - L);
      s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#e4e4e4\"/>"
                       "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\" font-size=\"8\">1e{4}</text>\n",
                       x, T, B, B + 11, static_cast<int>(std::lround(u)));
    }
    const double ystep = ay.hi - ay.lo > 8 ? 2 : 1;  // tick labels 8 px apart at least
    for (double u = ay.hi; u >= ay.lo - 1e-9; u -= ystep) {
      double y = B - (u - ay.lo) / (ay.hi - ay.lo) * (B - T);
      s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#e4e4e4\"/>"
                       "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\" font-size=\"8\">1e{5}</text>\n",
                       L, y, R, L - 4, y + 3, static_cast<int>(std::lround(u)));
    }
    // Points in the order of their heights; labels in a column right of the plot.
    std::vector<std::size_t> order(p.points.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return Y(p.points[a].y) < Y(p.points[b].y); });
    std::vector<double> ys;
    for (std::size_t i : order) ys.push_back(Y(p.points[i].y));
    std::vector<double> at = spread_labels(ys, T + 4, B, sp.label_step);
    const double col = R + 14;
    for (std::size_t j = 0; j < order.size(); ++j) {
      const PlotPoint& q = p.points[order[j]];
      const double x = X(q.x), y = ys[j];
      std::string note = !std::isfinite(q.y) ? " (inf/nan)"
                         : q.y <= 0 ? " (exact)"
                         : std::log10(q.y) > ay.hi ? fmt::format(" (off: {:.2g})", q.y) : "";
      note += !std::isfinite(q.x) || q.x <= 0 ? " (cost ~0)" : "";
      s += fmt::format("<line class=\"leader\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
                       "stroke-width=\"0.5\" stroke-opacity=\"0.6\"/>\n", x, y, col - 2, at[j] - 3, colour[q.group]);
      s += fmt::format("<circle class=\"point\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\"><title>{}: {:g} ns/eval, "
                       "error {:g}</title></circle>\n", x, y, colour[q.group], xml_escape(q.label), q.x, q.y);
      s += fmt::format("<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"9\" fill=\"{}\">{}</text>\n", col, at[j],
                       colour[q.group], xml_escape(q.label + note));
    }
    s += "</g>\n";
  }
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", W / 2, H - 22, xml_escape(sp.x_label));
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", W / 2, H - 8, xml_escape(sp.y_label));
  s += "</svg>\n";
  return s;
}

}  // namespace sk
