#include "overlap/Exchange.hpp"

#include <vector>

namespace overmps {

int Exchange::removal(Level& fine) {
  auto& p = fine.particles();
  std::vector<std::uint8_t> out(p.size(), 0);
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid && !cells_.region().contains(p.pos[i])) out[i] = 1, ++n;
  if (n > 0) p.erase(out);
  return n;
}

int Exchange::birth(Level& fine) {
  auto& p = fine.particles();
  std::vector<std::uint8_t> occupied(cells_.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const auto c = cells_.cellOf(p.pos[i]);
    if (c >= 0) occupied[std::size_t(c)] = 1;
  }
  // The clearance: a particle just across the cell's face would otherwise get a twin.
  const double clear = clearance_ * cells_.spacing();
  int n = 0;
  const std::size_t before = p.size();
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    if (!cells_.outer(k) || occupied[k] || !cells_.covered(k)) continue;
    bool near = false;
    if (clear > 0) {
      fine.cells().forEachWithin(p.pos, cells_.centre(k), clear, [&](std::int32_t j) {
        near = near || (std::size_t(j) < before && p.kind[j] == Kind::Fluid);
      });
      for (std::size_t j = before; j < p.size() && !near; ++j) near = (p.pos[j] - cells_.centre(k)).norm() < clear;
    }
    if (near) continue;
    p.add(cells_.centre(k), Kind::Fluid, cells_.uCell(k));
    p.p.back() = cells_.pCell(k);
    ++n;
  }
  return n;
}

}  // namespace overmps
