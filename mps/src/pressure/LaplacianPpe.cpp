#include "pressure/LaplacianPpe.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/Stopwatch.hpp"

namespace overmps {

void LaplacianPpe::numberRows(const PpeProblem& pb) {
  const auto& pos = pb.parts.pos;
  const std::size_t n = pos.size();
  row_of_.assign(n, -1);
  row_particle_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (pb.unknown[i]) row_particle_.push_back(std::int32_t(i));
  aggregate_start_.clear();
  if (coarse_cell_ > 0 && !row_particle_.empty()) {
    // Rows grouped by cells of edge H over the unknowns' bounding box (a counting sort by cell,
    // particle order within a cell): each cell's rows are one aggregate.
    // The coarse system is solved exactly (cost ~ aggregates^2): on large problems the cells
    // grow so that there are about coarse_size_ of them when full.
    const double h = pb.c.l0 * std::max(coarse_cell_, std::cbrt(double(row_particle_.size()) / coarse_size_));
    const std::size_t m = row_particle_.size();
    double lx = INFINITY, ly = INFINITY, lz = INFINITY, hx = -INFINITY, hy = -INFINITY, hz = -INFINITY;
#pragma omp parallel for schedule(static) reduction(min : lx, ly, lz) reduction(max : hx, hy, hz)
    for (std::size_t r = 0; r < m; ++r) {
      const Vec3& x = pos[row_particle_[r]];
      if (!x.allFinite()) continue;
      lx = std::min(lx, x[0]), ly = std::min(ly, x[1]), lz = std::min(lz, x[2]);
      hx = std::max(hx, x[0]), hy = std::max(hy, x[1]), hz = std::max(hz, x[2]);
    }
    const Vec3 lo(lx, ly, lz), hi(hx, hy, hz);
    std::array<long, 3> dims{1, 1, 1};
    for (int a = 0; a < 3; ++a)
      if (hi[a] >= lo[a]) dims[a] = std::min(long((hi[a] - lo[a]) / h) + 1, 1L << 20);
    const long cells = dims[0] * dims[1] * dims[2];
    key_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t r = 0; r < m; ++r) {
      const auto i = row_particle_[r];
      long k[3];
      for (int a = 0; a < 3; ++a) {
        const double v = std::floor((pos[i][a] - lo[a]) / h);
        k[a] = std::isfinite(v) ? std::clamp(long(v), 0L, dims[a] - 1) : 0;
      }
      key_[i] = (k[2] * dims[1] + k[1]) * dims[0] + k[0];
    }
    if (cells <= long(4 * m + 1024)) {
      cell_count_.assign(std::size_t(cells) + 1, 0);
      for (auto i : row_particle_) ++cell_count_[std::size_t(key_[i]) + 1];
      for (long c = 0; c < cells; ++c) cell_count_[c + 1] += cell_count_[c];
      sorted_rows_.resize(m);
      for (auto i : row_particle_) sorted_rows_[cell_count_[key_[i]]++] = i;
      row_particle_.swap(sorted_rows_);
    } else {  // a far splash stretches the box: sort by key instead
      std::stable_sort(row_particle_.begin(), row_particle_.end(),
                       [&](std::int32_t x, std::int32_t y) { return key_[x] < key_[y]; });
    }
    long last = -1;
    for (std::size_t r = 0; r < m; ++r) {
      const long k = key_[row_particle_[r]];
      if (k != last) aggregate_start_.push_back(int(r));
      last = k;
    }
    aggregate_start_.push_back(int(m));
  }
  const long rows = long(row_particle_.size());
#pragma omp parallel for schedule(static)
  for (long r = 0; r < rows; ++r) row_of_[row_particle_[r]] = std::int32_t(r);
}

void LaplacianPpe::assemble(const PpeProblem& pb) {
  const auto& parts = pb.parts;
  numberRows(pb);
  const int m = int(row_particle_.size());
  const double lapCoef = 2.0 * LevelConstants::d / (pb.c.lambda * pb.c.n0_lap);
  const double rho = pb.density, dt = pb.dt;
  const double diagCompress = rho * kappa_ / (dt * dt);

  // Straight into compressed rows (no triplets): count each row, then fill it in parallel.
  // Only the diagonal and the upper part: a_ij = a_ji, and the solve streams the matrix.
  outer_.resize(m + 1);
  outer_[0] = 0;
#pragma omp parallel for schedule(static)
  for (int r = 0; r < m; ++r) {
    int k = 1;
    for (auto j : pb.nl.of(row_particle_[r])) k += row_of_[j] > r;
    outer_[r + 1] = k;
  }
  for (int r = 0; r < m; ++r) outer_[r + 1] += outer_[r];
  inner_.resize(outer_[m]);
  value_.resize(outer_[m]);
  int* inner = inner_.data();
  double* val = value_.data();
  b_.resize(m);
  diag_.resize(m);
  const double* pw = pb.pair_weights ? pb.pair_weights->data() : nullptr;
#pragma omp parallel for schedule(static)
  for (int r = 0; r < m; ++r) {
    const std::size_t i = std::size_t(row_particle_[r]);
    const auto& xi = parts.pos[i];
    int w = outer_[r];
    const int diagAt = w++;
    double diag = diagCompress;
    double rhsFixed = 0;
    const auto nbrs = pb.nl.of(i);
    const double* stored = pw ? pw + pb.nl.start[i] : nullptr;
    for (std::size_t k = 0; k < nbrs.size(); ++k) {
      const auto j = nbrs[k];
      const bool inSystem = row_of_[j] >= 0;
      const bool prescribed = !inSystem && pb.fixed && (*pb.fixed)[j];
      const bool mirrored =
          pb.mirror_solids ? parts.kind[j] != Kind::Fluid : pb.hydrostatic_dummies && parts.kind[j] == Kind::Dummy;
      if (mirrored && !inSystem && !prescribed) {
        // Neumann wall, or a dummy under numerics.dummies_in_ppe: the neighbour mirrors p_i
        // hydrostatically, a known difference.
        const double wij = lapCoef * (stored ? stored[k] : pb.c.w_lap((parts.pos[j] - xi).norm()));
        rhsFixed += wij * rho * pb.gravity.dot(parts.pos[j] - xi);
        continue;
      }
      if (!inSystem && !prescribed && !parts.surface[j]) continue;  // dummy or dry wall
      const double wij = lapCoef * (stored ? stored[k] : pb.c.w_lap((parts.pos[j] - xi).norm()));
      diag += wij;
      if (row_of_[j] > r) {
        inner[w] = row_of_[j];
        val[w++] = -wij;
      } else if (prescribed) {
        rhsFixed += wij * parts.p[j];
      }
    }
    double rhs = rhsFixed - pb.source[i];
    if (pb.space_potential > 0) {
      const double deficit = std::max(0.0, pb.c.n0 - parts.n[i]) * (pb.c.n0_lap / pb.c.n0);
      diag += lapCoef * pb.space_potential * pb.c.spp_scale * deficit;
    }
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

Eigen::SparseMatrix<double, Eigen::RowMajor, int> LaplacianPpe::matrix() const {
  const int m = int(row_particle_.size());
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(2 * value_.size());
  for (int r = 0; r < m; ++r)
    for (int k = outer_[r]; k < outer_[r + 1]; ++k) {
      t.emplace_back(r, inner_[k], value_[k]);
      if (inner_[k] != r) t.emplace_back(inner_[k], r, value_[k]);
    }
  Eigen::SparseMatrix<double, Eigen::RowMajor, int> a(m, m);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

PpeStats LaplacianPpe::solve(const PpeProblem& pb, std::vector<double>& p) {
  PpeStats st;
  auto t0 = Clock::now();
  assemble(pb);
  st.assembly_s = since(t0);
  st.rows = int(row_particle_.size());
  if (st.rows == 0) return st;
  t0 = Clock::now();
  x_.resize(st.rows);
  for (int r = 0; r < st.rows; ++r) x_[r] = p[row_particle_[r]];
  const CsrView a{st.rows, outer_.data(), inner_.data(), value_.data(), diag_.data(), true};
  CoarseCorrection* coarse = nullptr;
  if (!aggregate_start_.empty()) {
    coarse_.setup(a, aggregate_start_);
    coarse = &coarse_;
  }
  const auto res = cg_.solve(a, b_.data(), x_.data(), tol_, max_iter_, coarse);
  st.iterations = res.iterations;
  st.residual = res.error;
  st.converged = res.converged;
  for (int r = 0; r < st.rows; ++r) p[row_particle_[r]] = x_[r];
  st.solve_s = since(t0);
  return st;
}

}  // namespace overmps
