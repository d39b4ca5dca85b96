#include "pressure/JacobiCg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pressure/CoarseCorrection.hpp"

namespace overmps {
namespace {
/// Rows per block of a dot product: the blocks, not the threads, fix the order of the sum.
constexpr int kBlock = 2048;

double total(const std::vector<double>& part) {
  double s = 0;
  for (double v : part) s += v;
  return s;
}
}  // namespace

JacobiCg::Result JacobiCg::solve(const CsrView& a, const double* b, double* x, double tolerance, int max_iterations,
                                 CoarseCorrection* coarse) {
  Result res;
  const int n = a.rows;
  if (n == 0) return res;
  r_.resize(n);
  p_.resize(n);
  q_.resize(n);
  inv_.resize(n);
  if (coarse) z_.resize(n);
  const int blocks = (n + kBlock - 1) / kBlock;
  part_a_.assign(blocks, 0.0);
  part_b_.assign(blocks, 0.0);
  part_c_.assign(blocks, 0.0);
  double* r = r_.data();
  double* p = p_.data();
  double* q = q_.data();
  double* z = coarse ? z_.data() : nullptr;
  double* inv = inv_.data();
  auto row = [&](int i, const double* v) {
    double s = 0;
    for (int k = a.start[i]; k < a.start[i + 1]; ++k) s += a.value[k] * v[a.column[k]];
    return s;
  };
  auto end = [n](int c) { return std::min(n, (c + 1) * kBlock); };
  // z = D^-1 r + P A_c^-1 P^T r and the block sums of r.z (inside a parallel region).
  auto twoLevel = [&] {
    coarse->restrictResidual(r);
#pragma omp single
    coarse->solveCoarse();
#pragma omp for schedule(static)
    for (int c = 0; c < blocks; ++c) {
      double s = 0;
      for (int i = c * kBlock; i < end(c); ++i) {
        z[i] = inv[i] * r[i] + coarse->correction(i);
        s += r[i] * z[i];
      }
      part_c_[c] = s;
    }
  };

  // Upper storage: y = A v in two passes, the scatter over all rows, then per block the
  // overflow from earlier blocks (inside the block loops below).
  if (a.upper) product_.setup(a);
  auto rowOf = [&](int i, const double* v) { return a.upper ? q[i] : row(i, v); };

  // r = b - A x, z = M^-1 r, p = z; |b|^2, |r|^2, r.z.
#pragma omp parallel
  {
    if (a.upper) product_.scatter(a, x, q);
#pragma omp for schedule(static)
    for (int c = 0; c < blocks; ++c) {
      double sb = 0, sr = 0, sz = 0;
      if (a.upper) product_.gather(q, c * kBlock, end(c));
      for (int i = c * kBlock; i < end(c); ++i) {
        inv[i] = a.diagonal[i] != 0 ? 1.0 / a.diagonal[i] : 1.0;
        r[i] = b[i] - rowOf(i, x);
        p[i] = inv[i] * r[i];
        sb += b[i] * b[i];
        sr += r[i] * r[i];
        sz += r[i] * p[i];
      }
      part_a_[c] = sb;
      part_b_[c] = sr;
      part_c_[c] = sz;
    }
    if (coarse) {
      twoLevel();
#pragma omp for schedule(static)
      for (int i = 0; i < n; ++i) p[i] = z[i];
    }
  }
  const double bb = total(part_a_);
  if (bb == 0) {
    std::fill(x, x + n, 0.0);
    return res;
  }
  const double threshold = std::max(tolerance * tolerance * bb, std::numeric_limits<double>::min());
  double rr = total(part_b_);
  double rz = total(part_c_);
  int it = 0;
  if (rr >= threshold) {
#pragma omp parallel firstprivate(rz)
    {
      // Every thread computes the scalars itself from the same block sums: no extra barrier.
      while (it < max_iterations) {
        if (a.upper) product_.scatter(a, p, q);
#pragma omp for schedule(static)
        for (int c = 0; c < blocks; ++c) {
          double s = 0;
          if (a.upper) product_.gather(q, c * kBlock, end(c));
          for (int i = c * kBlock; i < end(c); ++i) {
            q[i] = rowOf(i, p);
            s += p[i] * q[i];
          }
          part_a_[c] = s;
        }
        const double alpha = rz / total(part_a_);
#pragma omp for schedule(static)
        for (int c = 0; c < blocks; ++c) {
          double sr = 0, sz = 0;
          for (int i = c * kBlock; i < end(c); ++i) {
            x[i] += alpha * p[i];
            r[i] -= alpha * q[i];
            sr += r[i] * r[i];
            sz += r[i] * (inv[i] * r[i]);
          }
          part_b_[c] = sr;
          if (!coarse) part_c_[c] = sz;
        }
        const double rrNew = total(part_b_);
        if (rrNew < threshold) {
#pragma omp single nowait
          rr = rrNew;
          break;
        }
        if (coarse) twoLevel();
        const double rzNew = total(part_c_);
        const double beta = rzNew / rz;
        rz = rzNew;
        if (coarse) {
#pragma omp for schedule(static)
          for (int i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
        } else {
#pragma omp for schedule(static)
          for (int i = 0; i < n; ++i) p[i] = inv[i] * r[i] + beta * p[i];
        }
#pragma omp single
        {
          rr = rrNew;
          ++it;
        }
      }
    }
  }
  res.iterations = it;
  res.error = std::sqrt(rr / bb);
  res.converged = res.error <= tolerance;
  return res;
}

}  // namespace overmps
