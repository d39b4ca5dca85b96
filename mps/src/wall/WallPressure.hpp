#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "level/Particles.hpp"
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
  virtual void assign(Particles& parts, const NeighborList& nl, const LevelConstants& c,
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
  void assign(Particles& parts, const NeighborList& nl, const LevelConstants& c, const std::vector<std::uint8_t>& wet,
              double density, const Vec3& gravity) const override;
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
  void assign(Particles& parts, const NeighborList& nl, const LevelConstants& c, const std::vector<std::uint8_t>& wet,
              double density, const Vec3& gravity) const override;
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
  void assign(Particles& parts, const NeighborList& nl, const LevelConstants& c, const std::vector<std::uint8_t>& wet,
              double density, const Vec3& gravity) const override;
};

/// numerics.wall_pressure.
std::unique_ptr<WallPressure> makeWallPressure(WallModel model);

}  // namespace overmps
