#include "overlap/PaperBand.hpp"

#include <limits>

namespace overmps {

/// The missing part of particle i's neighbourhood under kernel w: its weight n0 - sum_j W_ij
/// and its weighted centroid, offset delta = -sum_j r_ij W_ij / (n0 - sum_j W_ij) from x_i
/// (a full lattice has sum_j r_ij W_ij = 0).
static double missingPart(const Particles& p, const NeighborList& nl, const Kernel& w, double n0, std::size_t i,
                          Vec3& delta) {
  double n = 0;
  Vec3 s = Vec3::Zero();
  for (auto j : nl.of(i)) {
    const Vec3 r = p.pos[j] - p.pos[i];
    const double wj = w(r.norm());
    n += wj;
    s += wj * r;
  }
  const double m = n0 - n;
  delta = m > 1e-9 * n0 ? Vec3(-s / m) : Vec3::Zero();
  return std::max(0.0, m);
}

bool PaperBand::ppeCorrection(const Level& level, std::vector<double>& weight, std::vector<double>& p_cell) {
  const auto& p = level.particles();
  const auto& nl = level.neighbors();
  const auto& c = level.constants();
  weight.assign(p.size(), 0.0);
  p_cell.assign(p.size(), 0.0);
  bool any = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid || p.surface[i]) continue;
    const auto k = cells_.cellOf(p.pos[i]);
    if (k < 0) continue;
    Vec3 delta;
    weight[i] = missingPart(p, nl, c.w_lap, c.n0_lap, i, delta);
    p_cell[i] = centroid_ ? cells_.coarsePressureAt(p.pos[i] + delta) : cells_.pCell(std::size_t(k));
    any = true;
  }
  return any;
}

bool PaperBand::gradientReference(const Level& level, std::vector<double>& p_self, std::vector<Vec3>& extra) {
  const auto& p = level.particles();
  const auto& nl = level.neighbors();
  const auto& c = level.constants();
  p_self.assign(p.size(), std::numeric_limits<double>::quiet_NaN());
  extra.assign(p.size(), Vec3::Zero());
  bool any = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const auto k = cells_.cellOf(p.pos[i]);
    if (k < 0) continue;
    any = true;
    if (!centroid_) {
      // (18): p_j + p_cell; (17): p_j - p_cell, i.e. p_self = -p_cell in the conservative form.
      p_self[i] = difference_ ? -cells_.pCell(std::size_t(k)) : cells_.pCell(std::size_t(k));
      continue;
    }
    // (4) over the neighbours present, plus the missing part as one virtual neighbour at its
    // centroid carrying the coarse pressure there: first-order along the cut's normal.
    p_self[i] = -p.p[i];
    Vec3 delta;
    const double m = missingPart(p, nl, c.w_n, c.n0, i, delta);
    const double d2 = delta.squaredNorm();
    if (m > 0 && d2 > 0)
      extra[i] = LevelConstants::d / c.n0 * (cells_.coarsePressureAt(p.pos[i] + delta) - p.p[i]) / d2 * m * delta;
  }
  return any;
}

}  // namespace overmps
