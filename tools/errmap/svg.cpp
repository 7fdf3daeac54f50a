// The SVG of one map (docs/errmap.md): the log10 E image and the value image side by side,
// each with theta_h (x) and theta_d (y) axes in degrees and its colour bar, a legend of the
// special colours below. The PNGs are embedded as data URIs so the file stands alone (an SVG
// shown through <img> may not load other files); the browser scales them up pixelated.
#include <fmt/format.h>

#include <cmath>

#include "common/xml_escape.h"
#include "errmap/colour.h"
#include "errmap/report.h"

namespace sk::errmap {

namespace {

constexpr int kPlot = 270;          // plot side in px
constexpr int kLeft = 58, kTop = 66;  // the first plot's corner
constexpr int kPanel = 430;         // horizontal distance between the two panels
constexpr int kBarGap = 14, kBarWidth = 14, kBarSteps = 90;

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[v & 63] : '=';
  }
  return out;
}

std::string hex(const Rgb& c) { return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]); }

// The image, a frame, axis ticks every 15 degrees (labels every 30) and the axis titles.
std::string plot(int x0, const std::string& title, const std::string& png) {
  std::string s = fmt::format("<text x=\"{}\" y=\"{}\" class=\"t\">{}</text>\n", x0, kTop - 8, title);
  s += fmt::format("<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" preserveAspectRatio=\"none\" "
                   "style=\"image-rendering:pixelated\" xlink:href=\"data:image/png;base64,{}\"/>\n",
                   x0, kTop, kPlot, kPlot, base64(png));
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#000\"/>\n", x0, kTop,
                   kPlot, kPlot);
  for (int deg = 0; deg <= 90; deg += 15) {
    const int at = deg * kPlot / 90, len = deg % 30 ? 3 : 6;
    const int bottom = kTop + kPlot;
    s += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#000\"/>\n", x0 + at, bottom, bottom + len);
    s += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#000\"/>\n", x0 - len, bottom - at, x0);
    if (deg % 30) continue;
    s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", x0 + at, bottom + 18, deg);
    s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", x0 - 8, bottom - at + 4, deg);
  }
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">theta_h (degrees)</text>\n", x0 + kPlot / 2,
                   kTop + kPlot + 36);
  s += fmt::format("<text transform=\"translate({},{}) rotate(-90)\" text-anchor=\"middle\">theta_d (degrees)</text>\n",
                   x0 - 34, kTop + kPlot / 2);
  return s;
}

// A vertical colour bar over [lo, hi] (the scale's own coordinate: log10 of E or of the value).
template <class Colour>
std::string bar(int x, double lo, double hi, Colour colour) {
  std::string s;
  for (int k = 0; k < kBarSteps; ++k) {
    const int y0 = kTop + kPlot - (k + 1) * kPlot / kBarSteps, y1 = kTop + kPlot - k * kPlot / kBarSteps;
    const double at = lo + (hi - lo) * (k + 0.5) / kBarSteps;
    s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n", x, y0, kBarWidth, y1 - y0,
                     hex(colour(at)));
  }
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#000\"/>\n", x, kTop,
                   kBarWidth, kPlot);
  return s;
}

std::string bar_tick(int x, double frac, const std::string& label, bool strong) {
  const double y = kTop + kPlot - frac * kPlot;
  return fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#000\"{3}/>\n"
                     "<text x=\"{4}\" y=\"{5:.1f}\"{6}>{7}</text>\n",
                     x, y, x + kBarWidth + 4, strong ? " stroke-width=\"2\"" : "", x + kBarWidth + 7, y + 4,
                     strong ? " font-weight=\"bold\"" : "", label);
}

std::string legend_item(int x, int y, const Rgb& c, const std::string& label) {
  return fmt::format("<rect x=\"{}\" y=\"{}\" width=\"12\" height=\"12\" fill=\"{}\" stroke=\"#000\"/>"
                     "<text x=\"{}\" y=\"{}\">{}</text>\n", x, y - 10, hex(c), x + 17, y, label);
}

}  // namespace

std::string svg_text(const Context& c, const Map& m, const std::string& e_png_bytes,
                     const std::string& value_png_bytes) {
  const Request& q = *c.req;
  const int width = kLeft + kPanel + kPlot + 110, height = kTop + kPlot + 76;
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"{0}\" "
      "height=\"{1}\" viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<style>.t {{ font-weight: bold; }}</style>\n<rect width=\"{0}\" height=\"{1}\" fill=\"#fff\"/>\n",
      width, height);
  const std::string params = m.params.empty() ? "" : " " + params_label(q, m.params);
  s += fmt::format("<text x=\"{}\" y=\"20\" font-size=\"14\" class=\"t\">{}</text>\n", kLeft - 40,
                   xml_escape(q.fn.name + params + (q.reference != q.fn.name ? " against " + q.reference : "")));
  const std::string phi_h = q.phi_h != 0 ? ", phi_h = " + num(q.phi_h, 9) : "";
  s += fmt::format("<text x=\"{}\" y=\"36\">slice at phi_d = {} degrees{}, N = (0, 0, 1), {} x {} cells, target {}, {}</text>\n",
                   kLeft - 40, num(q.phi_d, 9), phi_h, q.size, q.size, q.target.name(), xml_escape(c.renderer));

  // Left: log10 E on the fixed scale, the break at E = 16 marked.
  s += plot(kLeft, "E = |GPU - reference| / S", e_png_bytes);
  const int bx = kLeft + kPlot + kBarGap;
  s += bar(bx, kLogEMin, kLogEMax, [](double x) { return e_colour(std::pow(10.0, x)); });
  // "10" stays unlabelled: the bold 16 sits right above it.
  const char* labels[] = {"0.1", "1", "", "100", "1e3", "1e4"};
  for (int k = 0; k <= 5; ++k) s += bar_tick(bx, k / 5.0, labels[k], false);
  s += bar_tick(bx, (std::log10(kETolerance) - kLogEMin) / (kLogEMax - kLogEMin), "16", true);

  // Right: log10 of the reference value over kValueDecades decades below the largest.
  const int top = top_decade(worst(c, m).max_value), x1 = kLeft + kPanel;
  s += plot(x1, "value (reference, log scale)", value_png_bytes);
  const int vx = x1 + kPlot + kBarGap;
  s += bar(vx, 0, 1, [top](double f) { return value_colour(std::pow(10.0, top - kValueDecades + f * kValueDecades), top); });
  for (int k = 0; k <= kValueDecades; k += 2)
    s += bar_tick(vx, static_cast<double>(k) / kValueDecades, fmt::format("1e{}", top - kValueDecades + k), false);

  const int ly = kTop + kPlot + 66;
  s += legend_item(kLeft - 40, ly, kOutside, "L or V on or below the horizon");
  s += legend_item(kLeft + 190, ly, kNotFinite, "E or value not finite");
  s += legend_item(kLeft + 350, ly, kZeroValue, "value 0");
  s += legend_item(kLeft + 440, ly, e_colour(kETolerance * 1.0001), "E above 16 (warm colours)");
  s += "</svg>\n";
  return s;
}

}  // namespace sk::errmap
