#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "level/Particles.hpp"
#include "neighbors/CellList.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/LevelConstants.hpp"
#include "pressure/PressureGradient.hpp"
#include "scene/Scene.hpp"

namespace overmps {

/// Strategy for the pressure of the wall and dummy particles (numerics.wall_pressure).
class WallPressure {
 public:
  virtual ~WallPressure() = default;
  /// Wet wall particles are PPE unknowns (rows of their own).
  virtual bool wallsAreUnknowns() const = 0;
  /// Fluid rows see solid neighbours as the hydrostatic mirror of p_i.
  virtual bool mirrorsSolids() const = 0;
  /// How the pressure gradient of a fluid particle sees a solid neighbour.
  virtual SolidNeighbours inGradient() const = 0;
  /// After the PPE: the pressures of the wall particles (`wet`: those with a row) and dummies.
  /// `cells` is binned at the positions the neighbour lists were built from.
  virtual void assign(Particles& parts, const NeighborList& nl, const CellList& cells, const LevelConstants& c,
                      const std::vector<std::uint8_t>& wet, double density, const Vec3& gravity) const = 0;
};

/// "ppe" (Koshizuka & Oka 1996): wet wall particles solve the PPE like fluid ones; a dummy
/// takes its wall particle's pressure plus rho g.(r_d - r_w) where the wall is pushed (p_w > 0),
/// never less than 0.
class DummyLayerWall : public WallPressure {
 public:
  bool wallsAreUnknowns() const override { return true; }
  bool mirrorsSolids() const override { return false; }
  SolidNeighbours inGradient() const override { return SolidNeighbours::Value; }
  void assign(Particles& parts, const NeighborList& nl, const CellList& cells, const LevelConstants& c,
              const std::vector<std::uint8_t>& wet, double density, const Vec3& gravity) const override;
};

/// "neumann": the wall satisfies dp/dn = rho g.n. A fluid particle's PPE row and pressure
/// gradient see each wall or dummy neighbour j as p_i + rho g.(r_j - r_i) (its hydrostatic
/// mirror), so the wall adds no force beyond the hydrostatic one and takes no energy; water is
/// kept out by the fluid's own pressure as its neighbourhood fills. For output and probes a
/// wet wall particle gets the Shepard mean of its fluid neighbours' pressures moved there
/// hydrostatically, sum_j W (p_j + rho g.(r_w - r_j)) / sum_j W, a dummy its wall's plus
/// rho g.(r_d - r_w).
class NeumannWall : public WallPressure {
 public:
  bool wallsAreUnknowns() const override { return false; }
  bool mirrorsSolids() const override { return true; }
  SolidNeighbours inGradient() const override { return SolidNeighbours::Mirror; }
  void assign(Particles& parts, const NeighborList& nl, const CellList& cells, const LevelConstants& c,
              const std::vector<std::uint8_t>& wet, double density, const Vec3& gravity) const override;
};

/// "pushing": wall particles solve the PPE as in "ppe" (their pressure may be negative, a
/// dummy takes its wall's plus rho g.(r_d - r_w)), but a fluid particle's gradient sees a solid
/// neighbour as max(p_j, p_i + rho g.(r_j - r_i)): a wall pushes (at least hydrostatically, more
/// in an impact) and never pulls, so a negative pressure cannot draw water into it.
class PushingWall : public WallPressure {
 public:
  bool wallsAreUnknowns() const override { return true; }
  bool mirrorsSolids() const override { return false; }
  SolidNeighbours inGradient() const override { return SolidNeighbours::AtLeastMirror; }
  void assign(Particles& parts, const NeighborList& nl, const CellList& cells, const LevelConstants& c,
              const std::vector<std::uint8_t>& wet, double density, const Vec3& gravity) const override;
};

/// "extrapolated" (the ghost node of English et al. 2022, mDBC, with the Neumann condition of
/// Adami et al. 2012): every wall or dummy particle j a fluid particle sees takes the pressure
/// at its mirror image g_j across the wall's face, carried back hydrostatically,
///   p_j = max(0, a_j),  a_j + b_j.(r - g_j) the fit of p_f + rho g.(r_j - r_f) minimising
///   sum_f W(|r_f - g_j|) (a_j + b_j.(r_f - g_j) - p_f - rho g.(r_j - r_f))^2
/// over the fluid particles within r_e of g_j (Shepard's mean where they are too thin to fit a
/// slope; 0 without any): first-order, so a face's bottom layer is not pushed off the floor by
/// the fit leaning on the water behind it. The PPE sees the walls as
/// "neumann" does (dp/dn = rho g.n, no rows of their own); the gradient sees these values, so
/// that the kernel's part inside the wall continues the fluid's own pressure field (a face's
/// bottom layer, a film on the floor) instead of the walls' PPE answer.
class ExtrapolatedWall : public WallPressure {
 public:
  ExtrapolatedWall(const Box& tank, bool open_top, std::vector<Box> obstacles)
      : tank_(tank), open_top_(open_top), obstacles_(std::move(obstacles)) {}
  bool wallsAreUnknowns() const override { return false; }
  bool mirrorsSolids() const override { return true; }
  SolidNeighbours inGradient() const override { return SolidNeighbours::Value; }
  void assign(Particles& parts, const NeighborList& nl, const CellList& cells, const LevelConstants& c,
              const std::vector<std::uint8_t>& wet, double density, const Vec3& gravity) const override;
  /// The mirror image of a solid point across the nearest face of the tank (every face it lies
  /// beyond: a corner's image is its point reflection) or of the obstacle holding it.
  Vec3 ghost(const Vec3& x) const;

 private:
  Box tank_;
  bool open_top_;
  std::vector<Box> obstacles_;
};

/// numerics.wall_pressure; the tank and obstacles serve "extrapolated".
std::unique_ptr<WallPressure> makeWallPressure(WallModel model, const Box& tank, bool open_top,
                                               const std::vector<Box>& obstacles);

}  // namespace overmps
