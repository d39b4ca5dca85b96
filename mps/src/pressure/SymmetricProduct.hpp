#pragma once
#include <vector>

namespace overmps {

struct CsrView;

/// y = A v for a symmetric A of which only the diagonal and the upper part are stored (half
/// the bytes of the full matrix: the solve streams the matrix once per iteration, so this is
/// what it costs). Each upper entry a_ij acts twice: y_i += a_ij v_j and y_j += a_ij v_i. The
/// rows are cut into a fixed number of blocks; within its block a row adds into y directly,
/// beyond it into the block's overflow buffer, which is added once all blocks are done:
///   scatter(v, y)        all blocks in parallel;
///   y_i += overflow      gather(y, i0, i1), after a barrier, for any split of the rows.
/// Every sum is taken in an order fixed by the blocks, not by the threads.
class SymmetricProduct {
 public:
  /// Blocks and overflow ranges for the pattern of a (a.upper).
  void setup(const CsrView& a);
  /// Orphaned work-sharing loop: call from every thread of a parallel region.
  void scatter(const CsrView& a, const double* v, double* y);
  /// y_i += the overflow of earlier blocks into rows i0 .. i1 (after scatter and a barrier).
  void gather(double* y, int i0, int i1) const;

 private:
  static constexpr int kBlocks = 8;
  std::vector<int> lo_, hi_;               // rows of block b: lo_[b] .. hi_[b)
  std::vector<std::vector<double>> over_;  // block b's overflow: rows hi_[b] .. hi_[b] + size
};

}  // namespace overmps
