#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "level/Particles.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/LevelConstants.hpp"
#include "scene/Scene.hpp"

namespace overmps {

using Mat3 = Eigen::Matrix3d;

/// How the pressure gradient of a fluid particle i sees a wall or dummy neighbour j: its
/// pressure as it is, its hydrostatic mirror p_i + rho g.(r_j - r_i), or the larger of the two
/// (the wall models, wall/WallPressure.hpp).
enum class SolidNeighbours { Value, Mirror, AtLeastMirror };

/// The pressure gradient of the correction step (numerics.gradient), optionally with the
/// corrective matrix of Khayyer & Gotoh (2011) (numerics.gradient_correction):
///   <grad p>_i = M_i sum_j (p_j - p_ref,i) (r_j - r_i) / |r_j - r_i|^2 W(|r_j - r_i|),
///   "minimum":      p_ref,i = min(p_i, p_j over the neighbours) (Koshizuka & Oka 1996),
///   "difference":   p_ref,i = p_i, eq. (4),
///   "conservative": p_ref,i = -p_i, eq. (5),
/// M_i = d/n0 I without correction, or d/max(f n0, min(n_i, n0)) I with a density floor
/// f < 1 (numerics.gradient_density_floor): a particle short of neighbours (a free surface)
/// divides by the weight it has, which on a flat surface layer under a hydrostatic field takes
/// the gradient from 0.73 of the field's to 1.03 of it. With the correction
/// M_i = C_i = [sum_j W_ij r_ij (x) r_ij / |r_ij|^2]^-1, which makes "difference" exact for a
/// linear field on any neighbourhood; where the neighbourhood is too thin for C_i (its smallest
/// eigenvalue below threshold times the full lattice's n0/d: a sheet, a splash) the uncorrected
/// M_i is kept, with its density floor (numerics.gradient_correction_fallback_floor). With mirrored solids (a Neumann
/// wall) a wall or dummy neighbour counts as p_j = p_i + rho g.(r_j - r_i).
class PressureGradient {
 public:
  enum class Reference { Minimum, Self, Negative };
  /// space_potential: a particle short of n0 sees the atmosphere as a neighbour at p = 0, half
  /// a spacing out along the normal -sum_j W_ij r_ij / |.|, weighted W(l0/2) min(1, 2 (n0 - n_i)
  /// / n0): it completes the corrective matrix at a free surface and counts for the minimum.
  /// reference_ramp (numerics.gradient_reference_ramp): the width in n / n0 over which the
  /// minimum's reference falls from p_min to 0 below n0 under the space potential; 0: a jump.
  /// density_floor: f of the uncorrected M_i above; 1: d/n0. fallback_floor: where C_i is not
  /// used the floor holds too; false: d/n0 there.
  PressureGradient(Gradient form, bool correction, double threshold, SolidNeighbours solids = SolidNeighbours::Value,
                   const Vec3& rho_g = Vec3::Zero(), bool space_potential = false, double reference_ramp = 0,
                   double density_floor = 1, bool fallback_floor = true);

  /// C_i (or the uncorrected d/n0 I) of every particle listed, from the stored pair weights.
  void prepare(const Particles& parts, const NeighborList& nl, const LevelConstants& c,
               const std::vector<double>& pair_w, const std::vector<std::int32_t>& fluid);
  /// The gradient at i with the scene's reference pressure.
  Vec3 at(const Particles& parts, const NeighborList& nl, const LevelConstants& c, const double* w,
          std::size_t i) const;
  /// The gradient at i with a given value in the p_ref slot (a truncated boundary's p_cell).
  Vec3 withReference(const Particles& parts, const NeighborList& nl, const LevelConstants& c, const double* w,
                     std::size_t i, double p_ref) const;
  bool corrected() const { return correction_; }
  /// Particles whose C_i was usable at the last prepare() (for diagnostics and tests).
  long correctedCount() const { return corrected_count_; }

 private:
  /// p_j as the gradient at i sees it.
  double value(const Particles& parts, std::size_t i, std::size_t j) const {
    if (solids_ == SolidNeighbours::Value || parts.kind[j] == Kind::Fluid) return parts.p[j];
    const double mirror = parts.p[i] + rho_g_.dot(parts.pos[j] - parts.pos[i]);
    return solids_ == SolidNeighbours::Mirror ? mirror : std::max(mirror, parts.p[j]);
  }
  /// The virtual atmosphere neighbour of i (offset, weight); weight 0 when i's neighbourhood is
  /// full or space potential is off.
  std::pair<Vec3, double> atmosphere(const Particles& parts, const NeighborList& nl, const LevelConstants& c,
                                     const double* w, std::size_t i) const;
  Reference ref_;
  bool correction_;
  SolidNeighbours solids_;
  bool spp_;
  Vec3 rho_g_;
  double threshold_;
  double ramp_;
  double floor_;
  bool fallback_floor_;
  std::vector<Mat3> m_;
  std::vector<std::uint8_t> corrected_;  ///< 1 where m_ is C_i
  long corrected_count_ = 0;
};

}  // namespace overmps
