#include "render/contact_sheet.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/label_text.h"
#include "render/render_config.h"

namespace sk {

namespace {

constexpr int kGap = 2;       // pixels between cells
constexpr int kStrip = 12;    // label strip height at scale 1

glm::vec3 text_color(glm::vec3 bg) {
  float lum = 0.3f * bg.r + 0.6f * bg.g + 0.1f * bg.b;
  return lum > 0.5f ? glm::vec3(0.05f) : glm::vec3(0.92f);
}

// Copies src into dst with src's top-left corner at (x, y) from dst's top.
void blit(Image& dst, const Image& src, int x, int y) {
  for (int sy = 0; sy < src.height; ++sy) {
    int dy = y + sy;
    if (dy < 0 || dy >= dst.height) continue;
    for (int sx = 0; sx < src.width; ++sx) {
      int dx = x + sx;
      if (dx < 0 || dx >= dst.width) continue;
      const float* s = &src.rgba[(static_cast<std::size_t>(src.height - 1 - sy) * src.width + sx) * 4];
      float* d = &dst.rgba[(static_cast<std::size_t>(dst.height - 1 - dy) * dst.width + dx) * 4];
      std::copy(s, s + 4, d);
    }
  }
}

// Label centred in a strip of width w at (x, y); shortened with ".." when too wide.
void centred_label(Image& img, int x, int y, int w, std::string text, glm::vec3 color) {
  while (text.size() > 3 && label_width(text) > w - 2) text = text.substr(0, text.size() - 3) + "..";
  int lw = label_width(text);
  draw_label(img, x + std::max(0, (w - lw) / 2), y + 2, text, color);
}

}  // namespace

std::vector<double> SheetAxis::values() const {
  std::vector<double> v;
  for (int i = 0; i < steps; ++i) {
    double t = steps == 1 ? 0.0 : static_cast<double>(i) / (steps - 1);
    v.push_back(log ? from * std::pow(to / from, t) : from + (to - from) * t);
  }
  return v;
}

bool parse_sheet_spec(const std::string& text, std::vector<SheetAxis>* axes, std::string* err) {
  axes->clear();
  std::size_t b = 0;
  while (b <= text.size()) {
    std::size_t e = text.find(',', b);
    std::string piece = text.substr(b, e == std::string::npos ? std::string::npos : e - b);
    SheetAxis a;
    std::size_t eq = piece.find('=');
    if (eq == std::string::npos || eq == 0) {
      *err = fmt::format("'{}': expected PARAM=FROM:TO:STEPS", piece);
      return false;
    }
    a.name = piece.substr(0, eq);
    std::string range = piece.substr(eq + 1);
    std::vector<std::string> f;
    for (std::size_t p = 0;;) {
      std::size_t c = range.find(':', p);
      f.push_back(range.substr(p, c == std::string::npos ? std::string::npos : c - p));
      if (c == std::string::npos) break;
      p = c + 1;
    }
    std::vector<double> from, to;
    int steps = 0;
    char extra = 0;
    bool ok = (f.size() == 3 || (f.size() == 4 && f[3] == "log")) && parse_numbers(f[0], &from) &&
              parse_numbers(f[1], &to) && from.size() == 1 && to.size() == 1 &&
              std::sscanf(f[2].c_str(), "%d%c", &steps, &extra) == 1 && steps >= 1 && steps <= 16;
    if (!ok) {
      *err = fmt::format("'{}': expected PARAM=FROM:TO:STEPS[:log] with STEPS 1..16", piece);
      return false;
    }
    a.from = from[0], a.to = to[0], a.steps = steps, a.log = f.size() == 4;
    if (a.log && (a.from <= 0 || a.to <= 0)) {
      *err = fmt::format("'{}': a log axis needs FROM and TO > 0", piece);
      return false;
    }
    axes->push_back(a);
    if (e == std::string::npos) break;
    b = e + 1;
  }
  if (axes->empty() || axes->size() > 2) {
    *err = fmt::format("'{}': one or two parameters", text);
    return false;
  }
  if (axes->size() == 2 && (*axes)[0].name == (*axes)[1].name) {
    *err = fmt::format("'{}': the two parameters must differ", text);
    return false;
  }
  return true;
}

std::string format_value(double v) { return fmt::format("{:.5g}", v); }

Image compose_sheet(const std::vector<Image>& cells, int cols, int rows, const std::vector<std::string>& labels,
                    const std::string& title, glm::vec3 bg) {
  int cw = cells.empty() ? 1 : cells[0].width, ch = cells.empty() ? 1 : cells[0].height;
  int title_h = title.empty() ? 0 : kStrip + 2;
  Image out;
  out.width = cols * cw + (cols + 1) * kGap;
  out.height = title_h + rows * (ch + kStrip) + (rows + 1) * kGap;
  out.rgba.assign(static_cast<std::size_t>(out.width) * out.height * 4, 1.0f);
  fill_rect(out, 0, 0, out.width, out.height, bg);
  glm::vec3 tc = text_color(bg);
  if (!title.empty()) centred_label(out, 0, 1, out.width, title, tc);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      std::size_t i = static_cast<std::size_t>(r) * cols + c;
      if (i >= cells.size()) continue;
      int x = kGap + c * (cw + kGap), y = title_h + kGap + r * (ch + kStrip + kGap);
      blit(out, cells[i], x, y);
      if (i < labels.size()) centred_label(out, x, y + ch, cw, labels[i], tc);
    }
  return out;
}

Image add_caption(const Image& img, const std::string& caption, glm::vec3 bg) {
  Image out;
  out.width = img.width;
  out.height = img.height + kStrip;
  out.rgba.assign(static_cast<std::size_t>(out.width) * out.height * 4, 1.0f);
  fill_rect(out, 0, 0, out.width, out.height, bg);
  blit(out, img, 0, 0);
  centred_label(out, 0, img.height, img.width, caption, text_color(bg));
  return out;
}

}  // namespace sk
