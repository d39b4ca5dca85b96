#pragma once
#include <cstdint>
#include <vector>

#include "level/Particles.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/LevelConstants.hpp"

namespace overmps {

/// Decides which particles are on the free surface (they get p = 0 in the PPE).
class SurfaceDetector {
 public:
  virtual ~SurfaceDetector() = default;
  /// Sets parts.surface[i] for every i with rows[i] != 0 (number densities already in parts.n).
  virtual void detect(Particles& parts, const NeighborList& nl, const LevelConstants& c,
                      const std::vector<std::uint8_t>& rows) const = 0;
};

}  // namespace overmps
