#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "level/Level.hpp"
#include "level/StepHooks.hpp"
#include "scene/Scene.hpp"

namespace overmps {

class CheckpointWriter;
class CheckpointReader;

/// The overlapping particle technique, section 3 of the paper: a fine level in a region of the
/// tank, one-way coupled to the coarse level that fills the whole tank.
///
/// Imaginary cells (edge 2r = fine spacing, centred on the fine lattice) line the truncated
/// faces of the region (the faces that are not tank walls), `band_layers` cells deep. For a fine
/// particle in an imaginary cell:
///  - the PPE gets the virtual neighbour of eq. (16): the missing number density n0 - n*_i at
///    p_cell, the coarse pressure interpolated at the cell centre;
///  - the gradient replaces p_i by p_cell, eq. (18) (or (17) with `gradient: difference`);
///  - it is on the free surface when the cell is not covered by coarse fluid (chi < chi_0):
///    (10)-(11) would call every particle there a surface particle, its neighbourhood being cut.
/// The outermost layer is the inflow/outflow cells: before each fine step an empty one covered
/// by coarse fluid (chi = V_cover / V_cell > chi_0, eqs. (12)-(15)) gets a fine particle at its
/// centre with the coarse velocity interpolated there; after it, a fine fluid particle that
/// has left the region is removed. The coarse level never sees the fine one.
///
/// With `band: buffer` (the default, chosen by measurement) a fine fluid particle that starts
/// a step in a covered imaginary cell is not solved for: it moves with the coarse velocity of
/// its cell and carries the coarse pressure there, p_cell + rho g.(x - x_cell), as a Dirichlet
/// value for the inner fine particles' PPE; the fine walls within the band do the same. The
/// band (3 cells) is deeper than the kernel radius (2.5 l_f), so every solved fine particle
/// has a full neighbourhood and (16)-(18) are not needed.
class OverlapCoupling : public StepHooks {
 public:
  OverlapCoupling(const Scene& scene, const Level& coarse);

  /// Samples the coarse level at every imaginary cell into snapshot 0 (start of the coarse
  /// step) or 1 (its end): p_cell, u_cell, chi.
  void sampleCoarse(int snapshot);
  /// The end-of-step snapshot becomes the start of the next step's.
  void keepStart() {
    p_[0] = p_[1];
    chi_[0] = chi_[1];
    u_[0] = u_[1];
  }
  /// Fraction of the coarse step at which the fine level now stands (linear in time).
  void setTheta(double theta) { theta_ = theta; }

  /// Births in empty covered inflow cells; returns how many.
  int birth(Level& fine);
  /// Removal of fine fluid particles outside the region; returns how many.
  int removal(Level& fine);

  void afterNeighbors(Level& level, double dt) override;
  void afterSurface(Level& level) override;
  bool prescribedPressure(const Level& level, std::vector<std::uint8_t>& fixed,
                          std::vector<double>& value) override;
  bool ppeCorrection(const Level& level, std::vector<double>& weight,
                     std::vector<double>& p_cell) override;
  bool gradientReference(const Level& level, std::vector<double>& p_self,
                         std::vector<Vec3>& extra) override;
  /// Coarse pressure at x (Shepard mean of coarse fluid and wall particles within re).
  double coarsePressureAt(const Vec3& x) const;

  /// Imaginary cell holding x (-1: none); the inflow/outflow cells are those with outer().
  std::int64_t cellOf(const Vec3& x) const;
  std::size_t cells() const { return centre_.size(); }
  std::size_t inflowCells() const;
  double chi(std::size_t cell) const { return interp(chi_, cell); }
  double pCell(std::size_t cell) const { return interp(p_, cell); }

  /// The coarse samples at the imaginary cells (both snapshots) and the time fraction: the
  /// next fine step interpolates between them. The cells themselves follow from the scene.
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r);

  /// Coarse water volume inside the region: coarse fluid particles there times l_c^3.
  double coarseVolumeInRegion() const;

  /// eqs. (12)-(15): sum over coarse fluid particles of the overlap of their cubes (edge
  /// l_c) with the cell of centre c and edge l_f, over the cell volume.
  static double coveredFraction(const Level& coarse, const Vec3& c, double l_f);

 private:
  double interp(const std::array<std::vector<double>, 2>& v, std::size_t k) const {
    return (1 - theta_) * v[0][k] + theta_ * v[1][k];
  }
  const Level& coarse_;
  Box region_;
  double l_f_, chi0_, clearance_;
  bool difference_gradient_;
  bool virtual_at_centroid_;
  bool buffer_;                                  // band: "buffer"
  double depth_;                                 // band depth, band_layers * l_f
  std::vector<std::pair<int, double>> faces_;    // truncated faces: (axis, coordinate)
  std::vector<std::int32_t> moved_;              // per fine particle this step: its cell or -1
  Vec3 origin_;                      // the fine lattice's cell origin (tank min)
  std::array<long, 3> lo_{}, hi_{};  // integer cell range of the region
  std::vector<std::int32_t> band_;   // dense over the region's cells: index into centre_ or -1
  std::vector<Vec3> centre_;
  std::vector<std::uint8_t> outer_;
  std::array<std::vector<double>, 2> p_, chi_;
  std::array<std::vector<Vec3>, 2> u_;
  double theta_ = 1.0;
  Vec3 rho_g_;
  bool hydrostatic_sampling_;
  double band_shift_;  ///< rho |g| overlap.band_pressure_shift, added to wet band pressures
  /// The Dirichlet value the band hands the fine PPE for a coarse pressure p: dry stays 0.
  double bandValue(double p) const { return p > 0 ? std::max(0.0, p + band_shift_) : 0.0; }
  /// Hydrostatic change of pressure from a wet sample to a point offset d from it,
  /// rho g.d, so that a Shepard mean over a kernel does not read the pressure at the
  /// samples' centroid (near the floor that is higher up, a few hundred Pa too low).
  double hydrostatic(double p_sample, const Vec3& d) const {
    return hydrostatic_sampling_ && p_sample > 0 ? rho_g_.dot(d) : 0.0;
  }
};

}  // namespace overmps
