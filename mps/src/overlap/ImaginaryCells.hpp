#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "level/Level.hpp"
#include "scene/Scene.hpp"

namespace overmps {

class CheckpointWriter;
class CheckpointReader;

/// A face of the region that is not a tank wall (a truncated face, section 3): the plane
/// x[axis] = at, its outward normal along +axis (side +1) or -axis (side -1).
struct TruncatedFace {
  int axis;
  double at;
  int side;
};

/// The imaginary cells of section 3 and the coarse level sampled at them.
///
/// The cells have edge l_f and sit on the fine lattice; they line the truncated faces of the
/// region, band_layers cells deep; the outermost layer (within l_f of a face) holds the
/// inflow/outflow cells. At every cell centre the coarse level is sampled at the start and at
/// the end of a coarse step (snapshots 0 and 1): p_cell and u_cell as Shepard means over the
/// coarse kernel, and chi = V_cover / V_cell of eqs. (12)-(15). A fine sub-step at the fraction
/// theta of the coarse step reads (1 - theta) s_0 + theta s_1.
class ImaginaryCells {
 public:
  ImaginaryCells(const Scene& scene, const Level& coarse);

  const Box& region() const { return region_; }
  double spacing() const { return l_f_; }
  const std::vector<TruncatedFace>& faces() const { return faces_; }
  std::size_t size() const { return centre_.size(); }
  std::size_t inflowCells() const;
  const Vec3& centre(std::size_t k) const { return centre_[k]; }
  /// An inflow/outflow cell: within l_f of a truncated face.
  bool outer(std::size_t k) const { return outer_[k] != 0; }
  /// The truncated face nearest to cell k (an index into faces()).
  int face(std::size_t k) const { return face_[k]; }
  /// Imaginary cell holding x, or -1.
  std::int64_t cellOf(const Vec3& x) const;
  /// x lies within the band's depth of a truncated face (it may be outside the region).
  bool nearTruncatedFace(const Vec3& x) const;
  /// x lies on the region's side of every truncated face: the region with its sides on the
  /// tank's walls left open, so that a particle pushed into a wall there is still the region's
  /// water (as it is in a uniform run). The books of the water (Exchange, the volume drift)
  /// count by this, or by insideFraction() (overlap.crossing).
  bool inside(const Vec3& x) const;
  /// x lies beyond the fine level's wall layers (wall_layers l_f out of the tank): a fine
  /// particle there went through a wall.
  bool pastWalls(const Vec3& x) const { return !shell_.contains(x); }
  /// The truncated face x lies furthest beyond (an index into faces()), or faces().size()
  /// when x is inside() (beyond a tank wall, if anywhere).
  int sideBeyond(const Vec3& x) const;

  /// Samples the coarse level at every cell into snapshot s (0: start of the coarse step,
  /// 1: its end): the kernel means of the pressure (moved hydrostatically to the centre) and of
  /// the fluid velocity, and the covered fraction chi, eqs. (12)-(15): the sum over coarse
  /// fluid particles of the overlap of their cubes (edge l_c) with the cell (edge l_f), over the
  /// cell volume. One search per cell gives both.
  void sampleCoarse(int s);
  /// The end-of-step snapshot becomes the start of the next step's.
  void keepStart() {
    p_[0] = p_[1];
    chi_[0] = chi_[1];
    u_[0] = u_[1];
  }
  /// Fraction of the coarse step at which the fine level now stands (linear in time).
  void setTheta(double theta) { theta_ = theta; }

  double chi(std::size_t k) const { return interp(chi_, k); }
  double pCell(std::size_t k) const { return interp(p_, k); }
  Vec3 uCell(std::size_t k) const { return (1 - theta_) * u_[0][k] + theta_ * u_[1][k]; }
  /// Covered by coarse fluid: chi > chi_0.
  bool covered(std::size_t k) const { return chi(k) > chi0_; }

  /// Coarse pressure at x (Shepard mean of coarse fluid and wall particles within re).
  double coarsePressureAt(const Vec3& x) const;
  /// Hydrostatic change of pressure from a wet sample to a point offset d from it, rho g.d,
  /// so that a Shepard mean over a kernel does not read the pressure at the samples'
  /// centroid (near the floor that is higher up, a few hundred Pa too low).
  double hydrostatic(double p_sample, const Vec3& d) const {
    return hydrostatic_sampling_ && p_sample > 0 ? rho_g_.dot(d) : 0.0;
  }
  /// The part of the cube of edge `edge` centred at x on the region's side of every
  /// truncated face, prod_F clamp(1/2 - s_F (x_F - a_F) / edge, 0, 1); *face (if given): the
  /// face that cuts it most, faces().size() when the cube is wholly inside.
  double insideFraction(const Vec3& x, double edge, int* face = nullptr) const;
  /// Coarse water in the region, in coarse particles: by overlap.crossing, those inside()
  /// (centre) or the sum of their insideFraction(x, l_c) (cube).
  double coarseInRegion() const;
  /// coarseInRegion() times l_c^3.
  double coarseVolumeInRegion() const;
  bool cubeCrossing() const { return cube_crossing_; }

  /// The samples (both snapshots) and the time fraction; the cells follow from the scene.
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r);

 private:
  double interp(const std::array<std::vector<double>, 2>& v, std::size_t k) const {
    return (1 - theta_) * v[0][k] + theta_ * v[1][k];
  }
  const Level& coarse_;
  Box region_, shell_;
  double l_f_, chi0_, depth_;
  std::vector<TruncatedFace> faces_;
  Vec3 origin_;                      // the fine lattice's cell origin (tank min)
  std::array<long, 3> lo_{}, hi_{};  // integer cell range of the region
  std::vector<std::int32_t> index_;  // dense over the region's cells: index into centre_ or -1
  std::vector<Vec3> centre_;
  std::vector<std::uint8_t> outer_;
  std::vector<std::int8_t> face_;
  std::array<std::vector<double>, 2> p_, chi_;
  std::array<std::vector<Vec3>, 2> u_;
  double theta_ = 1.0;
  Vec3 rho_g_;
  bool hydrostatic_sampling_;
  bool cube_crossing_;
};

}  // namespace overmps
