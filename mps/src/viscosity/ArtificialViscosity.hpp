#pragma once
// The artificial viscosity's operator when it is not the Laplacian (7)
// (numerics.artificial_viscosity_form; chosen in sim/Factory).
#include "level/Particles.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/LevelConstants.hpp"

namespace overmps {

class ArtificialViscosity {
 public:
  virtual ~ArtificialViscosity() = default;
  /// The acceleration of fluid particle i, wall terms included where the form has them.
  virtual Vec3 accel(const Particles& parts, const NeighborList& nl, const LevelConstants& c, std::size_t i) const = 0;
};

}  // namespace overmps
