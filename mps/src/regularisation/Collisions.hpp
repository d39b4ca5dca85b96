#pragma once
#include "regularisation/Regulariser.hpp"

namespace overmps {

/// Collision model for pairs closer than distance * l0 (Lee et al. 2011): the approaching part
/// of the relative normal velocity is removed with restitution e, split equally between two
/// fluid particles, taken whole by a fluid particle hitting a wall:
///   du_i = - sum_j s_j (1 + e) max(0, (u_i - u_j).n_ij) n_ij,  s_j = 1/2 (fluid), 1 (wall),
/// the position moving with it (dx_i = dt du_i). Uses the velocities from before any correction
/// of this pass, so the result does not depend on the order of particles or threads.
class Collisions : public Regulariser {
 public:
  Collisions(double distance, double restitution) : distance_(distance), e_(restitution) {}
  Stage stage() const override { return Stage::BeforeDensity; }
  RegulariseStats apply(RegulariseContext& ctx) const override;

 private:
  double distance_, e_;
};

}  // namespace overmps
