// The slice parametrization of `shadekit errmap` (Rusinkiewicz 1998; tools/errmap/grid.h) and
// its colour scales, in double, without a GPU.
#include <gtest/gtest.h>

#include <cmath>

#include "errmap/colour.h"
#include "errmap/grid.h"

namespace sk::errmap {
namespace {

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

const double kAngles[] = {0, 1, 17, 45, 60, 89};
const double kPhis[] = {0, 30, 90, 135, 270};

TEST(ErrmapGrid, ThetaHZeroIsTheMirrorConfiguration) {
  for (double td : kAngles)
    for (double pd : kPhis) {
      const Directions d = directions(0, td, pd);
      // V is L reflected about N = +z: same height, opposite tangential part.
      EXPECT_NEAR(d.L[0], -d.V[0], 1e-15);
      EXPECT_NEAR(d.L[1], -d.V[1], 1e-15);
      EXPECT_NEAR(d.L[2], d.V[2], 1e-15);
      EXPECT_NEAR(d.L[2], std::cos(radians(td)), 1e-15);
    }
}

TEST(ErrmapGrid, ThetaDZeroIsLEqualsVEqualsH) {
  for (double th : kAngles)
    for (double pd : kPhis) {
      const Directions d = directions(th, 0, pd);
      const Vec3 h{std::sin(radians(th)), 0, std::cos(radians(th))};
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(d.L[static_cast<std::size_t>(i)], h[static_cast<std::size_t>(i)], 1e-15);
        EXPECT_NEAR(d.V[static_cast<std::size_t>(i)], h[static_cast<std::size_t>(i)], 1e-15);
      }
    }
}

TEST(ErrmapGrid, AnglesComeBack) {
  for (double th : kAngles)
    for (double td : kAngles)
      for (double pd : kPhis) {
        const Directions d = directions(th, td, pd);
        EXPECT_NEAR(dot(d.L, d.L), 1, 1e-15);
        EXPECT_NEAR(dot(d.V, d.V), 1, 1e-15);
        // H = normalize(L + V) at polar angle theta_h, azimuth 0; L at theta_d from H.
        Vec3 h{d.L[0] + d.V[0], d.L[1] + d.V[1], d.L[2] + d.V[2]};
        const double n = std::sqrt(dot(h, h));
        for (auto& x : h) x /= n;
        EXPECT_NEAR(h[2], std::cos(radians(th)), 1e-14);
        EXPECT_NEAR(h[1], 0, 1e-14);
        EXPECT_GE(h[0], -1e-15);
        EXPECT_NEAR(dot(d.L, h), std::cos(radians(td)), 1e-14);
        // phi_d: L's azimuth about H, measured from the plane of N and H.
        const Vec3 b{0, 1, 0};  // H x t with t = (cos theta_h, 0, -sin theta_h)
        const Vec3 t{std::cos(radians(th)), 0, -std::sin(radians(th))};
        if (td > 0) {
          EXPECT_NEAR(std::atan2(dot(d.L, b), dot(d.L, t)), std::remainder(radians(pd), 2 * kPi), 1e-13);
        }
        const Cosines k = cosines(th, td, pd);
        EXPECT_NEAR(k.nl, d.L[2], 1e-15);
        EXPECT_NEAR(k.nv, d.V[2], 1e-15);
      }
}

TEST(ErrmapGrid, PhiHTurnsTheSliceAboutN) {
  for (double th : kAngles)
    for (double td : kAngles)
      for (double ph : {30.0, 90.0, 200.0}) {
        const Directions a = directions(th, td, 90), b = directions(th, td, 90, ph);
        EXPECT_EQ(a.L[2], b.L[2]);  // N.L and N.V do not change
        EXPECT_EQ(a.V[2], b.V[2]);
        EXPECT_NEAR(dot(a.L, a.V), dot(b.L, b.V), 1e-15);
        // H = normalize(L + V) at azimuth phi_h.
        if (th > 0) {
          EXPECT_NEAR(std::atan2(b.L[1] + b.V[1], b.L[0] + b.V[0]), std::remainder(radians(ph), 2 * kPi), 1e-11);
        }
      }
  // phi_h = 90: H in the plane of N and +y.
  const Directions d = directions(30, 0, 0, 90);
  EXPECT_EQ(d.L[0], 0.0);
  EXPECT_DOUBLE_EQ(d.L[1], 0.5);
}

TEST(ErrmapGrid, CellsAndHorizon) {
  // phi_d = 0: L and V in the plane of N and H at theta_h +- theta_d, so L reaches the
  // horizon at theta_h + theta_d = 90 (on the horizon counts as outside).
  const auto cells = make_grid(9, 0);
  ASSERT_EQ(cells.size(), 81u);
  for (const Cell& c : cells) {
    EXPECT_EQ(c.theta_h, c.column * 10.0);
    EXPECT_EQ(c.theta_d, c.row * 10.0);
    EXPECT_EQ(c.inside, c.row + c.column < 9) << c.row << " " << c.column;
  }
  EXPECT_EQ(cells[9 + 2].row, 1);  // row-major, column fastest
  EXPECT_EQ(cells[9 + 2].column, 2);
  // phi_d = 90: N.L = N.V = cos theta_d cos theta_h > 0 on the whole grid.
  for (const Cell& c : make_grid(90, 90)) {
    EXPECT_TRUE(c.inside);
    EXPECT_EQ(c.L[2], c.V[2]);
    EXPECT_EQ(c.L[0], c.V[0]);
    EXPECT_EQ(c.L[1], -c.V[1]);
    EXPECT_EQ(c.L[0], static_cast<float>(directions(c.theta_h, c.theta_d, 90).L[0]));
  }
  EXPECT_EQ(make_grid(90, 90)[0].L, (std::array<float, 3>{0, 0, 1}));
  // No stray components from cos(pi/2) in double: at phi_d = 90, L.x = cos theta_d sin theta_h
  // exactly as for V, and at theta_h = 0 it is 0.
  for (const Cell& c : make_grid(9, 90))
    if (c.column == 0) {
      EXPECT_EQ(c.L[0], 0.0f);
    }
  EXPECT_EQ(sin_cos_degrees(90).c, 0.0);
  EXPECT_EQ(sin_cos_degrees(270).s, -1.0);
  EXPECT_EQ(sin_cos_degrees(360).s, 0.0);
  EXPECT_DOUBLE_EQ(sin_cos_degrees(30).s, 0.5);
}

TEST(ErrmapColour, TheScale) {
  EXPECT_EQ(e_colour(0), e_colour(0.1));
  EXPECT_EQ(e_colour(1e4), e_colour(1e9));
  EXPECT_EQ(e_colour(INFINITY), kNotFinite);
  EXPECT_EQ(e_colour(NAN), kNotFinite);
  // A jump at 16: E <= 16 cool (blue dominates red), E > 16 warm (red dominates blue).
  const Rgb at = e_colour(16), above = e_colour(16.001);
  EXPECT_GT(at[2], at[0]);
  EXPECT_GT(above[0], above[2] + 150);
  for (double e : {0.2, 1.0, 5.0, 15.9}) EXPECT_GT(e_colour(e)[2], e_colour(e)[0]) << e;
  for (double e : {17.0, 100.0, 5000.0}) EXPECT_GT(e_colour(e)[0], e_colour(e)[2]) << e;
  EXPECT_NE(e_colour(1), e_colour(10));
  EXPECT_NE(e_colour(100), e_colour(1000));
  for (double e : {0.0, 1.0, 16.0, 17.0, 1e4}) EXPECT_NE(e_colour(e), kOutside);
  EXPECT_EQ(value_colour(0, 0), kZeroValue);
  EXPECT_EQ(value_colour(-1, 0), kNotFinite);
  EXPECT_EQ(value_colour(1e-30, 0), value_colour(1e-8, 0));
  EXPECT_NE(value_colour(1, 0), value_colour(0.1, 0));
  EXPECT_EQ(top_decade(1), 0);
  EXPECT_EQ(top_decade(1.5), 1);
  EXPECT_EQ(top_decade(1000), 3);
  EXPECT_EQ(top_decade(0.05), -1);
  EXPECT_EQ(top_decade(0), 0);
}

}  // namespace
}  // namespace sk::errmap
