#pragma once
#include "regularisation/Regulariser.hpp"

namespace overmps {

/// Dynamic stabilisation after Tsuruta, Khayyer & Gotoh (2013): every pair closer than
/// d = distance * l0 gets the momentum-conserving correction that would restore it to d within
/// one step, whatever its relative velocity (a collision model acts only on approaching pairs
/// and takes energy; this only separates):
///   du_i = -(1/dt) sum_{j: r_ij < d} s_j (d - r_ij) r_ij/|r_ij|,  s_j = 1/2 (fluid), 1 (wall),
///   dx_i = dt du_i,
/// applied after the pressure correction.
class DynamicStabilisation : public Regulariser {
 public:
  explicit DynamicStabilisation(double distance) : distance_(distance) {}
  Stage stage() const override { return Stage::AfterCorrection; }
  RegulariseStats apply(RegulariseContext& ctx) const override;

 private:
  double distance_;
};

}  // namespace overmps
