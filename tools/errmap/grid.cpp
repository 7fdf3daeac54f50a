#include "errmap/grid.h"

#include <cmath>

namespace sk::errmap {

SinCos sin_cos_degrees(double degrees) {
  const double r = std::fmod(degrees, 360.0);
  if (r == 0) return {0, 1};
  if (std::fabs(r) == 180) return {0, -1};
  if (r == 90 || r == -270) return {1, 0};
  if (r == 270 || r == -90) return {-1, 0};
  return {std::sin(radians(degrees)), std::cos(radians(degrees))};
}

Directions directions(double theta_h, double theta_d, double phi_d, double phi_h) {
  const SinCos h = sin_cos_degrees(theta_h), dd = sin_cos_degrees(theta_d);
  const SinCos p = sin_cos_degrees(phi_d), a = sin_cos_degrees(phi_h);
  const Vec3 d{dd.s * p.c, dd.s * p.s, dd.c};
  // R_z(phi_h) R_y(theta_h) d and the same of d' = (-d_x, -d_y, d_z) (Rusinkiewicz 1998, sec. 3).
  auto rotate = [&](double x, double y, double z) {
    const double xr = x * h.c + z * h.s, zr = -x * h.s + z * h.c;  // R_y(theta_h)
    return Vec3{xr * a.c - y * a.s, xr * a.s + y * a.c, zr};       // R_z(phi_h)
  };
  return {rotate(d[0], d[1], d[2]), rotate(-d[0], -d[1], d[2])};
}

Cosines cosines(double theta_h, double theta_d, double phi_d) {
  const SinCos h = sin_cos_degrees(theta_h), d = sin_cos_degrees(theta_d);
  const double a = d.c * h.c, b = d.s * sin_cos_degrees(phi_d).c * h.s;
  return {a - b, a + b};
}

std::vector<Cell> make_grid(int size, double phi_d, double phi_h) {
  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>(size) * size);
  const double step = 90.0 / size;
  for (int row = 0; row < size; ++row)
    for (int column = 0; column < size; ++column) {
      Cell c;
      c.column = column;
      c.row = row;
      c.theta_h = column * step;
      c.theta_d = row * step;
      const Cosines k = cosines(c.theta_h, c.theta_d, phi_d);
      c.inside = k.nl > kHorizon && k.nv > kHorizon;
      const Directions dir = directions(c.theta_h, c.theta_d, phi_d, phi_h);
      for (int i = 0; i < 3; ++i) {
        c.L[static_cast<std::size_t>(i)] = static_cast<float>(dir.L[static_cast<std::size_t>(i)]);
        c.V[static_cast<std::size_t>(i)] = static_cast<float>(dir.V[static_cast<std::size_t>(i)]);
      }
      cells.push_back(c);
    }
  return cells;
}

}  // namespace sk::errmap
