#include "scene/Footprint.hpp"

#include <algorithm>
#include <cmath>

namespace overmps {
namespace {

/// Lattice points o + (k + 1/2) h, k integer, in [b.min, b.max) on every axis (the
/// generator's lattice and its rule for a fluid block), counted in floating point: a
/// scene far too fine must not overflow an integer here.
double latticeCount(const Box& b, const Vec3& o, double h) {
  double n = 1;
  for (int a = 0; a < 3; ++a) {
    const double lo = std::ceil((b.min[a] - o[a]) / h - 0.5 - 1e-9);
    const double hi = std::ceil((b.max[a] - o[a]) / h - 0.5 - 1e-9);  // exclusive
    n *= std::max(0.0, hi - lo);
  }
  return n;
}

Box intersect(const Box& a, const Box& b) {
  Box c{a.min.cwiseMax(b.min), a.max.cwiseMin(b.max)};
  c.max = c.max.cwiseMax(c.min);
  return c;
}

Box grow(const Box& b, double d, bool top) {
  Box g = b;
  g.min.array() -= d;
  g.max.array() += d;
  if (!top) g.max.z() = b.max.z();
  return g;
}

/// Lattice neighbours within radius re (in spacings), the particle itself excluded.
int neighboursWithin(double re) {
  const int r = int(std::ceil(re));
  int m = 0;
  for (int i = -r; i <= r; ++i)
    for (int j = -r; j <= r; ++j)
      for (int k = -r; k <= r; ++k) m += (i || j || k) && i * i + j * j + k * k < re * re;
  return m;
}

}  // namespace

Footprint estimateFootprint(const Scene& s, double h, const std::optional<Box>& region) {
  const auto& num = s.numerics;
  const int L = num.wall_layers;
  const Vec3 o = s.tank.min;
  Footprint f;
  f.lattice_points = latticeCount(grow(s.tank, L * h, true), o, h);
  // The fine level keeps walls and dummies within wall_layers spacings of its region.
  const Box clip = region ? grow(*region, L * h, true) : grow(s.tank, L * h, true);
  auto count = [&](const Box& b) { return latticeCount(intersect(b, clip), o, h); };
  if (region) {
    f.fluid = count(intersect(*region, s.tank));
    for (const auto& ob : s.obstacles) f.fluid -= count(intersect(*region, ob));
  } else {
    for (const auto& b : s.fluid) f.fluid += count(b);
  }
  // Layers 1 (wall) and 2..L (dummy) around the tank (none above an open top) and inside each
  // obstacle.
  const double tank = count(s.tank);
  const double wallAndTank = count(grow(s.tank, h, !s.open_top));
  f.wall = wallAndTank - tank;
  f.dummy = count(grow(s.tank, L * h, !s.open_top)) - wallAndTank;
  for (const auto& ob : s.obstacles) {
    const double all = count(ob);
    const double belowWall = count(grow(ob, -h, true));
    f.wall += all - belowWall;
    f.dummy += belowWall - count(grow(ob, -L * h, true));
  }
  f.fluid = std::max(0.0, f.fluid);
  const double m = neighboursWithin(std::max(num.re_number_density, num.re_laplacian));
  f.bytes = 5 * f.lattice_points + 310 * f.particles() + (f.fluid + f.wall) * (490 + 22 * m);
  if (region) f.bytes += 113 * count(*region);
  return f;
}

}  // namespace overmps
