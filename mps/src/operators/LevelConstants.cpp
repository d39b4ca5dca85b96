#include "operators/LevelConstants.hpp"

#include <cmath>

#include "core/Types.hpp"

namespace overmps {

LevelConstants LevelConstants::make(double l0, double re_n, double re_lap) {
  LevelConstants c;
  c.l0 = l0;
  c.w_n = Kernel{re_n * l0};
  c.w_lap = Kernel{re_lap * l0};
  const int m = int(std::ceil(std::max(re_n, re_lap))) + 1;
  double sumW = 0, sumWr2 = 0, belowDz = 0, above = 0;
  Vec3 f = Vec3::Zero();
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = -m; k <= m; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const Vec3 r = Vec3(i, j, k) * l0;
        const double d = r.norm();
        c.n0 += c.w_n(d);
        c.n_rate -= d * c.w_n.derivative(d) / LevelConstants::d;
        const double wl = c.w_lap(d);
        c.n0_lap += wl;
        sumW += wl;
        sumWr2 += wl * d * d;
        // Flat free surface: neighbours only at or below the particle's plane.
        if (k <= 0) f += r / d * c.w_n(d);
        if (k < 0) belowDz += r.z() * wl;
        if (k > 0) above += wl;
      }
  c.lambda = sumWr2 / sumW;
  c.spp_scale = above > 0 ? -2.0 * belowDz / (l0 * above) : 0.0;
  c.f0 = (d / c.n0) * f.norm();
  return c;
}

}  // namespace overmps
