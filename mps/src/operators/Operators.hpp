#pragma once
// The particle interaction models of section 2 of the paper, for one particle i.
// Each takes the level's constants; sums run over the neighbour row of i (j != i).
#include <algorithm>
#include <vector>

#include "level/Particles.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/LevelConstants.hpp"

namespace overmps::ops {

/// Particle number density:  n_i = sum_j W(|r_j - r_i|).
inline double numberDensity(const std::vector<Vec3>& x, const NeighborList& nl, const Kernel& w,
                            std::size_t i) {
  double n = 0;
  for (auto j : nl.of(i)) n += w((x[j] - x[i]).norm());
  return n;
}

/// Divergence, eq. (6):
///   <div V>_i = d/n0 sum_j (V_j - V_i).(r_j - r_i) / |r_j - r_i|^2 W(|r_j - r_i|).
inline double divergence(const std::vector<Vec3>& x, const std::vector<Vec3>& v,
                         const NeighborList& nl, const LevelConstants& c, std::size_t i) {
  double s = 0;
  for (auto j : nl.of(i)) {
    const Vec3 r = x[j] - x[i];
    const double r2 = r.squaredNorm();
    if (r2 <= 0) continue;
    s += (v[j] - v[i]).dot(r) / r2 * c.w_n(std::sqrt(r2));
  }
  return LevelConstants::d / c.n0 * s;
}

/// Laplacian of a vector field, eq. (7):
///   <lap phi>_i = 2d / (n0 lambda) sum_j (phi_j - phi_i) W(|r_j - r_i|).
inline Vec3 laplacian(const std::vector<Vec3>& x, const std::vector<Vec3>& phi,
                      const NeighborList& nl, const LevelConstants& c, std::size_t i) {
  Vec3 s = Vec3::Zero();
  for (auto j : nl.of(i)) s += (phi[j] - phi[i]) * c.w_lap((x[j] - x[i]).norm());
  return 2.0 * LevelConstants::d / (c.n0_lap * c.lambda) * s;
}

/// Laplacian of a scalar field, eq. (7).
inline double laplacian(const std::vector<Vec3>& x, const std::vector<double>& phi,
                        const NeighborList& nl, const LevelConstants& c, std::size_t i) {
  double s = 0;
  for (auto j : nl.of(i)) s += (phi[j] - phi[i]) * c.w_lap((x[j] - x[i]).norm());
  return 2.0 * LevelConstants::d / (c.n0_lap * c.lambda) * s;
}

/// Conservative pressure gradient, eq. (5), with p_i replaced by p_self (= p_i normally,
/// = p_cell in an imaginary cell, eq. (18)):
///   <grad p>_i = d/n0 sum_j (p_j + p_self) / |r_j - r_i|^2 (r_j - r_i) W(|r_j - r_i|).
inline Vec3 gradient(const std::vector<Vec3>& x, const std::vector<double>& p, double p_self,
                     const NeighborList& nl, const LevelConstants& c, std::size_t i) {
  Vec3 s = Vec3::Zero();
  for (auto j : nl.of(i)) {
    const Vec3 r = x[j] - x[i];
    const double r2 = r.squaredNorm();
    if (r2 <= 0) continue;
    s += (p[j] + p_self) / r2 * c.w_n(std::sqrt(r2)) * r;
  }
  return LevelConstants::d / c.n0 * s;
}

/// Gradient of Koshizuka & Oka (1996):
///   <grad p>_i = d/n0 sum_j (p_j - p_min,i) / |r_j - r_i|^2 (r_j - r_i) W(|r_j - r_i|),
/// p_min,i the smallest pressure among i and its neighbours: every pair term is repulsive.
inline Vec3 gradientMinimum(const std::vector<Vec3>& x, const std::vector<double>& p,
                            double p_self, const NeighborList& nl, const LevelConstants& c,
                            std::size_t i) {
  double pmin = p_self;
  for (auto j : nl.of(i))
    if ((x[j] - x[i]).squaredNorm() < c.w_n.re * c.w_n.re) pmin = std::min(pmin, p[j]);
  Vec3 s = Vec3::Zero();
  for (auto j : nl.of(i)) {
    const Vec3 r = x[j] - x[i];
    const double r2 = r.squaredNorm();
    if (r2 <= 0) continue;
    s += (p[j] - pmin) / r2 * c.w_n(std::sqrt(r2)) * r;
  }
  return LevelConstants::d / c.n0 * s;
}

/// Asymmetry vector of the neighbourhood, eq. (10):
///   F_i = d/n0 sum_j (r_j - r_i) / |r_j - r_i| W(|r_j - r_i|).
inline Vec3 asymmetry(const std::vector<Vec3>& x, const NeighborList& nl, const LevelConstants& c,
                      std::size_t i) {
  Vec3 s = Vec3::Zero();
  for (auto j : nl.of(i)) {
    const Vec3 r = x[j] - x[i];
    const double d = r.norm();
    if (d <= 0) continue;
    s += r / d * c.w_n(d);
  }
  return LevelConstants::d / c.n0 * s;
}

}  // namespace overmps::ops
