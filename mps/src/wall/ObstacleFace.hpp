#pragma once
// The way out of an obstacle box: shared by the wall guard, the extrapolated wall's mirror
// images and the run's count of fluid past a face (sim/Simulation.cpp).
#include <cmath>

#include "core/Types.hpp"

namespace overmps {

/// A face of an obstacle box: its axis (-1: none), its coordinate, and how far x lies inside it.
struct ObstacleFace {
  int axis = -1;
  double at = 0;
  double depth = INFINITY;
};

/// The face of box o grown by `grow` nearest to x, among those not on the tank's boundary: a box
/// standing on the floor has no way out, and no fluid beyond, through the floor. The caller
/// decides whether x is inside the box.
inline ObstacleFace nearestFreeFace(const Box& o, const Box& tank, const Vec3& x, double grow = 0) {
  ObstacleFace f;
  for (int a = 0; a < 3; ++a) {
    const double lo = o.min[a] - grow, hi = o.max[a] + grow;
    if (o.min[a] > tank.min[a] && x[a] - lo < f.depth) f.depth = x[a] - lo, f.axis = a, f.at = lo;
    if (o.max[a] < tank.max[a] && hi - x[a] < f.depth) f.depth = hi - x[a], f.axis = a, f.at = hi;
  }
  return f;
}

}  // namespace overmps
