#pragma once
#include <optional>
#include <vector>

#include "core/Types.hpp"
#include "level/Particles.hpp"

namespace overmps {

/// What the particle generator needs to know of a scene.
struct GeometrySpec {
  Box tank;
  bool open_top = true;
  std::vector<Box> obstacles;
  std::vector<Box> fluid;
  double spacing = 0;
  int wall_layers = 3;
  std::optional<Box> clip;  ///< emit only particles inside this box (a fine level's region)
};

/// Fills a cubic lattice aligned with the tank's min corner (points at min + (k + 1/2) spacing):
/// lattice points inside the tank and outside every obstacle are the fluid domain, those of them
/// inside a fluid block become fluid particles; lattice points outside the fluid domain at
/// Chebyshev lattice distance 1 from it become wall particles, at distance 2..wall_layers dummy
/// particles (each dummy takes the pressure of its nearest wall particle). With an open top
/// nothing is placed at or above the tank's top.
Particles generateParticles(const GeometrySpec& spec);

/// True when x lies in the tank and outside every obstacle (the space a fluid particle may use).
bool inFluidDomain(const GeometrySpec& spec, const Vec3& x);

}  // namespace overmps
