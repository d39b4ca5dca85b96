#pragma once
#include <vector>

#include "core/Types.hpp"
#include "regularisation/Regulariser.hpp"

namespace overmps {

/// The walls as the geometry they are (the tank's faces and the obstacles' boxes, Harada et
/// al. 2008 represent them explicitly too): after the step, a fluid particle whose centre has
/// come closer than distance * l0 to a face, or past it, is put back at that distance along
/// the face's normal and loses the part of its velocity that points into the face (the
/// pressure should have stopped it; this catches what the wall particles let through, so that
/// no water leaves the tank). Counted as a regulariser: run.json "energy.regularisation".
class WallGuard : public Regulariser {
 public:
  WallGuard(const Box& tank, bool open_top, std::vector<Box> obstacles, double distance)
      : tank_(tank), open_top_(open_top), obstacles_(std::move(obstacles)), distance_(distance) {}
  Stage stage() const override { return Stage::AfterCorrection; }
  RegulariseStats apply(RegulariseContext& ctx) const override;

 private:
  Box tank_;
  bool open_top_;
  std::vector<Box> obstacles_;
  double distance_;
};

}  // namespace overmps
