#pragma once
#include "surface/SurfaceDetector.hpp"

namespace overmps {

/// Surface detection of the paper, eqs. (10)-(11) (Zhang and Wan 2012): particle i is on the
/// free surface when |F_i| > threshold * |F|0, with |F|0 the value on a flat surface of the
/// initial lattice. Also when n_i < density_ratio * n0: a particle with few neighbours (a drop,
/// a splash) has a small, possibly symmetric neighbourhood that (11) alone would call inner,
/// and its PPE row would be singular.
class AsymmetrySurfaceDetector : public SurfaceDetector {
 public:
  AsymmetrySurfaceDetector(double threshold, double density_ratio)
      : threshold_(threshold), density_ratio_(density_ratio) {}
  void detect(Particles& parts, const NeighborList& nl, const LevelConstants& c,
              const std::vector<std::uint8_t>& rows) const override;

 private:
  double threshold_, density_ratio_;
};

}  // namespace overmps
