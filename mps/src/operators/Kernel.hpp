#pragma once

namespace overmps {

/// The kernel of Zhang and Wan used by the paper, eq. (3):
///   W(r) = re / (0.85 r + 0.15 re) - 1   for 0 <= r < re,   0 otherwise.
/// Finite at r = 0 (W(0) = 1/0.15 - 1), which keeps close pairs from blowing up.
struct Kernel {
  double re;
  double operator()(double r) const { return r < re ? re / (0.85 * r + 0.15 * re) - 1.0 : 0.0; }
  /// dW/dr = -0.85 re / (0.85 r + 0.15 re)^2 inside the radius, 0 outside (the higher-order
  /// source and the particle shifting differentiate the kernel instead of differencing n).
  double derivative(double r) const {
    if (r >= re) return 0.0;
    const double q = 0.85 * r + 0.15 * re;
    return -0.85 * re / (q * q);
  }
};

}  // namespace overmps
