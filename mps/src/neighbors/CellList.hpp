#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/Types.hpp"
#include "neighbors/NeighborList.hpp"

namespace overmps {

/// Cell-linked list over a fixed box, cells of edge >= the cut-off; particles outside the box
/// go to the nearest boundary cell (still found, only slower).
class CellList {
 public:
  CellList(const Box& bounds, double cutoff);

  /// Sorts the particle indices by cell (stable, so the result is deterministic).
  void bin(const std::vector<Vec3>& pos);

  /// Rows for every i with need[i] != 0: all j != i with |x_j - x_i| < cutoff, in cell order.
  void build(const std::vector<Vec3>& pos, const std::vector<std::uint8_t>& need,
             NeighborList& out) const;

  /// need[i] |= 1 for every particle i of `kind` whose cell touches a cell holding a particle
  /// with seed[j] != 0 (a superset of those within the cut-off of a seed); needs bin() first.
  void markNearSeeds(const std::vector<std::uint8_t>& seed, const std::vector<std::uint8_t>& candidate,
                     std::vector<std::uint8_t>& need) const;

  /// Calls f(j) for every particle j within r of x (r <= cutoff); needs bin() first.
  template <class F>
  void forEachWithin(const std::vector<Vec3>& pos, const Vec3& x, double r, F&& f) const {
    const auto c = cellOf(x);
    const double r2 = r * r;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int a = c[0] + dx, b = c[1] + dy, d = c[2] + dz;
          if (a < 0 || b < 0 || d < 0 || a >= dims_[0] || b >= dims_[1] || d >= dims_[2]) continue;
          const auto cell = linear(a, b, d);
          for (auto k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
            const auto j = sorted_[k];
            if ((pos[j] - x).squaredNorm() < r2) f(j);
          }
        }
  }

  /// Particle indices in cell order (a locality-friendly ordering of the particles).
  const std::vector<std::int32_t>& sortedIndices() const { return sorted_; }
  double cutoff() const { return cutoff_; }

 private:
  std::array<int, 3> cellOf(const Vec3& x) const;
  std::size_t linear(int a, int b, int c) const { return (std::size_t(c) * dims_[1] + b) * dims_[0] + a; }

  Vec3 origin_;
  double cutoff_, cellSize_;
  std::array<int, 3> dims_{};
  std::vector<std::int32_t> cellStart_;  // size cells + 1
  std::vector<std::int32_t> sorted_;
  std::vector<std::int32_t> cellOfParticle_;
};

/// Reference O(N^2) search, for tests.
void bruteForceNeighbors(const std::vector<Vec3>& pos, const std::vector<std::uint8_t>& need,
                         double cutoff, NeighborList& out);

}  // namespace overmps
