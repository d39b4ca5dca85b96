#include "pressure/CoarseCorrection.hpp"

#include <omp.h>

#include <algorithm>

namespace overmps {

void CoarseCorrection::setup(const CsrView& a, const std::vector<int>& start) {
  start_ = start;
  const int m = size();
  of_row_.resize(a.rows);
#pragma omp parallel for schedule(static)
  for (int c = 0; c < m; ++c)
    for (int i = start_[c]; i < start_[c + 1]; ++i) of_row_[i] = c;

  // Row I of A_c: accumulate a_ij into J = aggregate(j) through a dense scratch row, per thread
  // over a contiguous range of I, then the thread buffers are concatenated in order.
  const int threads = omp_get_max_threads();
  std::vector<std::vector<int>> cols(threads);
  std::vector<std::vector<double>> vals(threads);
  std::vector<int> rowCount(m + 1, 0);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int lo = int(long(m) * t / nt), hi = int(long(m) * (t + 1) / nt);
    std::vector<double> acc(m, 0.0);
    std::vector<char> seen(m, 0);
    std::vector<int> touched;
    auto& oc = cols[t];
    auto& ov = vals[t];
    oc.clear();
    ov.clear();
    for (int I = lo; I < hi; ++I) {
      touched.clear();
      // Upper storage: an entry inside the aggregate stands for a_ij and a_ji; one to a later
      // aggregate J > I gives the upper entry of A_c (which is stored upper too).
      for (int i = start_[I]; i < start_[I + 1]; ++i)
        for (int k = a.start[i]; k < a.start[i + 1]; ++k) {
          const int j = a.column[k];
          const int J = of_row_[j];
          if (!seen[J]) {
            seen[J] = 1;
            touched.push_back(J);
          }
          acc[J] += a.upper && J == I && j != i ? 2 * a.value[k] : a.value[k];
        }
      std::sort(touched.begin(), touched.end());
      for (int J : touched) {
        oc.push_back(J);
        ov.push_back(acc[J]);
        acc[J] = 0.0;
        seen[J] = 0;
      }
      rowCount[I + 1] = int(touched.size());
    }
  }
  outer_.resize(m + 1);
  outer_[0] = 0;
  for (int I = 0; I < m; ++I) outer_[I + 1] = outer_[I] + rowCount[I + 1];
  inner_.resize(outer_[m]);
  value_.resize(outer_[m]);
  for (int t = 0, w = 0; t < threads; ++t) {
    std::copy(cols[t].begin(), cols[t].end(), inner_.begin() + w);
    std::copy(vals[t].begin(), vals[t].end(), value_.begin() + w);
    w += int(cols[t].size());
  }
  // Symmetric: the compressed rows are also its compressed columns; the factorization reads
  // the lower triangle of those columns, which upper rows provide.
  const Eigen::Map<const Eigen::SparseMatrix<double>> ac(m, m, outer_[m], outer_.data(), inner_.data(), value_.data());
  ldlt_.compute(ac);
  rc_.resize(m);
  ec_.resize(m);
}

void CoarseCorrection::restrictResidual(const double* r) {
  const int m = size();
#pragma omp for schedule(static)
  for (int c = 0; c < m; ++c) {
    double s = 0;
    for (int i = start_[c]; i < start_[c + 1]; ++i) s += r[i];
    rc_[c] = s;
  }
}

void CoarseCorrection::solveCoarse() { ec_ = ldlt_.solve(rc_); }

}  // namespace overmps
