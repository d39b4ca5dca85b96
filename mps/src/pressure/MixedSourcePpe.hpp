#pragma once
#include <Eigen/SparseCore>

#include "pressure/JacobiCg.hpp"
#include "pressure/PressureSolver.hpp"

namespace overmps {

/// The mixed-source PPE of the paper, eq. (9) (Tanaka & Masunaga 2010, Lee et al. 2011), with
/// the Laplacian (7) and a quasi-compressibility term (Ikeda et al. 2001):
///   2d/(lambda n0) sum_j (p_j - p_i) W_ij - rho kappa / dt^2 p_i
///       = (1 - gamma) rho/dt <div u*>_i - gamma rho/dt^2 (n*_i - n0)/n0.
/// Free-surface neighbours enter with p_j = 0; dummy and dry wall neighbours do not enter.
/// Solved as the symmetric positive definite system -A p = -b by conjugate gradients with a
/// Jacobi preconditioner (JacobiCg), warm-started from the previous pressures.
class MixedSourcePpe : public PressureSolver {
 public:
  MixedSourcePpe(double gamma, double compressibility, double tolerance, int max_iterations)
      : gamma_(gamma), kappa_(compressibility), tol_(tolerance), max_iter_(max_iterations) {}
  PpeStats solve(const PpeProblem& problem, std::vector<double>& p) override;

  /// The assembled matrix and right-hand side of the last solve (for tests and benchmarks).
  Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor, int>> matrix() const {
    const int m = int(row_particle_.size());
    return {m, m, int(value_.size()), outer_.data(), inner_.data(), value_.data()};
  }
  Eigen::Map<const Eigen::VectorXd> rhs() const { return {b_.data(), Eigen::Index(b_.size())}; }
  const std::vector<std::int32_t>& rowParticle() const { return row_particle_; }

  /// Fills matrix(), rhs() and rowParticle() for the problem.
  void assemble(const PpeProblem& problem);

 private:
  double gamma_, kappa_, tol_;
  int max_iter_;
  // The matrix in compressed rows, diagonal first in each row; kept from step to step, so no
  // allocation once the sizes have settled.
  std::vector<int> outer_, inner_;
  std::vector<double> value_, b_, diag_, x_;
  JacobiCg cg_;
  std::vector<std::int32_t> row_particle_;
  std::vector<std::int32_t> row_of_;
};

}  // namespace overmps
