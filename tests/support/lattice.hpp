#pragma once
// A cubic lattice of fluid particles with its neighbour rows: the known answer the operator and
// method tests (tests/mps) check against.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "level/Particles.hpp"
#include "neighbors/CellList.hpp"
#include "operators/LevelConstants.hpp"

namespace support {

/// (2 half + 1)^3 fluid particles at origin + (i, j, k) l0, |i|, |j|, |k| <= half, of which only
/// k <= zmax are kept (a flat free surface when zmax < half); neighbour rows within re l0, the
/// kernel value of each stored pair (w, in the rows' order) and each particle's number density.
struct Lattice {
  overmps::Particles parts;
  overmps::NeighborList nl;
  overmps::LevelConstants c;
  std::vector<double> w;
  std::vector<std::int32_t> all;  ///< every particle's index
  std::size_t centre = 0;         ///< the particle at the origin

  Lattice(double l0, int half, double re, int zmax = 100, const overmps::Vec3& origin = overmps::Vec3::Zero())
      : c(overmps::LevelConstants::make(l0, re, re)) {
    for (int i = -half; i <= half; ++i)
      for (int j = -half; j <= half; ++j)
        for (int k = -half; k <= std::min(half, zmax); ++k) {
          if (i == 0 && j == 0 && k == 0) centre = parts.size();
          parts.add(origin + overmps::Vec3(i, j, k) * l0, overmps::Kind::Fluid);
        }
    index();
  }

  /// Rebuilds the rows, w and n (after particles moved or were replaced).
  void index() {
    overmps::CellList cl(overmps::Box{overmps::Vec3::Constant(-1.0), overmps::Vec3::Constant(1.0)}, c.w_n.re * 1.05);
    cl.bin(parts.pos);
    std::vector<std::uint8_t> need(parts.size(), 1);
    cl.build(parts.pos, need, nl);
    w.assign(nl.index.size(), 0.0);
    all.clear();
    for (std::size_t i = 0; i < parts.size(); ++i) {
      all.push_back(std::int32_t(i));
      double n = 0;
      for (auto k = nl.start[i]; k < nl.start[i + 1]; ++k) {
        w[std::size_t(k)] = c.w_n((parts.pos[nl.index[std::size_t(k)]] - parts.pos[i]).norm());
        n += w[std::size_t(k)];
      }
      parts.n[i] = n;
    }
  }
};

}  // namespace support
