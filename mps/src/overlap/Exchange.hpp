#pragma once
#include "level/Level.hpp"
#include "overlap/ImaginaryCells.hpp"

namespace overmps {

/// Births and removals of fine fluid particles at the region's faces (section 3.1-3.2).
class Exchange {
 public:
  /// clearance: overlap.birth_clearance, in fine spacings.
  Exchange(const ImaginaryCells& cells, double clearance) : cells_(cells), clearance_(clearance) {}
  /// Before a fine sub-step: an empty inflow cell covered by coarse fluid (chi > chi_0) with no
  /// fine fluid particle within clearance * l_f of its centre gets a fine particle there,
  /// with the coarse velocity and pressure of the cell. Returns how many.
  int birth(Level& fine);
  /// After it: the fine fluid particles outside the region are removed. Returns how many.
  int removal(Level& fine);

 private:
  const ImaginaryCells& cells_;
  double clearance_;
};

}  // namespace overmps
