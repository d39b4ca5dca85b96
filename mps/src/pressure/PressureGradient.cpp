#include "pressure/PressureGradient.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <stdexcept>

namespace overmps {

PressureGradient::PressureGradient(Gradient form, bool correction, double threshold, SolidNeighbours solids,
                                   const Vec3& rho_g, bool space_potential, double reference_ramp, double density_floor,
                                   bool fallback_floor)
    : correction_(correction),
      solids_(solids),
      spp_(space_potential),
      rho_g_(rho_g),
      threshold_(threshold),
      ramp_(reference_ramp),
      floor_(density_floor),
      fallback_floor_(fallback_floor) {
  ref_ = form == Gradient::Minimum      ? Reference::Minimum
         : form == Gradient::Difference ? Reference::Self
                                        : Reference::Negative;
}

std::pair<Vec3, double> PressureGradient::atmosphere(const Particles& parts, const NeighborList& nl,
                                                     const LevelConstants& c, const double* w, std::size_t i) const {
  if (!spp_ || parts.n[i] >= c.n0) return {Vec3::Zero(), 0.0};
  const auto& x = parts.pos;
  const auto row = nl.of(i);
  Vec3 centroid = Vec3::Zero();
  for (std::size_t k = 0; k < row.size(); ++k) centroid += w[k] * (x[row[k]] - x[i]);
  const double len = centroid.norm();
  if (len <= 0) return {Vec3::Zero(), 0.0};
  const double weight = c.w_n(0.5 * c.l0) * std::min(1.0, 2.0 * (c.n0 - parts.n[i]) / c.n0);
  return {-0.5 * c.l0 / len * centroid, weight};
}

void PressureGradient::prepare(const Particles& parts, const NeighborList& nl, const LevelConstants& c,
                               const std::vector<double>& pair_w, const std::vector<std::int32_t>& fluid) {
  if (!correction_) return;
  m_.resize(parts.size());
  corrected_.assign(parts.size(), 0);
  const double full = c.n0 / LevelConstants::d;  // eigenvalues of the sum on a full lattice
  const Mat3 plain = Mat3::Identity() / full;
  const auto& x = parts.pos;
  long count = 0;
  const long nf = long(fluid.size());
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (long f = 0; f < nf; ++f) {
    const std::size_t i = std::size_t(fluid[f]);
    const auto row = nl.of(i);
    const double* w = pair_w.data() + nl.start[i];
    Mat3 s = Mat3::Zero();
    for (std::size_t k = 0; k < row.size(); ++k) {
      const Vec3 r = x[row[k]] - x[i];
      const double r2 = r.squaredNorm();
      if (r2 <= 0 || w[k] <= 0) continue;
      s.noalias() += (w[k] / r2) * r * r.transpose();
    }
    if (spp_) {
      const auto [r, wa] = atmosphere(parts, nl, c, w, i);
      if (wa > 0) s.noalias() += (wa / r.squaredNorm()) * r * r.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Mat3> eig;
    eig.computeDirect(s);
    if (eig.eigenvalues().minCoeff() > threshold_ * full) {
      m_[i] = s.inverse();
      corrected_[i] = 1;
      ++count;
    } else {
      m_[i] = plain;
    }
  }
  corrected_count_ = count;
}

Vec3 PressureGradient::withReference(const Particles& parts, const NeighborList& nl, const LevelConstants& c,
                                     const double* w, std::size_t i, double p_ref) const {
  const auto& x = parts.pos;
  const auto row = nl.of(i);
  Vec3 s = Vec3::Zero();
  for (std::size_t k = 0; k < row.size(); ++k) {
    const auto j = row[k];
    const Vec3 r = x[j] - x[i];
    const double r2 = r.squaredNorm();
    if (r2 <= 0) continue;
    s += (value(parts, i, j) - p_ref) / r2 * w[k] * r;
  }
  if (spp_) {
    const auto [r, wa] = atmosphere(parts, nl, c, w, i);
    if (wa > 0) s += (0.0 - p_ref) / r.squaredNorm() * wa * r;
  }
  // (a floor of 1 keeps the fallback's d/n0 I as stored: the same bits as before the floor)
  if (correction_ && (corrected_[i] || floor_ >= 1 || !fallback_floor_)) return m_[i] * s;
  if (floor_ < 1) return LevelConstants::d / std::max(floor_ * c.n0, std::min(parts.n[i], c.n0)) * s;
  return LevelConstants::d / c.n0 * s;
}

Vec3 PressureGradient::at(const Particles& parts, const NeighborList& nl, const LevelConstants& c, const double* w,
                          std::size_t i) const {
  const auto& p = parts.p;
  double ref = p[i];
  if (ref_ == Reference::Negative) {
    ref = -p[i];
  } else if (ref_ == Reference::Minimum) {
    const auto& x = parts.pos;
    const double re2 = c.w_n.re * c.w_n.re;
    for (auto j : nl.of(i))
      if ((x[j] - x[i]).squaredNorm() < re2) ref = std::min(ref, value(parts, i, j));
    if (spp_ && parts.n[i] < c.n0) {
      // the atmosphere's p = 0 counts for the minimum, fully at once or over the ramp
      const double theta = ramp_ > 0 ? std::min(1.0, (c.n0 - parts.n[i]) / (ramp_ * c.n0)) : 1.0;
      ref = std::min(ref, (1.0 - theta) * ref);
    }
  }
  return withReference(parts, nl, c, w, i, ref);
}

}  // namespace overmps
