#include "pressure/MixedSourcePpe.hpp"

#include <chrono>

namespace overmps {
namespace {
double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

void MixedSourcePpe::assemble(const PpeProblem& pb) {
  const auto& parts = pb.parts;
  const std::size_t n = parts.size();
  row_of_.assign(n, -1);
  row_particle_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (pb.unknown[i]) {
      row_of_[i] = std::int32_t(row_particle_.size());
      row_particle_.push_back(std::int32_t(i));
    }
  const int m = int(row_particle_.size());
  const double lapCoef = 2.0 * LevelConstants::d / (pb.c.lambda * pb.c.n0_lap);
  const double rho = pb.density, dt = pb.dt;
  const double diagCompress = rho * kappa_ / (dt * dt);

  // Straight into compressed rows (no triplets): count each row, then fill it in parallel.
  outer_.resize(m + 1);
  outer_[0] = 0;
#pragma omp parallel for schedule(static)
  for (int r = 0; r < m; ++r) {
    int k = 1;
    for (auto j : pb.nl.of(row_particle_[r])) k += row_of_[j] >= 0;
    outer_[r + 1] = k;
  }
  for (int r = 0; r < m; ++r) outer_[r + 1] += outer_[r];
  inner_.resize(outer_[m]);
  value_.resize(outer_[m]);
  int* inner = inner_.data();
  double* val = value_.data();
  b_.resize(m);
  diag_.resize(m);
#pragma omp parallel for schedule(static)
  for (int r = 0; r < m; ++r) {
    const std::size_t i = std::size_t(row_particle_[r]);
    const auto& xi = parts.pos[i];
    int w = outer_[r];
    const int diagAt = w++;
    double diag = diagCompress;
    for (auto j : pb.nl.of(i)) {
      const bool inSystem = row_of_[j] >= 0;
      if (!inSystem && !parts.surface[j]) continue;  // dummy or dry wall: no contribution
      const double wij = lapCoef * pb.c.w_lap((parts.pos[j] - xi).norm());
      diag += wij;
      if (inSystem) {
        inner[w] = row_of_[j];
        val[w++] = -wij;
      }
    }
    double rhs = -(1.0 - gamma_) * rho / dt * pb.divergence[i] +
                 gamma_ * rho / (dt * dt) * (parts.n[i] - pb.c.n0) / pb.c.n0;
    if (pb.virtual_weight) {
      const double vw = lapCoef * (*pb.virtual_weight)[i];
      diag += vw;
      rhs += vw * (*pb.virtual_pressure)[i];
    }
    inner[diagAt] = r;
    val[diagAt] = diag;
    diag_[r] = diag;
    b_[r] = rhs;
  }
}

PpeStats MixedSourcePpe::solve(const PpeProblem& pb, std::vector<double>& p) {
  PpeStats st;
  auto t0 = std::chrono::steady_clock::now();
  assemble(pb);
  st.assembly_s = seconds(t0);
  st.rows = int(row_particle_.size());
  if (st.rows == 0) return st;
  t0 = std::chrono::steady_clock::now();
  x_.resize(st.rows);
  for (int r = 0; r < st.rows; ++r) x_[r] = p[row_particle_[r]];
  const CsrView a{st.rows, outer_.data(), inner_.data(), value_.data(), diag_.data()};
  const auto res = cg_.solve(a, b_.data(), x_.data(), tol_, max_iter_);
  st.iterations = res.iterations;
  st.residual = res.error;
  st.converged = res.converged;
  for (int r = 0; r < st.rows; ++r) p[row_particle_[r]] = x_[r];
  st.solve_s = seconds(t0);
  return st;
}

}  // namespace overmps
