#include "errmap/report.h"

#include <fmt/format.h>

#include <cmath>

#include "errmap/colour.h"
#include "render/draw.h"
#include "render/png_writer.h"

namespace sk::errmap {

std::string num(double v, int digits) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.{}g}", v, digits);
}

std::string stem(const Request& req, const std::vector<double>& params) {
  std::string s = req.fn.name;
  for (std::size_t i = 0; i < params.size(); ++i) s += fmt::format("_{}-{}", req.param_names[i], num(params[i], 9));
  if (req.phi_d != 90) s += "_phi_d-" + num(req.phi_d, 9);  // only where not the default
  if (req.phi_h != 0) s += "_phi_h-" + num(req.phi_h, 9);
  return s;
}

std::string params_label(const Request& req, const std::vector<double>& params) {
  std::string s;
  for (std::size_t i = 0; i < params.size(); ++i) s += fmt::format("{}{}={}", i ? " " : "", req.param_names[i], num(params[i], 9));
  return s;
}

Worst worst(const Context& c, const Map& m) {
  Worst w;
  for (std::size_t i : c.prep->inside) {
    const double e = m.E[i];
    ++w.inside;
    if (!(e <= kETolerance)) ++w.above;
    if (m.exact[i] > w.max_value) w.max_value = m.exact[i];
    // NaN ranks with infinity (both: not finite); the first of equals stays.
    auto rank = [](double x) { return std::isnan(x) ? INFINITY : x; };
    if (w.cell < 0 || rank(e) > rank(w.E)) {
      w.cell = static_cast<long>(i);
      w.E = e;
    }
  }
  return w;
}

std::string csv_text(const Context& c, const Map& m) {
  const Request& q = *c.req;
  std::string out = fmt::format(
      "# shadekit errmap: {} from {} (reference {}), target {}, renderer {}; {}\n"
      "# grid {} x {} cells of {} degrees (theta_h = column * step, theta_d = row * step), phi_d {}, phi_h {}, "
      "N = (0, 0, 1); cells with L or V on or below the horizon are omitted\n",
      q.fn.name, q.module, q.reference, q.target.name(), c.renderer,
      m.params.empty() ? std::string("no parameters") : params_label(q, m.params), q.size, q.size, num(90.0 / q.size, 9),
      num(q.phi_d, 9), num(q.phi_h, 9));
  out += "theta_h,theta_d,L.x,L.y,L.z,V.x,V.y,V.z,gpu,reference,S,E\n";
  for (std::size_t i : c.prep->inside) {
    const Cell& cell = c.prep->cells[i];
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", num(cell.theta_h, 9), num(cell.theta_d, 9),
                       num(cell.L[0], 9), num(cell.L[1], 9), num(cell.L[2], 9), num(cell.V[0], 9), num(cell.V[1], 9),
                       num(cell.V[2], 9), num(m.gpu[i], 17), num(m.exact[i], 17), num(m.S[i], 17), num(m.E[i], 6));
  }
  return out;
}

std::string summary_line(const Context& c, const Map& m) {
  const Request& q = *c.req;
  const Worst w = worst(c, m);
  std::string head = q.fn.name + (m.params.empty() ? "" : " " + params_label(q, m.params));
  if (q.phi_d != 90) head += " phi_d=" + num(q.phi_d, 9);
  if (q.phi_h != 0) head += " phi_h=" + num(q.phi_h, 9);
  if (w.cell < 0) return head + ": no cell inside the hemisphere\n";
  const Cell& cell = c.prep->cells[static_cast<std::size_t>(w.cell)];
  const auto i = static_cast<std::size_t>(w.cell);
  return fmt::format("{}: max E {} at theta_h {} theta_d {} (gpu {}, reference {}, S {}); {} of {} cells above 16\n",
                     head, num(w.E, 3), num(cell.theta_h, 6), num(cell.theta_d, 6), num(m.gpu[i], 9),
                     num(m.exact[i], 9), num(m.S[i], 3), w.above, w.inside);
}

namespace {

// One pixel per cell; Image rows are bottom first, so row 0 (theta_d = 0) is the bottom.
template <class Colour>
std::string png_of(const Context& c, Colour colour) {
  Image img;
  img.width = img.height = c.req->size;
  img.rgba.assign(static_cast<std::size_t>(img.width) * img.height * 4, 1.0f);
  for (std::size_t i = 0; i < c.prep->cells.size(); ++i) {
    const Cell& cell = c.prep->cells[i];
    const Rgb rgb = cell.inside ? colour(i) : kOutside;
    float* px = &img.rgba[(static_cast<std::size_t>(cell.row) * img.width + cell.column) * 4];
    for (std::size_t k = 0; k < 3; ++k) px[k] = rgb[k] / 255.0f;  // exact through encode_png's rounding
  }
  return encode_png(img);
}

}  // namespace

std::string e_png(const Context& c, const Map& m) {
  return png_of(c, [&](std::size_t i) { return e_colour(m.E[i]); });
}

std::string value_png(const Context& c, const Map& m) {
  const int top = top_decade(worst(c, m).max_value);
  return png_of(c, [&](std::size_t i) { return value_colour(m.exact[i], top); });
}

}  // namespace sk::errmap
