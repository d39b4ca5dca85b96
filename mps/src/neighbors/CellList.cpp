#include "neighbors/CellList.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace overmps {

CellList::CellList(const Box& bounds, double cutoff, int divisions)
    : origin_(bounds.min), cutoff_(cutoff), cellSize_(cutoff / std::max(1, divisions)) {
  for (int a = 0; a < 3; ++a) dims_[a] = std::max(1, int(std::ceil((bounds.max[a] - bounds.min[a]) / cellSize_)));
}

void CellList::bin(const std::vector<Vec3>& pos) {
  const std::size_t n = pos.size();
  const std::size_t cells = cellCount();
  cellOfParticle_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    cellOfParticle_[i] = std::int32_t(linear(coord(0, pos[i][0]), coord(1, pos[i][1]), coord(2, pos[i][2])));
  cellStart_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cellStart_[cellOfParticle_[i] + 1];
  for (std::size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  sorted_.resize(n);
  fill_.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill_[cellOfParticle_[i]]++] = std::int32_t(i);
}

void CellList::build(const std::vector<Vec3>& pos, const std::vector<std::uint8_t>& need, NeighborList& out) {
  const std::size_t n = pos.size();
  sortedPos_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) sortedPos_[k] = pos[sorted_[k]];

  const double r = cutoff_, r2 = r * r, slack = 1e-9 * cellSize_;
  const double inf = std::numeric_limits<double>::infinity();
  // Distance from v to the slab of cell c along axis a (0 inside; boundary cells unbounded).
  auto gap = [&](int a, int c, double v) {
    const double lo = c == 0 ? -inf : origin_[a] + c * cellSize_;
    const double hi = c == dims_[a] - 1 ? inf : origin_[a] + (c + 1) * cellSize_;
    return std::max(0.0, std::max(lo - v, v - hi) - slack);
  };
  // The rows of cells (b, d) within the cut-off of x_i, and in each row the cells that the
  // cut-off sphere reaches (its chord at the row's nearest point): one contiguous run of
  // sorted particles per row. Boundary cells reach to infinity (they hold the particles
  // outside the box); the pruning gaps are reduced by a hair so rounding never drops a pair.
  // (The running size is a local of the caller: written into the Chunk after every run, it
  // would bounce between the cores, as neighbouring blocks' Chunks share cache lines.)
  auto visit = [&](std::size_t i, std::vector<std::int32_t>& data, std::size_t& size) {
    const Vec3& xi = pos[i];
    const int d0 = coord(2, xi[2] - r), d1 = coord(2, xi[2] + r);
    const int b0 = coord(1, xi[1] - r), b1 = coord(1, xi[1] + r);
    for (int d = d0; d <= d1; ++d) {
      const double gz = gap(2, d, xi[2]);
      const double rz2 = r2 - gz * gz;
      if (rz2 <= 0) continue;
      for (int b = b0; b <= b1; ++b) {
        const double gy = gap(1, b, xi[1]);
        const double ryz2 = rz2 - gy * gy;
        if (ryz2 <= 0) continue;
        const double rx = std::sqrt(ryz2);
        const auto k0 = cellStart_[linear(coord(0, xi[0] - rx), b, d)];
        const auto k1 = cellStart_[linear(coord(0, xi[0] + rx), b, d) + 1];
        // Branch-free append: the distance test is a coin flip for the branch predictor.
        if (size + std::size_t(k1 - k0) > data.size())
          data.resize(std::max(2 * data.size(), size + std::size_t(k1 - k0)));
        std::int32_t* out = data.data();
        std::size_t w = size;
        for (auto k = k0; k < k1; ++k) {
          const std::int32_t j = sorted_[k];
          out[w] = j;
          w += ((sortedPos_[k] - xi).squaredNorm() < r2) & (std::size_t(j) != i);
        }
        size = w;
      }
    }
  };

  // One pass: each block of particles writes its rows into its own buffer, then the buffers
  // are copied into place. (Counting first and filling second would search twice.)
  constexpr std::size_t block = 256;
  const std::size_t blocks = (n + block - 1) / block;
  if (chunks_.size() < blocks) chunks_.resize(blocks);
  out.start.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t c = 0; c < blocks; ++c) {
    auto& data = chunks_[c].data;
    std::size_t size = 0;
    const std::size_t end = std::min(n, (c + 1) * block);
    for (std::size_t i = c * block; i < end; ++i) {
      if (!need[i]) continue;
      const std::size_t before = size;
      visit(i, data, size);
      out.start[i + 1] = std::int64_t(size - before);
    }
    chunks_[c].size = size;
  }
  for (std::size_t i = 0; i < n; ++i) out.start[i + 1] += out.start[i];
  out.index.resize(std::size_t(out.start[n]));
#pragma omp parallel for schedule(dynamic, 4)
  for (std::size_t c = 0; c < blocks; ++c)
    if (chunks_[c].size > 0)
      std::memcpy(out.index.data() + out.start[c * block], chunks_[c].data.data(),
                  chunks_[c].size * sizeof(std::int32_t));
}

void CellList::markNearSeeds(const std::vector<std::uint8_t>& seed, const std::vector<std::uint8_t>& candidate,
                             std::vector<std::uint8_t>& need) {
  const std::size_t cells = cellCount();
  // Cells holding a seed, dilated by the reach along x, then y, then z (separably: a box).
  const int reach = int(std::ceil(cutoff_ / cellSize_ - 1e-9));
  auto& near = near_;
  auto& tmp = tmp_;
  near.assign(cells, 0);
  tmp.assign(cells, 0);
  for (std::size_t i = 0; i < seed.size(); ++i)
    if (seed[i]) near[cellOfParticle_[i]] = 1;
  // 1-D dilation of one line of cells by a running count over the window [q - reach, q + reach].
  auto dilate = [reach](const std::uint8_t* in, std::uint8_t* out, std::size_t base, std::size_t stride, int len) {
    int count = 0;
    for (int q = 0; q < std::min(reach, len); ++q) count += in[base + q * stride];
    for (int q = 0; q < len; ++q) {
      if (q + reach < len) count += in[base + (q + reach) * stride];
      if (q - reach - 1 >= 0) count -= in[base + (q - reach - 1) * stride];
      out[base + q * stride] = count > 0;
    }
  };
  const int nx = dims_[0], ny = dims_[1], nz = dims_[2];
  tmp.swap(near);  // x lines
#pragma omp parallel for schedule(static)
  for (int c = 0; c < nz; ++c)
    for (int b = 0; b < ny; ++b) dilate(tmp.data(), near.data(), linear(0, b, c), 1, nx);
  tmp.swap(near);  // y lines
#pragma omp parallel for schedule(static)
  for (int c = 0; c < nz; ++c)
    for (int a = 0; a < nx; ++a) dilate(tmp.data(), near.data(), linear(a, 0, c), std::size_t(nx), ny);
  tmp.swap(near);  // z lines
#pragma omp parallel for schedule(static)
  for (int b = 0; b < ny; ++b)
    for (int a = 0; a < nx; ++a) dilate(tmp.data(), near.data(), linear(a, b, 0), std::size_t(nx) * ny, nz);
  for (std::size_t i = 0; i < need.size(); ++i)
    if (candidate[i] && near[cellOfParticle_[i]]) need[i] = 1;
}

void bruteForceNeighbors(const std::vector<Vec3>& pos, const std::vector<std::uint8_t>& need, double cutoff,
                         NeighborList& out) {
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
