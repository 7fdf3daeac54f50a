#include "albedo/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "albedo/quadrature.h"
#include "common/xml_escape.h"

namespace sk::albedo {

namespace {

std::string err_num(double v) {
  if (std::isnan(v)) return "nan";
  return fmt::format("{:.3g}", v);
}

std::string param_num(double v) { return fmt::format("{:.9g}", v); }

const CaseResult& at(const Report& r, std::size_t curve, std::size_t k) {
  return r.results[curve * r.req->theta_v.size() + k];
}

std::string rule_text(const Request& q) {
  const Rule f = fine_rule(q.nodes), c = coarse_rule(q.nodes), g = guard_rule(q.nodes);
  return fmt::format("rule {} x {} nodes (+{} beyond pi/2), error from {} x {} and {} x {}", f.n_t, f.n_phi, f.u.size(),
                     c.n_t, c.n_phi, g.n_t, g.n_phi);
}

// A "nice" step (1, 2, 2.5 or 5 times a power of ten) giving about `ticks` intervals.
double nice_step(double range, int ticks) {
  const double raw = range / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

const char* kColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                         "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
const char* kDashes[] = {"", " stroke-dasharray=\"6 3\"", " stroke-dasharray=\"2 2\""};

}  // namespace

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.9g}", v);
}

std::string curve_label(const Request& req, const std::vector<double>& values) {
  std::string s;
  for (std::size_t i = 0; i < values.size(); ++i)
    s += fmt::format("{}{}={}", i ? " " : "", req.param_names[i], param_num(values[i]));
  return s;
}

std::string csv_text(const Report& r) {
  const Request& q = *r.req;
  std::string out = fmt::format("# shadekit albedo: {} from {}, target {}, renderer {}; {}\n", q.fn.name, q.module,
                                q.target.name(), r.renderer, rule_text(q));
  out += "function";
  for (const auto& n : q.param_names) out += "," + n;
  out += ",theta_v,albedo,error";
  if (r.reference) out += ",coarse,guard,quadrature,rounding,ref_same_rule,ref_finer_rule";
  out += "\n";
  for (std::size_t c = 0; c < r.curves.size(); ++c)
    for (std::size_t k = 0; k < q.theta_v.size(); ++k) {
      const CaseResult& cr = at(r, c, k);
      out += q.fn.name;
      for (double v : r.curves[c]) out += "," + param_num(v);
      out += fmt::format(",{},{},{}", param_num(q.theta_v[k]), num(cr.albedo), err_num(cr.error));
      if (r.reference) {
        const std::size_t i = c * q.theta_v.size() + k;
        out += fmt::format(",{},{},{},{},{},{}", num(cr.coarse), num(cr.guard), err_num(cr.quadrature), err_num(cr.rounding),
                           num(r.reference->same_rule[i]), num(r.reference->finer_rule[i]));
      }
      out += "\n";
    }
  return out;
}

std::string summary_text(const Report& r) {
  const Request& q = *r.req;
  std::string out;
  for (std::size_t c = 0; c < r.curves.size(); ++c) {
    std::size_t best = 0;
    double max_err = 0;
    for (std::size_t k = 0; k < q.theta_v.size(); ++k) {
      const CaseResult& cr = at(r, c, k);
      if (std::isnan(cr.albedo) || cr.albedo > at(r, c, best).albedo) best = k;
      if (!(cr.error <= max_err)) max_err = cr.error;
      if (std::isnan(cr.albedo)) break;
    }
    const std::string label = curve_label(q, r.curves[c]);
    out += fmt::format("{} {}: max albedo {} at theta_v {} (error {}); largest error {}\n", q.fn.name,
                       label.empty() ? "(no parameters)" : label, num(at(r, c, best).albedo),
                       param_num(q.theta_v[best]), err_num(at(r, c, best).error), err_num(max_err));
  }
  return out;
}

std::string svg_plot(const Report& r) {
  const Request& q = *r.req;
  const double W = 820, H = 540, left = 72, right = 230, top = 76, bottom = 62;
  const double pw = W - left - right, ph = H - top - bottom;
  double ymax = 1.0, max_err = 0;
  for (const auto& cr : r.results) {
    if (std::isfinite(cr.albedo)) ymax = std::max(ymax, cr.albedo);
    if (std::isfinite(cr.error)) max_err = std::max(max_err, cr.error);
  }
  const double step = nice_step(ymax * 1.05, 6);
  const double ytop = std::ceil(ymax * 1.05 / step) * step;
  auto X = [&](double deg) { return left + pw * deg / 90.0; };
  auto Y = [&](double v) { return top + ph * (1.0 - v / ytop); };
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n",
      W, H);
  s += fmt::format("<text x=\"{}\" y=\"22\" font-size=\"15\" font-weight=\"bold\">Directional albedo of {} ({})</text>\n",
                   left, xml_escape(q.fn.name), xml_escape(q.module));
  s += fmt::format("<text x=\"{}\" y=\"40\" fill=\"#555\">GPU: {}, target {}; largest stated error {}</text>\n", left,
                   xml_escape(r.renderer), q.target.name(), err_num(max_err));
  s += fmt::format("<text x=\"{}\" y=\"56\" fill=\"#555\">{}</text>\n", left, rule_text(q));
  // Grid, ticks and labels.
  for (int d = 0; d <= 90; d += 15) {
    s += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"#ddd\"/>\n", X(d), top, top + ph);
    s += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">{}</text>\n", X(d), top + ph + 18, d);
  }
  for (int i = 0; i * step <= ytop + 1e-9 * step; ++i) {
    const double v = i * step;
    s += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"#ddd\"/>\n", left, Y(v), left + pw);
    s += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\">{}</text>\n", left - 6, Y(v) + 4, fmt::format("{:g}", v));
  }
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", left, top, pw, ph);
  s += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">theta_v (degrees): angle between V and N</text>\n",
                   left + pw / 2, H - 18);
  s += fmt::format("<text transform=\"translate(18 {:.2f}) rotate(-90)\" text-anchor=\"middle\">albedo rho(theta_v) = "
                   "integral of f over the hemisphere</text>\n", top + ph / 2);
  s += fmt::format("<line x1=\"{0}\" y1=\"{1:.2f}\" x2=\"{2}\" y2=\"{1:.2f}\" stroke=\"black\" stroke-dasharray=\"4 4\"/>\n",
                   left, Y(1.0), left + pw);
  s += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\" fill=\"#333\">1: energy conserved</text>\n",
                   left + pw - 4, Y(1.0) - 4);
  // Curves and legend.
  const bool markers = q.theta_v.size() <= 46;
  for (std::size_t c = 0; c < r.curves.size(); ++c) {
    const char* color = kColors[c % 10];
    const char* dash = kDashes[(c / 10) % 3];
    std::string pts;
    auto flush = [&] {
      if (!pts.empty())
        s += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\"{} points=\"{}\"/>\n", color, dash, pts);
      pts.clear();
    };
    for (std::size_t k = 0; k < q.theta_v.size(); ++k) {
      const double v = at(r, c, k).albedo;
      if (!std::isfinite(v)) {
        flush();
        continue;
      }
      pts += fmt::format("{}{:.2f},{:.2f}", pts.empty() ? "" : " ", X(q.theta_v[k]), Y(v));
      if (markers) s += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"2\" fill=\"{}\"/>\n", X(q.theta_v[k]), Y(v), color);
    }
    flush();
    const double ly = top + 8 + 18.0 * static_cast<double>(c);
    const std::string label = curve_label(q, r.curves[c]);
    s += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"{3}\" stroke-width=\"2.5\"{4}/>\n",
                     left + pw + 14, ly, left + pw + 40, color, dash);
    s += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\">{}</text>\n", left + pw + 46, ly + 4,
                     xml_escape(label.empty() ? q.fn.name : label));
  }
  s += "</svg>\n";
  return s;
}

}  // namespace sk::albedo
