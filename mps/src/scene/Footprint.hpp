#pragma once
#include <optional>

#include "scene/Scene.hpp"

namespace overmps {

/// What one resolution level will hold and allocate, estimated from the scene alone, before
/// anything is allocated, so that a scene too big for the machine is refused as bad input.
struct Footprint {
  double lattice_points = 0;  ///< the generator's lattice over the tank and its wall layers
  double fluid = 0;           ///< fluid particles (a fine level: its region full of water)
  double wall = 0;            ///< wall particles (PPE rows and neighbour lists, like fluid)
  double dummy = 0;           ///< dummy particles (no rows)
  double bytes = 0;
  double particles() const { return fluid + wall + dummy; }
  double bytesPerParticle() const { return particles() > 0 ? bytes / particles() : 0; }
};

/// The level of lattice spacing h: the coarse level (no region) or a fine level in `region`.
///   bytes = 5 L + P B0 + (F + W) (B1 + 16 m) + [fine: 113 C]
/// L lattice points (1-byte layer and 4-byte particle index each, in the generator); P all
/// particles at B0 = 310 bytes (their arrays, the stepper's work arrays, the cell list, the copy
/// made when sorting, the VTK arrays); F + W particles with a neighbour row and a PPE row at
/// B1 = 100 bytes plus 16 per neighbour (4 in the list, 12 in the matrix), m the lattice
/// neighbours within the larger kernel radius; C cells of the region (the overlap's cell map
/// and imaginary-cell data).
Footprint estimateFootprint(const Scene& scene, double h, const std::optional<Box>& region);

}  // namespace overmps
