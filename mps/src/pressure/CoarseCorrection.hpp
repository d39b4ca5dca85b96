#pragma once
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

#include "pressure/JacobiCg.hpp"

namespace overmps {

/// The coarse half of a two-level preconditioner: rows are grouped into aggregates (contiguous
/// runs of rows, aggregate I holding rows start[I] .. start[I+1)), P is the piecewise-constant
/// prolongation (P_iI = 1 when row i lies in I), and
///   A_c = P^T A P          (A_c,IJ = sum over i in I, j in J of a_ij),
///   z  += P A_c^-1 P^T r   (the error of the aggregate means, solved exactly by LDL^T).
/// Added to the Jacobi step z = D^-1 r this removes the smooth part of the error that Jacobi-CG
/// needs hundreds of iterations for. A_c is symmetric positive definite when A is, as P has
/// full column rank.
class CoarseCorrection {
 public:
  /// Builds A_c from A (full or upper storage) and factors it; start has size aggregates + 1.
  void setup(const CsrView& a, const std::vector<int>& start);
  /// The three parts of z += P A_c^-1 P^T r, for a caller inside an OpenMP parallel region
  /// (the loops are orphaned work-sharing loops; outside a region they run on one thread):
  /// r_c = P^T r (all threads), e_c = A_c^-1 r_c (one thread: `#pragma omp single`), then
  /// correction(i) = e_c of row i's aggregate.
  void restrictResidual(const double* r);
  void solveCoarse();
  double correction(int row) const { return ec_[of_row_[row]]; }
  int size() const { return int(start_.size()) - 1; }
  long nonZeros() const { return long(value_.size()); }

 private:
  std::vector<int> start_, of_row_;  // aggregate of each row
  std::vector<int> outer_, inner_;   // A_c in compressed rows (= columns: symmetric)
  std::vector<double> value_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  Eigen::VectorXd rc_, ec_;
};

}  // namespace overmps
