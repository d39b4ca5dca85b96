#pragma once

namespace overmps {

/// The kernel of Zhang and Wan used by the paper, eq. (3):
///   W(r) = re / (0.85 r + 0.15 re) - 1   for 0 <= r < re,   0 otherwise.
/// Finite at r = 0 (W(0) = 1/0.15 - 1), which keeps close pairs from blowing up.
struct Kernel {
  double re;
  double operator()(double r) const { return r < re ? re / (0.85 * r + 0.15 * re) - 1.0 : 0.0; }
};

}  // namespace overmps
