#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/Types.hpp"
#include "neighbors/NeighborList.hpp"

namespace overmps {

/// Cell-linked list over a fixed box, cells of edge cutoff / divisions; particles outside the
/// box go to the nearest boundary cell (still found, only slower). Cells are numbered x
/// fastest, so the cells of one (y, z) row are contiguous in the sorted order: a search visits
/// a few contiguous runs of particles rather than many small cells.
class CellList {
 public:
  /// divisions: cells per cut-off. 2 visits about half the candidates of 1 for the cut-off
  /// sphere (measured: README, "Performance"); the neighbours found are the same.
  CellList(const Box& bounds, double cutoff, int divisions = 2);

  /// Sorts the particle indices by cell (stable, so the result is deterministic).
  void bin(const std::vector<Vec3>& pos);

  /// Rows for every i with need[i] != 0: all j != i with |x_j - x_i| < cutoff, in cell order.
  /// Needs bin() at the same positions first.
  void build(const std::vector<Vec3>& pos, const std::vector<std::uint8_t>& need, NeighborList& out);

  /// need[i] |= 1 for every particle i with candidate[i] != 0 whose cell lies within the
  /// cut-off's reach (in whole cells) of a cell holding a particle with seed[j] != 0: a superset
  /// of those within the cut-off of a seed; needs bin() first.
  void markNearSeeds(const std::vector<std::uint8_t>& seed, const std::vector<std::uint8_t>& candidate,
                     std::vector<std::uint8_t>& need);

  /// Calls f(j) for every particle j within r of x (any r; cost grows as r^3), in cell order;
  /// needs bin() first.
  template <class F>
  void forEachWithin(const std::vector<Vec3>& pos, const Vec3& x, double r, F&& f) const {
    const double r2 = r * r;
    std::array<int, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      lo[a] = coord(a, x[a] - r);
      hi[a] = coord(a, x[a] + r);
    }
    for (int d = lo[2]; d <= hi[2]; ++d)
      for (int b = lo[1]; b <= hi[1]; ++b) {
        const auto end = cellStart_[linear(hi[0], b, d) + 1];
        for (auto k = cellStart_[linear(lo[0], b, d)]; k < end; ++k) {
          const auto j = sorted_[k];
          if ((pos[j] - x).squaredNorm() < r2) f(j);
        }
      }
  }

  /// Particle indices in cell order (a locality-friendly ordering of the particles).
  const std::vector<std::int32_t>& sortedIndices() const { return sorted_; }
  double cutoff() const { return cutoff_; }

 private:
  /// Cell coordinate along axis a of the value v, clamped to the box (0 for NaN).
  int coord(int a, double v) const {
    const double c = std::floor((v - origin_[a]) / cellSize_);
    return std::isfinite(c) ? int(std::clamp(c, 0.0, double(dims_[a] - 1))) : 0;
  }
  std::size_t linear(int a, int b, int c) const { return (std::size_t(c) * dims_[1] + b) * dims_[0] + a; }
  std::size_t cellCount() const { return std::size_t(dims_[0]) * dims_[1] * dims_[2]; }

  Vec3 origin_;
  double cutoff_, cellSize_;
  std::array<int, 3> dims_{};
  std::vector<std::int32_t> cellStart_;  // size cells + 1
  std::vector<std::int32_t> sorted_;
  std::vector<std::int32_t> cellOfParticle_;
  std::vector<Vec3> sortedPos_;  // pos[sorted_[k]], refreshed by build()
  // Scratch kept from call to call: a fresh large vector costs page faults every step.
  std::vector<std::int32_t> fill_;
  std::vector<std::uint8_t> near_, tmp_;
  /// build(): the rows of one block of particles; data only grows, so steps reuse it.
  struct Chunk {
    std::vector<std::int32_t> data;
    std::size_t size = 0;
  };
  std::vector<Chunk> chunks_;
};

/// Reference O(N^2) search, for tests.
void bruteForceNeighbors(const std::vector<Vec3>& pos, const std::vector<std::uint8_t>& need, double cutoff,
                         NeighborList& out);

}  // namespace overmps
