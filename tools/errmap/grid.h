// The slice view of BRDF Explorer: a function of (N, L, V) over the half-vector and difference
// angles (theta_h, theta_d) of Rusinkiewicz (1998), at a fixed phi_d (and phi_h = 0), N = +z.
// docs/errmap.md.
#pragma once
#include <array>
#include <vector>

namespace sk::errmap {

using Vec3 = std::array<double, 3>;

// L and V from the Rusinkiewicz angles (degrees), N = (0, 0, 1):
//   H = (sin theta_h cos phi_h, sin theta_h sin phi_h, cos theta_h)      the half vector
//   d = (sin theta_d cos phi_d, sin theta_d sin phi_d, cos theta_d)      L in the frame of H
//   L = R_z(phi_h) R_y(theta_h) d,   V = R_z(phi_h) R_y(theta_h) d',   d' = (-d_x, -d_y, d_z)
// where R_y(t) (x, y, z) = (x cos t + z sin t, y, -x sin t + z cos t) turns +z towards +x and
// R_z(p) (x, y, z) = (x cos p - y sin p, x sin p + y cos p, z). So theta_h = 0 is the mirror
// configuration (V = L reflected about N) and theta_d = 0 is L = V = H. phi_h only matters for
// anisotropic functions (default 0: H in the plane of N and +x).
struct Directions {
  Vec3 L, V;
};
Directions directions(double theta_h, double theta_d, double phi_d, double phi_h = 0);

// N.L and N.V of those directions (the same for every phi_h), as exact as double gives them:
//   N.L = cos theta_d cos theta_h - sin theta_d cos phi_d sin theta_h,
//   N.V = cos theta_d cos theta_h + sin theta_d cos phi_d sin theta_h.
struct Cosines {
  double nl, nv;
};
Cosines cosines(double theta_h, double theta_d, double phi_d);

// sin and cos of an angle in degrees, exact (0, 1, -1) at multiples of 90 degrees, so that
// phi_d = 90 gives L and V with no stray 1e-17 components.
struct SinCos {
  double s, c;
};
SinCos sin_cos_degrees(double degrees);

// One cell of the grid: theta_h = column * 90 / size, theta_d = row * 90 / size degrees
// (the cell's lower corner: the first column is theta_h = 0, the first row theta_d = 0).
struct Cell {
  int column = 0, row = 0;
  double theta_h = 0, theta_d = 0;   // degrees
  bool inside = false;               // N.L > 0 and N.V > 0 (see kHorizon)
  std::array<float, 3> L{}, V{};     // the float inputs the GPU and the reference get
};

// Cosines below this count as 0: on the horizon (the double rounding of the trigonometry
// leaves about 1e-16 where the exact cosine is 0, e.g. theta_h + theta_d = 90 at phi_d = 0).
constexpr double kHorizon = 1e-12;

// Row-major from row 0 (theta_d = 0), column fastest.
std::vector<Cell> make_grid(int size, double phi_d, double phi_h = 0);

constexpr double kPi = 3.14159265358979323846;
inline double radians(double degrees) { return degrees * (kPi / 180.0); }

}  // namespace sk::errmap
