#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "level/Level.hpp"
#include "scene/Scene.hpp"

namespace overmps {

/// Samples the scene's probes from a level, every step.
///  - Pressure probe: Shepard mean of the pressures of fluid and wall particles within
///    R = probe_radius * l0 of the point, weighted by the kernel (3) with re = R:
///      p(x) = sum_j p_j W(|r_j - x|) / sum_j W(|r_j - x|)   (0 when no particle is near).
///    Wall particles carry the PPE pressure on the solid face, where pressure sensors sit.
///  - Height probe: the water volume per unit area above (x, y), by cloud-in-cell weights:
///      h(x, y) = sum_fluid l0^3 T(x_j - x) T(y_j - y),   T(s) = max(0, 1 - |s|/b) / b,
///    b = height_gauge_width l0, which is exact (N_z l0) for a resting lattice column wherever
///    the gauge sits between particles (b a whole number of spacings), and, like a wire gauge,
///    sees every particle above the point. On a lattice the flow has stretched past the gauge
///    it ripples at u / spacing; a wider b averages that out (its footprint must stay clear of
///    the walls).
class ProbeSampler {
 public:
  ProbeSampler(const Scene& scene);
  std::vector<std::string> names() const;
  std::size_t size() const { return pressure_.size() + height_.size(); }
  /// Values in names() order. levels[0] is the coarse level, levels[1] (if any) the fine one:
  /// a probe in the overlap region reads the fine level (see sample()).
  void sample(const std::vector<const Level*>& levels, std::vector<double>& out) const;
  double pressureAt(const Level& level, const Vec3& x) const;
  /// Only fluid particles with zmin <= z < zmax count.
  double heightAt(const Level& level, double x, double y, double zmin = -INFINITY, double zmax = INFINITY) const;

 private:
  std::vector<PressureProbe> pressure_;
  std::vector<HeightProbe> height_;
  double radius_;  // in spacings
  double width_;   // in spacings
  std::optional<Box> fine_region_;
};

}  // namespace overmps
