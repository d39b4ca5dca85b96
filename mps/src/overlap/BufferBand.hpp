#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "overlap/BandModel.hpp"

namespace overmps {

/// overlap.band: buffer (the default, chosen by measurement: README "Overlapping MPS").
///
/// A fine fluid particle that starts a step in a covered imaginary cell k is not solved for:
/// it moves with the coarse velocity of its cell, u = u_k, r = x^n + dt u_k, and carries the
/// coarse pressure there, p_k + rho g.(x - x_k), as a Dirichlet value for the PPE of the inner
/// fine particles; the fine walls within the band's depth of a truncated face take the coarse
/// pressure too (they miss the fluid beyond the face). The band (3 cells) is deeper than the
/// kernel radius (2.5 l_f), so every solved fine particle has a full neighbourhood and (16)-(18)
/// are not needed.
class BufferBand : public BandModel {
 public:
  /// shift: rho |g| overlap.band_pressure_shift, added to wet band pressures.
  BufferBand(const ImaginaryCells& cells, double shift) : BandModel(cells), shift_(shift) {}
  void afterNeighbors(Level& level, double dt) override;
  void afterSurface(Level& level) override;
  bool prescribedPressure(const Level& level, std::vector<std::uint8_t>& fixed, std::vector<double>& value) override;

 private:
  /// The Dirichlet value handed to the fine PPE for a coarse pressure p: dry stays 0.
  double bandValue(double p) const { return p > 0 ? std::max(0.0, p + shift_) : 0.0; }
  double shift_;
  std::vector<std::int32_t> moved_;  // per fine particle this step: its cell, or -1
};

}  // namespace overmps
