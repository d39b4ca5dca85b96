#pragma once
#include <algorithm>
#include <cmath>

namespace overmps {

/// Covered length of eqs. (12)-(15), along one axis: the overlap of the imaginary cell
/// [x_l, x_r] (width 2r) with the coarse particle's cube [x_c - R, x_c + R], following the
/// paper's branches:
///   d_max = max(|x_l - x_c|, |x_r - x_c|),  d_min = min(|x_l - x_c|, |x_r - x_c|),
///   V_l = x_l - x_c, V_r = x_r - x_c;
///   d_min >= R (and the cell outside the cube)           -> 0
///   V_l V_r >= 0 (cell on one side of x_c):  d_max > R  -> R - d_min,  else 2r
///   V_l V_r <  0 (cell straddles x_c):       d_max > R  -> R + d_min,  else 2r
/// (the paper's "l = R + r - d" of the one-sided branch, with d = d_min + r the distance of
/// the centres, is R - d_min). Where the cube lies inside the cell the overlap is the cube, 2R.
inline double coveredLength(double x_l, double x_r, double x_c, double R) {
  const double vl = x_l - x_c, vr = x_r - x_c;
  const double dmax = std::max(std::abs(vl), std::abs(vr));
  const double dmin = std::min(std::abs(vl), std::abs(vr));
  if (vl * vr >= 0) {
    if (dmin >= R) return 0.0;
    return dmax > R ? R - dmin : x_r - x_l;
  }
  if (dmax > R) return std::min(R + dmin, 2 * R);
  return x_r - x_l;
}

}  // namespace overmps
