#include "pressure/SymmetricProduct.hpp"

#include <algorithm>

#include "pressure/JacobiCg.hpp"

namespace overmps {

void SymmetricProduct::setup(const CsrView& a) {
  const int n = a.rows;
  const int blocks = std::max(1, std::min(kBlocks, n));
  lo_.resize(blocks);
  hi_.resize(blocks);
  over_.resize(blocks);
#pragma omp parallel for schedule(static)
  for (int b = 0; b < blocks; ++b) {
    lo_[b] = int(long(n) * b / blocks);
    hi_[b] = int(long(n) * (b + 1) / blocks);
    int top = hi_[b];
    for (int k = a.start[lo_[b]]; k < a.start[hi_[b]]; ++k) top = std::max(top, a.column[k] + 1);
    over_[b].resize(std::size_t(top - hi_[b]));
  }
}

void SymmetricProduct::scatter(const CsrView& a, const double* v, double* y) {
  const int blocks = int(lo_.size());
#pragma omp for schedule(static)
  for (int b = 0; b < blocks; ++b) {
    const int lo = lo_[b], hi = hi_[b];
    double* over = over_[b].data() - hi;  // over[j] for j >= hi
    std::fill(y + lo, y + hi, 0.0);
    std::fill(over_[b].begin(), over_[b].end(), 0.0);
    for (int i = lo; i < hi; ++i) {
      const double vi = v[i];
      int k = a.start[i];
      double s = a.value[k] * vi;  // the diagonal comes first in every row
      for (++k; k < a.start[i + 1]; ++k) {
        const int j = a.column[k];
        const double aij = a.value[k];
        s += aij * v[j];
        if (j < hi)
          y[j] += aij * vi;
        else
          over[j] += aij * vi;
      }
      y[i] += s;
    }
  }
}

void SymmetricProduct::gather(double* y, int i0, int i1) const {
  for (std::size_t b = 0; b < lo_.size(); ++b) {
    const int from = std::max(i0, hi_[b]);
    const int to = std::min(i1, hi_[b] + int(over_[b].size()));
    const double* over = over_[b].data() - hi_[b];
    for (int i = from; i < to; ++i) y[i] += over[i];
  }
}

}  // namespace overmps
