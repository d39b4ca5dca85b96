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
///   bytes = 5 L + P B0 + (F + W) (B1 + 22 m) + [fine: 113 C]
/// L lattice points (1-byte layer and 4-byte particle index each, in the generator); P all
/// particles at B0 = 310 bytes (their arrays, the stepper's work arrays, the cell list, the copy
/// made when sorting, the VTK arrays); F + W particles with a neighbour row and a PPE row at
/// B1 = 490 bytes (the PPE's and the CG's vectors, index lists, the buffers kept from step to
/// step) plus 22 per lattice neighbour, m of them within the larger kernel radius (80 at 2.5
/// spacings); C cells of the region (the overlap's cell map and imaginary-cell data). An entry
/// of a row costs 4 bytes in the list, 8 for its kernel value kept through the step, about 7 in
/// the search's block buffers and 6 in the matrix (its upper half); rows hold fewer entries
/// than m on average (54 on the 0.04 m Kleefsman scene). B1 and the 22 are fitted to the peak
/// RSS (`/usr/bin/time`, 50 steps) of the Kleefsman scenes: 0.02 m 306 MB (estimate 311), 0.04 m
/// 61 MB (estimate 52; some 9 MB of the RSS are the program and its libraries).
Footprint estimateFootprint(const Scene& scene, double h, const std::optional<Box>& region);

}  // namespace overmps
