#pragma once
#include <cstdint>
#include <vector>

#include "overlap/BandModel.hpp"

namespace overmps {

/// overlap.band: paper, section 3.3. A fine fluid particle in an imaginary cell is solved for:
///  - its PPE row gets the virtual neighbour of eq. (16): the missing number density
///    n0 - n*_i carrying p_cell, the coarse pressure at the cell centre
///    (virtual_neighbour: centroid puts it at the weighted centroid of the missing part of
///    the kernel instead, which makes the corrected Laplacian exact for a linear pressure);
///  - its gradient replaces p_i by p_cell: (17), p_j - p_cell (gradient: difference, the
///    default) or (18), p_j + p_cell (gradient: conservative); with the centroid, (4) over
///    the neighbours present plus the missing part as one virtual neighbour.
/// In still water this band lets the fine pressure swing by thousands of Pa (README
/// "Overlapping MPS"); the buffer band is the default.
class PaperBand : public BandModel {
 public:
  PaperBand(const ImaginaryCells& cells, bool difference, bool centroid)
      : BandModel(cells), difference_(difference), centroid_(centroid) {}
  bool ppeCorrection(const Level& level, std::vector<double>& weight, std::vector<double>& p_cell) override;
  bool gradientReference(const Level& level, std::vector<double>& p_self, std::vector<Vec3>& extra) override;

 private:
  bool difference_, centroid_;
};

}  // namespace overmps
