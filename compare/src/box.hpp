#pragma once
// An axis-aligned box, e.g. the overlap region of an overlapping MPS run or an obstacle.
#include <array>

namespace overmps::compare {

using Vec3 = std::array<double, 3>;

struct Box {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  /// Closed box test: min <= p <= max on every axis.
  bool contains(const Vec3& p) const {
    for (int a = 0; a < 3; ++a)
      if (p[a] < min[a] || p[a] > max[a]) return false;
    return true;
  }
  /// Same test in the x-y plane only.
  bool containsXy(double x, double y) const { return x >= min[0] && x <= max[0] && y >= min[1] && y <= max[1]; }
};

}  // namespace overmps::compare
