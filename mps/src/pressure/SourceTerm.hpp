#pragma once
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "level/Particles.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/LevelConstants.hpp"
#include "scene/Scene.hpp"

namespace overmps {

/// What a source term reads: the level at the predicted state (r*, u*, n*), the rows to fill.
struct SourceInput {
  const Particles& parts;
  const NeighborList& nl;
  const LevelConstants& c;
  const std::vector<double>& pair_w;      ///< W(|r_ij|) of every neighbour-list entry
  const std::vector<std::int32_t>& rows;  ///< particles that get a PPE row
  const std::vector<std::uint8_t>& unknown;
  double dt_source;  ///< the time scale of the source: the step, or longer (time-scale correction)
  double density;
  /// Space potential: a neighbourhood short of n0 is the free surface's, not an expansion: the
  /// density error counts only where n > n0.
  bool compression_only = false;
  /// n*_i - n0, or its positive part with compression_only.
  double densityExcess(std::size_t i) const {
    const double dn = parts.n[i] - c.n0;
    return compression_only ? std::max(0.0, dn) : dn;
  }
};

/// Strategy for the right-hand side s_i of the PPE  <lap p>_i - rho kappa/dt^2 p_i = s_i,
/// written for every particle with unknown[i] (others are left untouched).
class SourceTerm {
 public:
  virtual ~SourceTerm() = default;
  virtual void compute(const SourceInput& in, std::vector<double>& s) const = 0;
};

/// The mixed source of the paper, eq. (9) (Tanaka & Masunaga 2010, Lee et al. 2011):
///   s_i = (1 - gamma) rho/dt_s <div u*>_i - gamma rho/dt_s^2 (n*_i - n0)/n0,
/// with the divergence (6).
class MixedSource : public SourceTerm {
 public:
  explicit MixedSource(double gamma) : gamma_(gamma) {}
  void compute(const SourceInput& in, std::vector<double>& s) const override;

 private:
  double gamma_;
};

/// The higher-order source of Khayyer & Gotoh (2009): the time derivative of the number
/// density taken from the kernel's derivative instead of differenced between steps,
///   Dn_i/Dt = sum_j dW/dr (r_ij . u_ij) / |r_ij|,   s_i = -rho/(n_rate dt_s) Dn*_i/Dt,
/// (u_ij = u*_j - u*_i), and optionally the error-compensating terms of Khayyer & Gotoh (2011),
/// which act only where the density error exists (and grows):
///   s_i = -rho/dt_s [ (1 + |e_i|) Dn*_i/Dt / n_rate + |dt_s/n_rate Dn*_i/Dt| e_i / dt_s ],
///   e_i = (n*_i - n0)/n0.
/// The papers divide Dn/Dt by n0; with this kernel a uniform expansion then reads 1.33 times
/// its divergence on the lattice, so n_rate (LevelConstants) takes its place: the source is
/// rho/dt div u there, as the mixed source's.
class HighOrderSource : public SourceTerm {
 public:
  explicit HighOrderSource(bool error_compensation) : ecs_(error_compensation) {}
  void compute(const SourceInput& in, std::vector<double>& s) const override;

 private:
  bool ecs_;
};

/// numerics.source.
std::unique_ptr<SourceTerm> makeSourceTerm(Source source, double gamma);

}  // namespace overmps
