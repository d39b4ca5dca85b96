#pragma once
#include <Eigen/SparseCore>

#include "pressure/CoarseCorrection.hpp"
#include "pressure/JacobiCg.hpp"
#include "pressure/PressureSolver.hpp"

namespace overmps {

/// The PPE with the Laplacian (7) and a quasi-compressibility term (Ikeda et al. 2001):
///   2d/(lambda n0) sum_j (p_j - p_i) W_ij - rho kappa / dt^2 p_i = s_i,
/// s_i the source of a SourceTerm strategy (PpeProblem::source; eq. (9) by default).
/// Free-surface neighbours enter with p_j = 0, prescribed ones (PpeProblem::fixed) with their
/// given p_j; dummy and dry wall neighbours do not enter. A prescribed particle is not an
/// unknown (the caller clears its `unknown`), so it has no row and is in no aggregate.
/// Solved as the symmetric positive definite system -A p = -b by conjugate gradients
/// (JacobiCg), warm-started from the previous pressures, preconditioned by Jacobi plus a
/// coarse correction over aggregates of the unknowns (CoarseCorrection): at 0.02 m on the
/// Kleefsman scene 23 iterations instead of 100 (README, "Performance").
class LaplacianPpe : public PressureSolver {
 public:
  /// coarse_cell > 0: the aggregates are the unknowns in each cell of edge coarse_cell
  /// spacings, or of the larger edge at which full cells would number coarse_size; 0: Jacobi
  /// alone.
  LaplacianPpe(double compressibility, double tolerance, int max_iterations, double coarse_cell = 0,
               double coarse_size = 2000)
      : kappa_(compressibility),
        tol_(tolerance),
        max_iter_(max_iterations),
        coarse_cell_(coarse_cell),
        coarse_size_(coarse_size) {}
  PpeStats solve(const PpeProblem& problem, std::vector<double>& p) override;

  /// The assembled matrix, expanded from its stored upper part, and the right-hand side of the
  /// last solve (for tests and benchmarks).
  Eigen::SparseMatrix<double, Eigen::RowMajor, int> matrix() const;
  Eigen::Map<const Eigen::VectorXd> rhs() const { return {b_.data(), Eigen::Index(b_.size())}; }
  const std::vector<std::int32_t>& rowParticle() const { return row_particle_; }

  /// Fills matrix(), rhs() and rowParticle() for the problem.
  void assemble(const PpeProblem& problem);

 private:
  /// Row r <-> particle row_particle_[r]; two-level: grouped by aggregate (aggregate_start_).
  void numberRows(const PpeProblem& problem);

  double kappa_, tol_;
  int max_iter_;
  double coarse_cell_, coarse_size_;
  std::vector<int> aggregate_start_;
  std::vector<long> cell_count_, key_;
  std::vector<std::int32_t> sorted_rows_;
  CoarseCorrection coarse_;
  // The diagonal and upper part of the matrix in compressed rows, the diagonal first in each
  // row; kept from step to step, so no allocation once the sizes have settled.
  std::vector<int> outer_, inner_;
  std::vector<double> value_, b_, diag_, x_;
  JacobiCg cg_;
  std::vector<std::int32_t> row_particle_;
  std::vector<std::int32_t> row_of_;
};

}  // namespace overmps
