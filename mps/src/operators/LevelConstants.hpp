#pragma once
#include "operators/Kernel.hpp"

namespace overmps {

/// The constants of one resolution level, computed on a full cubic lattice of its spacing.
struct LevelConstants {
  static constexpr int d = 3;  ///< space dimensions
  double l0 = 0;               ///< particle spacing
  Kernel w_n{0};               ///< kernel for number density, gradient, divergence, surface
  Kernel w_lap{0};             ///< kernel for the Laplacian
  double n0 = 0;               ///< initial number density with w_n, eq. (4)-(6)
  double n0_lap = 0;           ///< initial number density with w_lap, eq. (7)
  double lambda = 0;           ///< eq. (8) on the lattice
  double f0 = 0;               ///< |F| of eq. (10) for a particle on a flat free surface
  /// -(1/d) sum_j |r_j| W'(|r_j|) on the lattice: Dn/Dt / n_rate is the divergence of a uniform
  /// expansion there (the higher-order source's normalisation; 1.33 n0 at r_e = 2.5 l0).
  double n_rate = 0;
  /// Space potential: a particle whose Laplacian neighbourhood lacks n0_lap - n_lap of its
  /// weight gets a virtual neighbour at p = 0 of weight spp_scale (n0_lap - n_lap). This scale
  /// makes a linear pressure vanishing l0/2 above a flat surface layer solve that layer's row
  /// exactly on the lattice: spp_scale = -2 sum_{below} dz_j W_j / (l0 sum_{above} W_j).
  double spp_scale = 0;

  /// re_n and re_lap in units of l0.
  static LevelConstants make(double l0, double re_n, double re_lap);
};

}  // namespace overmps
