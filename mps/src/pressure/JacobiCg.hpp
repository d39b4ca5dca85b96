#pragma once
#include <cstdint>
#include <vector>

#include "pressure/SymmetricProduct.hpp"

namespace overmps {

class CoarseCorrection;

/// A symmetric positive definite matrix in compressed rows (a view; the caller owns the arrays).
struct CsrView {
  int rows = 0;
  const int* start = nullptr;  ///< row r holds entries start[r] .. start[r+1)
  const int* column = nullptr;
  const double* value = nullptr;
  const double* diagonal = nullptr;  ///< a_rr, for the preconditioner
  /// Only the diagonal (first in each row) and the entries right of it are stored; the rest
  /// is their mirror image (SymmetricProduct).
  bool upper = false;
};

/// Conjugate gradients with the Jacobi preconditioner M = diag(A), for A x = b:
///   r0 = b - A x0, z = M^-1 r, p0 = z0;  alpha = r.z / p.Ap,  x += alpha p,  r -= alpha Ap,
///   stop when |r|^2 < tol^2 |b|^2;  beta = r'.z' / r.z,  p = z' + beta p.
/// The same recurrence, stopping rule and iteration count as Eigen's ConjugateGradient, but
/// OpenMP-parallel throughout (Eigen runs the vector updates and dot products on one thread),
/// with the updates fused into two passes per iteration. Every dot product is summed over
/// fixed blocks of rows in a fixed order, so the result does not depend on the thread count.
class JacobiCg {
 public:
  struct Result {
    int iterations = 0;
    double error = 0;  ///< |b - A x| / |b|
    bool converged = true;
  };
  /// x holds the start on entry and the solution on return. With `coarse` (set up for a) the
  /// preconditioner is two-level, M^-1 = D^-1 + P A_c^-1 P^T (CoarseCorrection).
  Result solve(const CsrView& a, const double* b, double* x, double tolerance, int max_iterations,
               CoarseCorrection* coarse = nullptr);

 private:
  SymmetricProduct product_;
  std::vector<double> r_, p_, q_, z_, inv_;
  std::vector<double> part_a_, part_b_, part_c_;
};

}  // namespace overmps
