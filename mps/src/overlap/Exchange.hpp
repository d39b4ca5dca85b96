#pragma once
#include <vector>

#include "level/Level.hpp"
#include "overlap/ImaginaryCells.hpp"
#include "scene/Scene.hpp"

namespace overmps {

class CheckpointWriter;
class CheckpointReader;

/// Particles of each level that crossed one side of the region, in and out.
struct FaceFlux {
  double coarse_in = 0, coarse_out = 0;  ///< coarse fluid particles (parts of them: overlap.crossing cube)
  long fine_in = 0, fine_out = 0;        ///< fine fluid particles born, removed
};

/// Births and removals of fine fluid particles at the region's faces (section 3.1-3.2), and
/// the books of what crossed each side of the region on either level.
///
/// Sides: the truncated faces (ImaginaryCells::faces()), then one for the tank walls. The
/// water is counted by ImaginaryCells::inside() (the region, its sides on the tank walls left
/// open). A coarse fluid particle crossed face F in a coarse step when it is inside at the end
/// of the step and was not at x - dt u, beyond F (or the other way round); x - dt u is where it
/// stood before the step (every phase of the step moves a particle by dt times its change of
/// velocity). A fine particle is born at, or removed through, the face of its cell.
///
/// overlap.exchange: flux (the default) keeps, per truncated face F, what the fine level owes:
///   B_F = (l_c/l_f)^3 (coarse in - coarse out) - (fine in - fine out),
/// in fine particles; a birth takes 1 from B_F, a removal adds 1. Before each fine sub-step,
/// while B_F >= 1/2, F's inflow cells with any coarse cover (chi > 0) get a particle, the cell
/// with the most coarse inflow since its last birth first (a_k += chi_k max(0, -u_k.n_F)
/// dt / l_f per sub-step, n_F the outward normal; 1 taken at a birth), then the holes of the
/// band behind them with any coarse cover, nearest to F first; a cell takes one when it holds
/// no fine fluid particle and none is within birth_clearance l_f of its centre (birth_placement:
/// clear, of the first of 27 points l_f / 4 apart over the cell, the centre first, that has
/// none within it; the birth goes there). After the
/// sub-step, the fine particles beyond a truncated face or through a wall (past the fine wall
/// layers) are removed and, while B_F <= -1/2, the fine particles in F's band nearest to F as
/// well. (overlap.exchange_cells: inflow, the method before, bore into the holes only where
/// covered, chi > chi_0, and removed only from covered inflow cells: a thin coarse layer
/// leaving through F covers neither, and its water stayed owed.) So the fine water follows the
/// coarse water that crossed each face, to within the particles owed. (exchange: cells,
/// births in every empty covered inflow cell, bore 22 % too many through the inflow face of
/// the dam break and removed the fine particles pushed into a wall: docs/validation.md,
/// "Overlapping MPS".)
/// overlap.crossing: cube books a coarse particle's water as its cube (edge l_c) crosses F
/// instead of all at once when its centre does: each coarse step adds (l_c/l_f)^3 times the
/// change of ImaginaryCells::insideFraction(x, l_c) to the books of the face that cuts the cube
/// (a particle takes l_c / |u| to cross, the time the fine level takes to let two of its sheets
/// in), and the volume drift counts the coarse water the same way.
/// overlap.exchange: cells, that method: every eligible covered inflow cell gets a particle,
/// the fine particles outside the region's box are removed.
class Exchange {
 public:
  Exchange(const Scene& scene, const ImaginaryCells& cells, const Level& coarse);
  /// The sides: faces().size() + 1 (the last: the tank walls).
  std::size_t sides() const { return owed_.size(); }
  /// After the coarse step of length dt: its crossings go on the books.
  void countCoarse(double dt);
  /// Before a fine sub-step of length dt: births. Returns how many.
  int birth(Level& fine, double dt);
  /// After it: removals. Returns how many.
  int removal(Level& fine);
  /// At the start of the run: the fine fluid outside the region goes, off the books (the
  /// fine level is made from the scene's fluid boxes).
  void trim(Level& fine);
  /// What crossed each side since the run began, and since takeInterval() was last called.
  const std::vector<FaceFlux>& total() const { return total_; }
  std::vector<FaceFlux> takeInterval();
  /// B_F of each side, in fine particles (the walls' side: its books, never acted on).
  const std::vector<double>& owed() const { return owed_; }
  /// Coarse particles that entered or left the region unseen by the crossing test (a change
  /// of the count in the region that no crossing explains): 0 when the books are whole.
  double unattributed() const { return unattributed_; }

  /// The books and the inflow accumulators.
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r);

 private:
  void book(int side, long FaceFlux::*what, double owed_change);
  void bookCoarse(int side, double parts);  // parts > 0 came in, < 0 went out
  const ImaginaryCells& cells_;
  const Level& coarse_;
  double clearance_;
  bool clear_placement_;  // overlap.birth_placement: clear
  bool flux_;
  bool band_cells_;  // overlap.exchange_cells: band
  double ratio_;     // (l_c / l_f)^3
  std::vector<double> owed_;
  std::vector<FaceFlux> total_, interval_;
  std::vector<double> inflow_;   // a_k per imaginary cell
  double coarse_in_region_ = 0;  // coarse particles in the region, by overlap.crossing
  double unattributed_ = 0;
};

}  // namespace overmps
