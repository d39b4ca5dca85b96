#pragma once
#include <cstdint>
#include <vector>

#include "core/Types.hpp"

namespace overmps {

class Level;

/// What a truncated boundary (a fine level's region, section 3) adds to a level's step.
/// A uniform level has none.
class StepHooks {
 public:
  virtual ~StepHooks() = default;
  /// After the neighbour lists are rebuilt at r*, before the PPE: births, removals, flags.
  virtual void afterNeighbors(Level& level, double dt) {}
  /// After number density and free-surface flags: a truncated boundary decides its own.
  virtual void afterSurface(Level& level) {}
  /// Eq. (16): per particle, virtual-neighbour weight (n0 - n*_i) and its pressure p_cell.
  /// Returns false when no particle needs the correction.
  virtual bool ppeCorrection(const Level& level, std::vector<double>& weight, std::vector<double>& p_cell) {
    return false;
  }
  /// Eq. (17)/(18): per particle the value of the p_i slot of (5) (NaN: the level's own
  /// gradient), and a gradient term added to it (the missing part of a cut neighbourhood).
  virtual bool gradientReference(const Level& level, std::vector<double>& p_self, std::vector<Vec3>& extra) {
    return false;
  }
  /// Particles whose pressure is prescribed this step (a Dirichlet value for their
  /// neighbours' PPE rows, not an unknown) and that the pressure correction leaves alone
  /// when they are fluid: their motion is the hook's. Returns false when there are none.
  virtual bool prescribedPressure(const Level& level, std::vector<std::uint8_t>& fixed, std::vector<double>& value) {
    return false;
  }
};

}  // namespace overmps
