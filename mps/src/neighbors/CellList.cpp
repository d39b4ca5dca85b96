#include "neighbors/CellList.hpp"

#include <algorithm>
#include <cmath>

namespace overmps {

CellList::CellList(const Box& bounds, double cutoff)
    : origin_(bounds.min), cutoff_(cutoff), cellSize_(cutoff) {
  for (int a = 0; a < 3; ++a)
    dims_[a] = std::max(1, int(std::ceil((bounds.max[a] - bounds.min[a]) / cellSize_)));
}

std::array<int, 3> CellList::cellOf(const Vec3& x) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const double v = std::floor((x[a] - origin_[a]) / cellSize_);
    c[a] = std::isfinite(v) ? std::clamp(int(std::clamp(v, -1.0, double(dims_[a]))), 0, dims_[a] - 1) : 0;
  }
  return c;
}

void CellList::bin(const std::vector<Vec3>& pos) {
  const std::size_t n = pos.size();
  const std::size_t cells = std::size_t(dims_[0]) * dims_[1] * dims_[2];
  cellOfParticle_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = cellOf(pos[i]);
    cellOfParticle_[i] = std::int32_t(linear(c[0], c[1], c[2]));
  }
  cellStart_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cellStart_[cellOfParticle_[i] + 1];
  for (std::size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  sorted_.resize(n);
  std::vector<std::int32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill[cellOfParticle_[i]]++] = std::int32_t(i);
}

void CellList::build(const std::vector<Vec3>& pos, const std::vector<std::uint8_t>& need,
                     NeighborList& out) const {
  const std::size_t n = pos.size();
  out.start.assign(n + 1, 0);
  auto visit = [&](std::size_t i, auto&& emit) {
    forEachWithin(pos, pos[i], cutoff_, [&](std::int32_t j) {
      if (std::size_t(j) != i) emit(j);
    });
  };
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (!need[i]) continue;
    std::int64_t count = 0;
    visit(i, [&](std::int32_t) { ++count; });
    out.start[i + 1] = count;
  }
  for (std::size_t i = 0; i < n; ++i) out.start[i + 1] += out.start[i];
  out.index.resize(std::size_t(out.start[n]));
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    if (!need[i]) continue;
    auto w = out.start[i];
    visit(i, [&](std::int32_t j) { out.index[w++] = j; });
  }
}

void CellList::markNearSeeds(const std::vector<std::uint8_t>& seed,
                             const std::vector<std::uint8_t>& candidate,
                             std::vector<std::uint8_t>& need) const {
  const std::size_t cells = std::size_t(dims_[0]) * dims_[1] * dims_[2];
  std::vector<std::uint8_t> seeded(cells, 0), near(cells, 0);
  for (std::size_t i = 0; i < seed.size(); ++i)
    if (seed[i]) seeded[cellOfParticle_[i]] = 1;
#pragma omp parallel for schedule(static)
  for (int c = 0; c < dims_[2]; ++c)
    for (int b = 0; b < dims_[1]; ++b)
      for (int a = 0; a < dims_[0]; ++a) {
        bool any = false;
        for (int dz = -1; dz <= 1 && !any; ++dz)
          for (int dy = -1; dy <= 1 && !any; ++dy)
            for (int dx = -1; dx <= 1 && !any; ++dx) {
              const int x = a + dx, y = b + dy, z = c + dz;
              if (x < 0 || y < 0 || z < 0 || x >= dims_[0] || y >= dims_[1] || z >= dims_[2]) continue;
              any = seeded[linear(x, y, z)];
            }
        near[linear(a, b, c)] = any;
      }
  for (std::size_t i = 0; i < need.size(); ++i)
    if (candidate[i] && near[cellOfParticle_[i]]) need[i] = 1;
}

void bruteForceNeighbors(const std::vector<Vec3>& pos, const std::vector<std::uint8_t>& need,
                         double cutoff, NeighborList& out) {
  const std::size_t n = pos.size();
  out.start.assign(n + 1, 0);
  out.index.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (need[i])
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && (pos[j] - pos[i]).squaredNorm() < cutoff * cutoff) out.index.push_back(std::int32_t(j));
    out.start[i + 1] = std::int64_t(out.index.size());
  }
}

}  // namespace overmps
