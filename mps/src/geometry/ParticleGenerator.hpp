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
  /// Obstacles get a lattice of their own with a wall layer under each face (numerics.obstacle_walls).
  bool obstacle_faces = false;
};

/// Fills a cubic lattice aligned with the tank's min corner (points at min + (k + 1/2) spacing):
/// lattice points inside the tank and outside every obstacle are the fluid domain, those of them
/// inside a fluid block become fluid particles; lattice points outside the fluid domain at
/// Chebyshev lattice distance 1 from it become wall particles, at distance 2..wall_layers dummy
/// particles (each dummy takes the pressure of its nearest wall particle). With an open top
/// nothing is placed at or above the tank's top.
///
/// With obstacle_faces the tank's lattice places nothing inside an obstacle; the box is filled
/// instead with points min + (k + 1/2) h_a, h_a = size_a / max(1, round(size_a / spacing)), so
/// that each face not on the tank's boundary has a layer half a spacing h_a inside it: the
/// points 1 layer deep become wall particles, those 2..wall_layers deep dummies (each with
/// the pressure of the wall particle under its nearest face). Without it a face that falls
/// between lattice mid-planes has its wall up to 1.5 spacings inside it, and where the wall
/// guard's line lies against that wall changes with the spacing (docs/validation.md, "The
/// box's walls at its faces"). Obstacles must not touch each other then (the scene refuses it).
Particles generateParticles(const GeometrySpec& spec);

/// The boxes as the lattice of spacing h (the generator's, aligned with tank.min) fills them:
/// each box becomes the union of the cells (edge h, centred on the points) of the lattice points
/// it holds; a box that holds none is dropped. A lattice of spacing h / k (k whole) fills the
/// result with k^3 points per point of the first (overlap.fill: coarse).
std::vector<Box> latticeCells(const std::vector<Box>& boxes, const Box& tank, double h);

/// True when x lies in the tank and outside every obstacle (the space a fluid particle may use).
bool inFluidDomain(const GeometrySpec& spec, const Vec3& x);

}  // namespace overmps
