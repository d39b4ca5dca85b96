#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "level/Particles.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/LevelConstants.hpp"

namespace overmps {

using Mat3 = Eigen::Matrix3d;

/// The pressure gradient of the correction step (numerics.gradient), optionally with the
/// corrective matrix of Khayyer & Gotoh (2011) (numerics.gradient_correction):
///   <grad p>_i = M_i sum_j (p_j - p_ref,i) (r_j - r_i) / |r_j - r_i|^2 W(|r_j - r_i|),
///   "minimum":      p_ref,i = min(p_i, p_j over the neighbours) (Koshizuka & Oka 1996),
///   "difference":   p_ref,i = p_i, eq. (4),
///   "conservative": p_ref,i = -p_i, eq. (5),
/// M_i = d/n0 I without correction; with it M_i = C_i = [sum_j W_ij r_ij (x) r_ij / |r_ij|^2]^-1,
/// which makes "difference" exact for a linear field on any neighbourhood; where the
/// neighbourhood is too thin for C_i (its smallest eigenvalue below threshold times the full
/// lattice's n0/d: a sheet, a splash) the uncorrected M_i is kept.
class PressureGradient {
 public:
  enum class Reference { Minimum, Self, Negative };
  PressureGradient(const std::string& form, bool correction, double threshold);

  /// C_i (or the uncorrected d/n0 I) of every particle listed, from the stored pair weights.
  void prepare(const Particles& parts, const NeighborList& nl, const LevelConstants& c,
               const std::vector<double>& pair_w, const std::vector<std::int32_t>& fluid);
  /// The gradient at i with the scene's reference pressure.
  Vec3 at(const Particles& parts, const NeighborList& nl, const LevelConstants& c,
          const double* w, std::size_t i) const;
  /// The gradient at i with a given value in the p_ref slot (a truncated boundary's p_cell).
  Vec3 withReference(const Particles& parts, const NeighborList& nl, const LevelConstants& c,
                     const double* w, std::size_t i, double p_ref) const;
  bool corrected() const { return correction_; }
  /// Particles whose C_i was usable at the last prepare() (for diagnostics and tests).
  long correctedCount() const { return corrected_count_; }

 private:
  Reference ref_;
  bool correction_;
  double threshold_;
  std::vector<Mat3> m_;
  long corrected_count_ = 0;
};

}  // namespace overmps
