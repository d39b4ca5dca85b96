// The PPE matrix: symmetric, diagonally dominant; its solve recovers a known pressure; the CG
// behind it matches Eigen's and gives the same bits on any thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <cmath>
#include <random>

#include "neighbors/CellList.hpp"
#include "operators/Operators.hpp"
#include "pressure/CoarseCorrection.hpp"
#include "pressure/JacobiCg.hpp"
#include "pressure/LaplacianPpe.hpp"
#include "pressure/SymmetricProduct.hpp"

using namespace overmps;

namespace {
struct Block {
  Particles parts;
  NeighborList nl;
  LevelConstants c = LevelConstants::make(0.05, 2.1, 2.1);
  std::vector<std::uint8_t> unknown;
  Block() {
    const int m = 8;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        for (int k = 0; k < m; ++k) parts.add(Vec3(i, j, k) * 0.05, Kind::Fluid);
    CellList cl(Box{Vec3::Constant(-0.2), Vec3::Constant(0.6)}, 2.1 * 0.05);
    cl.bin(parts.pos);
    std::vector<std::uint8_t> all(parts.size(), 1);
    cl.build(parts.pos, all, nl);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      parts.n[i] = ops::numberDensity(parts.pos, nl, c.w_n, i);
      const auto& x = parts.pos[i];
      // the outer layer is the free surface (p = 0)
      parts.surface[i] = (x.array() < 0.01).any() || (x.array() > 0.34).any();
      unknown.push_back(!parts.surface[i]);
    }
  }
};
}  // namespace

/// The mixed source (9) of the block for a given divergence: (1 - gamma) rho/dt div
/// - gamma rho/dt^2 (n - n0)/n0.
std::vector<double> mixedSource(const Block& b, const std::vector<double>& div, double gamma, double dt, double rho) {
  std::vector<double> s(b.parts.size(), 0.0);
  for (std::size_t i = 0; i < s.size(); ++i)
    s[i] = (1 - gamma) * rho / dt * div[i] - gamma * rho / (dt * dt) * (b.parts.n[i] - b.c.n0) / b.c.n0;
  return s;
}

/// Parameter: the coarse cell of the preconditioner in spacings (0: Jacobi alone).
class PpePreconditioner : public ::testing::TestWithParam<double> {};

TEST(LaplacianPpe, MatrixIsSymmetricAndDiagonallyDominant) {
  Block b;
  const auto src = mixedSource(b, std::vector<double>(b.parts.size(), 0.0), 0.01, 1e-3, 1000.0);
  PpeProblem pb{b.parts, b.nl, b.c, 1e-3, 1000.0, b.unknown, src};
  LaplacianPpe ppe(0.0, 1e-10, 1000);
  ppe.assemble(pb);
  const Eigen::SparseMatrix<double> a = ppe.matrix();
  EXPECT_EQ(a.rows(), 6 * 6 * 6);
  EXPECT_LT((a - Eigen::SparseMatrix<double>(a.transpose())).norm(), 1e-9 * a.norm());
  for (int r = 0; r < a.rows(); ++r) {
    double off = 0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, r); it; ++it)
      if (it.index() != r) off += std::abs(it.value());
    EXPECT_GE(a.coeff(r, r), off * (1 - 1e-12));
  }
  // At rest the right-hand side is the number-density term alone: zero where the
  // neighbourhood is full (two layers in from the outside), negative where it is cut (n < n0).
  int core = 0;
  for (int r = 0; r < a.rows(); ++r) {
    const auto& x = b.parts.pos[ppe.rowParticle()[r]];
    const bool full = (x.array() > 0.09).all() && (x.array() < 0.26).all();
    if (full) {
      EXPECT_NEAR(ppe.rhs()[r], 0.0, 1e-6);
      ++core;
    } else {
      EXPECT_LT(ppe.rhs()[r], 0.0);
    }
  }
  EXPECT_EQ(core, 4 * 4 * 4);
}

// The stored half of the matrix, mirrored, against a dense assembly of (9) from the pairs.
TEST_P(PpePreconditioner, MatrixEqualsTheLaplacianOfThePairs) {
  Block b;
  const double rho = 1000, dt = 1e-3, kappa = 4.5e-10;
  const auto src = mixedSource(b, std::vector<double>(b.parts.size(), 0.0), 0.01, dt, rho);
  PpeProblem pb{b.parts, b.nl, b.c, dt, rho, b.unknown, src};
  LaplacianPpe ppe(kappa, 1e-10, 1000, GetParam());
  ppe.assemble(pb);
  const Eigen::MatrixXd a = Eigen::MatrixXd(ppe.matrix());
  const auto& rows = ppe.rowParticle();
  const int m = int(rows.size());
  std::vector<int> rowOf(b.parts.size(), -1);
  for (int r = 0; r < m; ++r) rowOf[rows[r]] = r;
  const double lap = 2.0 * LevelConstants::d / (b.c.lambda * b.c.n0_lap);
  Eigen::MatrixXd expect = Eigen::MatrixXd::Zero(m, m);
  for (int r = 0; r < m; ++r) {
    const std::size_t i = std::size_t(rows[r]);
    expect(r, r) = rho * kappa / (dt * dt);
    for (std::size_t j = 0; j < b.parts.size(); ++j) {
      const double d = (b.parts.pos[j] - b.parts.pos[i]).norm();
      if (j == i || d >= b.c.w_lap.re) continue;
      const double w = lap * b.c.w_lap(d);
      if (rowOf[j] >= 0) expect(r, rowOf[j]) = -w;
      if (rowOf[j] >= 0 || b.parts.surface[j]) expect(r, r) += w;
    }
  }
  EXPECT_LT((a - expect).cwiseAbs().maxCoeff(), 1e-12 * expect.cwiseAbs().maxCoeff());
  EXPECT_GT((expect.array() != 0).count(), 20 * m);  // a real neighbourhood per row
}

TEST_P(PpePreconditioner, SolvesForThePressureOfAKnownSource) {
  // Manufactured solution: choose p*, set the divergence so that (9) holds with gamma = 0
  // (s = rho/dt div), solve and compare; with Jacobi alone and with the coarse correction.
  Block b;
  const double rho = 1000, dt = 1e-3;
  std::vector<double> pstar(b.parts.size(), 0.0);
  for (std::size_t i = 0; i < b.parts.size(); ++i)
    if (b.unknown[i]) pstar[i] = 100.0 * (1.0 + b.parts.pos[i].x() + 2 * b.parts.pos[i].z());
  LaplacianPpe probe(0.0, 1e-12, 5000, GetParam());
  std::vector<double> zero(b.parts.size(), 0.0);
  PpeProblem pb0{b.parts, b.nl, b.c, dt, rho, b.unknown, zero};
  probe.assemble(pb0);
  Eigen::VectorXd x(probe.rowParticle().size());
  for (std::size_t r = 0; r < probe.rowParticle().size(); ++r) x[r] = pstar[probe.rowParticle()[r]];
  const Eigen::VectorXd ax = probe.matrix() * x;  // = -rho/dt div  =>  div = -dt/rho (A p*)
  std::vector<double> div(b.parts.size(), 0.0);
  for (std::size_t r = 0; r < probe.rowParticle().size(); ++r) div[probe.rowParticle()[r]] = -dt / rho * ax[r];
  const auto src = mixedSource(b, div, 0.0, dt, rho);
  PpeProblem pb{b.parts, b.nl, b.c, dt, rho, b.unknown, src};
  std::vector<double> p(b.parts.size(), 0.0);
  const auto st = probe.solve(pb, p);
  EXPECT_TRUE(st.converged);
  EXPECT_GT(st.iterations, 1);
  for (std::size_t i = 0; i < b.parts.size(); ++i) EXPECT_NEAR(p[i], pstar[i], 1e-6 * 300) << i;
  // Warm start from the answer: nothing left to do.
  const auto st2 = probe.solve(pb, p);
  EXPECT_LE(st2.iterations, 1);
}

// Coarse cells of 0 (Jacobi alone) and of 2 spacings (aggregates of 8 in the 6^3 unknowns).
INSTANTIATE_TEST_SUITE_P(CoarseCell, PpePreconditioner, ::testing::Values(0.0, 2.0));

namespace {
/// A 7-point Laplacian on an m^3 grid with a small shift: symmetric positive definite, ill
/// conditioned enough to need tens of iterations. Node (i, j, k) is row id(i, j, k).
template <class Id>
Eigen::SparseMatrix<double, Eigen::RowMajor, int> gridLaplacian(int m, Id id) {
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        t.emplace_back(id(i, j, k), id(i, j, k), 6.01);
        if (i > 0) t.emplace_back(id(i, j, k), id(i - 1, j, k), -1.0);
        if (i < m - 1) t.emplace_back(id(i, j, k), id(i + 1, j, k), -1.0);
        if (j > 0) t.emplace_back(id(i, j, k), id(i, j - 1, k), -1.0);
        if (j < m - 1) t.emplace_back(id(i, j, k), id(i, j + 1, k), -1.0);
        if (k > 0) t.emplace_back(id(i, j, k), id(i, j, k - 1), -1.0);
        if (k < m - 1) t.emplace_back(id(i, j, k), id(i, j, k + 1), -1.0);
      }
  Eigen::SparseMatrix<double, Eigen::RowMajor, int> a(m * m * m, m * m * m);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}
Eigen::SparseMatrix<double, Eigen::RowMajor, int> gridLaplacian(int m) {
  return gridLaplacian(m, [m](int i, int j, int k) { return (k * m + j) * m + i; });
}

/// The diagonal (first) and upper part of a symmetric matrix, in compressed rows.
struct Upper {
  std::vector<int> start{0}, column;
  std::vector<double> value, diag;
  explicit Upper(const Eigen::SparseMatrix<double, Eigen::RowMajor, int>& full) {
    for (int i = 0; i < full.rows(); ++i) {
      column.push_back(i);
      value.push_back(full.coeff(i, i));
      diag.push_back(full.coeff(i, i));
      for (Eigen::SparseMatrix<double, Eigen::RowMajor, int>::InnerIterator it(full, i); it; ++it)
        if (it.index() > i) {
          column.push_back(int(it.index()));
          value.push_back(it.value());
        }
      start.push_back(int(column.size()));
    }
  }
  CsrView view() const { return {int(diag.size()), start.data(), column.data(), value.data(), diag.data(), true}; }
};
}  // namespace

TEST(JacobiCg, MatchesEigensIterationsAndDoesNotDependOnTheThreadCount) {
  const auto a = gridLaplacian(18);  // 5 832 rows: several blocks of the dot products
  const int n = int(a.rows());
  Eigen::VectorXd b(n), x0(n);
  for (int i = 0; i < n; ++i) {
    b[i] = std::sin(0.37 * i) + 0.1;
    x0[i] = 0.01 * std::cos(0.11 * i);
  }
  std::vector<double> diag(n);
  for (int i = 0; i < n; ++i) diag[i] = a.coeff(i, i);
  const CsrView view{n, a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr(), diag.data()};
  const double tol = 1e-8;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double, Eigen::RowMajor, int>, Eigen::Lower | Eigen::Upper> ref;
  ref.setTolerance(tol);
  ref.setMaxIterations(1000);
  ref.compute(a);
  const Eigen::VectorXd xr = ref.solveWithGuess(b, x0);

  // Full storage: Eigen's recurrence exactly; upper storage (the PPE's): the same to round-off.
  const Upper up(a);
  for (const CsrView& v : {view, up.view()}) {
    std::vector<std::vector<double>> xs;
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      std::vector<double> x(x0.data(), x0.data() + n);
      JacobiCg cg;
      const auto res = cg.solve(v, b.data(), x.data(), tol, 1000);
      EXPECT_TRUE(res.converged);
      EXPECT_NEAR(res.iterations, int(ref.iterations()), v.upper ? 1 : 0);
      EXPECT_LE(res.error, tol);
      const Eigen::VectorXd r = b - a * Eigen::Map<const Eigen::VectorXd>(x.data(), n);
      EXPECT_LE(r.norm(), 1.01 * tol * b.norm());
      EXPECT_LT((Eigen::Map<const Eigen::VectorXd>(x.data(), n) - xr).norm(), 1e-6 * xr.norm());
      xs.push_back(x);
    }
    omp_set_num_threads(omp_get_num_procs());
    EXPECT_EQ(xs[0], xs[1]);  // bit for bit
  }
}

namespace {
/// The grid Laplacian with each g^3 sub-block of the grid a contiguous run of rows (one
/// aggregate); start gets the aggregate starts.
Eigen::SparseMatrix<double, Eigen::RowMajor, int> blockedLaplacian(int m, int g, std::vector<int>& start) {
  const int nb = m / g, g3 = g * g * g;
  start.clear();
  for (int c = 0; c <= nb * nb * nb; ++c) start.push_back(c * g3);
  return gridLaplacian(m, [=](int i, int j, int k) {
    const int block = ((k / g) * nb + j / g) * nb + i / g;
    return block * g3 + ((k % g) * g + j % g) * g + i % g;
  });
}
}  // namespace

TEST(CoarseCorrection, CoarseMatrixIsTheGalerkinProduct) {
  std::vector<int> start;
  const auto a = blockedLaplacian(8, 2, start);  // 512 rows, 64 aggregates of 8
  const int n = int(a.rows()), m = int(start.size()) - 1;
  std::vector<double> diag(n);
  for (int i = 0; i < n; ++i) diag[i] = a.coeff(i, i);
  const Upper up(a);
  // A_c = P^T A P densely; then e_c = A_c^-1 P^T r must match the dense solve.
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, m);
  for (int c = 0; c < m; ++c)
    for (int i = start[c]; i < start[c + 1]; ++i) p(i, c) = 1;
  const Eigen::MatrixXd ac = p.transpose() * Eigen::MatrixXd(a) * p;
  Eigen::VectorXd r(n);
  for (int i = 0; i < n; ++i) r[i] = std::cos(0.3 * i);
  const Eigen::VectorXd ec = ac.ldlt().solve(p.transpose() * r);
  // From the full matrix and from its upper part.
  for (const CsrView view : {CsrView{n, a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr(), diag.data()}, up.view()}) {
    CoarseCorrection cc;
    cc.setup(view, start);
    ASSERT_EQ(cc.size(), m);
    cc.restrictResidual(r.data());
    cc.solveCoarse();
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(cc.correction(i), ec[i / 8], 1e-12 * ec.cwiseAbs().maxCoeff())
          << i << (view.upper ? " upper" : " full");
    // The 7-point pattern again, on the 4^3 aggregates (upper: the diagonal and one side).
    EXPECT_EQ(cc.nonZeros(), view.upper ? 64 + 3 * 48 : 64 + 2 * 3 * 48);
  }
}

TEST(CoarseCorrection, TwoLevelCgNeedsFewerIterationsAndKeepsItsBits) {
  std::vector<int> start;
  const auto a = blockedLaplacian(20, 2, start);
  const int n = int(a.rows());
  std::vector<double> diag(n), b(n);
  for (int i = 0; i < n; ++i) {
    diag[i] = a.coeff(i, i);
    b[i] = std::sin(0.37 * i) + 0.1;
  }
  const CsrView view{n, a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr(), diag.data()};
  const double tol = 1e-8;
  JacobiCg cg;
  std::vector<double> xj(n, 0.0);
  const auto jac = cg.solve(view, b.data(), xj.data(), tol, 2000);
  std::vector<std::vector<double>> xs;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    CoarseCorrection cc;
    cc.setup(view, start);
    std::vector<double> x(n, 0.0);
    const auto two = cg.solve(view, b.data(), x.data(), tol, 2000, &cc);
    EXPECT_TRUE(two.converged);
    EXPECT_LT(two.iterations, jac.iterations / 2) << "Jacobi took " << jac.iterations;
    const Eigen::VectorXd r =
        Eigen::Map<const Eigen::VectorXd>(b.data(), n) - a * Eigen::Map<const Eigen::VectorXd>(x.data(), n);
    EXPECT_LE(r.norm(), 1.01 * tol * Eigen::Map<const Eigen::VectorXd>(b.data(), n).norm());
    xs.push_back(x);
  }
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(xs[0], xs[1]);  // bit for bit
}

TEST(SymmetricProduct, EqualsTheFullProductForAnyBandAndThreadCount) {
  // A random symmetric pattern with couplings near the diagonal and far from it (across
  // blocks), stored twice: full, and as diagonal + upper part.
  const int n = 3000;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> near(1, 40), far(0, n - 1);
  std::uniform_real_distribution<double> u(-1.0, 0.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 50.0);
    for (int k = 0; k < 6; ++k) {
      const int j = k < 5 ? std::min(n - 1, i + near(rng)) : far(rng);
      if (j == i) continue;
      const double v = u(rng);
      t.emplace_back(i, j, v);
      t.emplace_back(j, i, v);
    }
  }
  Eigen::SparseMatrix<double, Eigen::RowMajor, int> full(n, n);
  full.setFromTriplets(t.begin(), t.end());
  const Upper stored(full);
  const CsrView upper = stored.view();
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = std::sin(0.1 * i);
  const Eigen::VectorXd expect = full * v;
  std::vector<std::vector<double>> ys;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    SymmetricProduct sp;
    sp.setup(upper);
    std::vector<double> y(n, -7.0);  // garbage: scatter must overwrite it
#pragma omp parallel
    {
      sp.scatter(upper, v.data(), y.data());
#pragma omp for schedule(static)
      for (int c = 0; c < 10; ++c) sp.gather(y.data(), c * n / 10, (c + 1) * n / 10);
    }
    for (int i = 0; i < n; ++i) EXPECT_NEAR(y[i], expect[i], 1e-12 * 60) << i;
    ys.push_back(y);
  }
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(ys[0], ys[1]);  // bit for bit
}

namespace {
/// The buffer-band set-up of the Dirichlet tests: the two outer layers of the block carry
/// bandPressure (prescribed, `fixed`), the 4^3 inner particles are the unknowns.
double bandPressure(const Vec3& x) { return 1000.0 + 2000.0 * x.x() - 5000.0 * x.z(); }
void prescribeOuterLayers(Block& b, std::vector<std::uint8_t>& unknown, std::vector<std::uint8_t>& fixed) {
  unknown.assign(b.parts.size(), 0);
  fixed.assign(b.parts.size(), 0);
  for (std::size_t i = 0; i < b.parts.size(); ++i) {
    const auto& x = b.parts.pos[i];
    const bool inner = (x.array() > 0.09).all() && (x.array() < 0.26).all();
    unknown[i] = inner;
    fixed[i] = !inner;
    b.parts.surface[i] = 0;
    b.parts.p[i] = inner ? 0.0 : bandPressure(x);
  }
}
}  // namespace

TEST(LaplacianPpe, PrescribedNeighboursAreDirichletValues) {
  // The two outer layers carry a prescribed linear pressure (the buffer band of an overlap
  // region); the 4^3 inner particles have full neighbourhoods (r_e = 2.1 l0), no source. The
  // discrete Laplacian of a linear field vanishes on a full lattice, so the solve must return
  // the same linear field inside; with the outer layers as free surface (p = 0) it cannot.
  Block b;
  std::vector<std::uint8_t> unknown, fixed;
  prescribeOuterLayers(b, unknown, fixed);
  std::vector<double> div(b.parts.size(), 0.0);
  LaplacianPpe ppe(0.0, 1e-12, 5000);
  PpeProblem pb{b.parts, b.nl, b.c, 1e-3, 1000.0, unknown, div};
  pb.fixed = &fixed;
  std::vector<double> p = b.parts.p;
  EXPECT_TRUE(ppe.solve(pb, p).converged);
  int inner = 0;
  for (std::size_t i = 0; i < b.parts.size(); ++i) {
    if (!unknown[i]) {
      EXPECT_EQ(p[i], b.parts.p[i]) << "a prescribed value was overwritten";
      continue;
    }
    EXPECT_NEAR(p[i], bandPressure(b.parts.pos[i]), 1e-6) << i;
    ++inner;
  }
  EXPECT_EQ(inner, 4 * 4 * 4);
  // Without the prescribed values the same rows see p = 0 around them.
  for (std::size_t i = 0; i < b.parts.size(); ++i) b.parts.surface[i] = !unknown[i];
  PpeProblem free{b.parts, b.nl, b.c, 1e-3, 1000.0, unknown, div};
  std::vector<double> q(b.parts.size(), 0.0);
  ppe.solve(free, q);
  for (std::size_t i = 0; i < b.parts.size(); ++i) {
    if (unknown[i]) {
      EXPECT_NEAR(q[i], 0.0, 1e-6);
    }
  }
}

// The same buffer-band problem through the stored pair weights and, with the coarse correction,
// through the aggregates: a prescribed particle is no row and in no aggregate, and enters its
// neighbours' rows exactly as in the assembly that evaluates the kernel.
TEST_P(PpePreconditioner, PrescribedNeighboursStayOutOfTheSystem) {
  Block b;
  std::vector<std::uint8_t> unknown, fixed;
  prescribeOuterLayers(b, unknown, fixed);
  std::vector<double> div(b.parts.size(), 0.0), pairw(b.nl.index.size());
  for (std::size_t i = 0; i < b.parts.size(); ++i)
    for (auto k = b.nl.start[i]; k < b.nl.start[i + 1]; ++k)
      pairw[std::size_t(k)] = b.c.w_lap((b.parts.pos[b.nl.index[std::size_t(k)]] - b.parts.pos[i]).norm());
  LaplacianPpe evaluated(0.0, 1e-12, 5000, GetParam()), stored(0.0, 1e-12, 5000, GetParam());
  PpeProblem pe{b.parts, b.nl, b.c, 1e-3, 1000.0, unknown, div};
  pe.fixed = &fixed;
  PpeProblem ps = pe;
  ps.pair_weights = &pairw;
  evaluated.assemble(pe);
  stored.assemble(ps);
  ASSERT_EQ(stored.rowParticle().size(), 4u * 4u * 4u);
  for (auto i : stored.rowParticle()) EXPECT_FALSE(fixed[std::size_t(i)]) << i;
  EXPECT_EQ(stored.rowParticle(), evaluated.rowParticle());
  EXPECT_EQ(std::vector<double>(stored.rhs().begin(), stored.rhs().end()),
            std::vector<double>(evaluated.rhs().begin(), evaluated.rhs().end()));
  EXPECT_EQ((Eigen::MatrixXd(stored.matrix()) - Eigen::MatrixXd(evaluated.matrix())).cwiseAbs().maxCoeff(), 0.0);
  std::vector<double> p = b.parts.p;
  const auto st = stored.solve(ps, p);
  EXPECT_TRUE(st.converged);
  for (std::size_t i = 0; i < b.parts.size(); ++i) {
    if (fixed[i]) {
      EXPECT_EQ(p[i], b.parts.p[i]) << "a prescribed value was overwritten";
    } else {
      EXPECT_NEAR(p[i], bandPressure(b.parts.pos[i]), 1e-6) << i;
    }
  }
}

// numerics.dummies_in_ppe: the block's two bottom layers are dummies (no rows, as a floor's
// dummy layers are), its two outer layers elsewhere prescribed hydrostatic, the 4^3 inside the
// unknowns (r_e = 2.1 l0 reaches two layers). With the dummies as hydrostatic neighbours
// p_i + rho g.(r_d - r_i) every row is exact for the hydrostatic field and the solve returns it;
// left out, the rows next to them have a stencil cut below and the solve is off there.
TEST(LaplacianPpe, HydrostaticDummiesMakeTheRowsAboveThemExact) {
  const double rho = 1000.0, g = 9.8, top = 0.35;
  auto hydrostatic = [&](const Vec3& x) { return rho * g * (top - x.z()); };
  auto solve = [&](bool dummies) {
    Block b;
    std::vector<std::uint8_t> unknown(b.parts.size(), 0), fixed(b.parts.size(), 0);
    for (std::size_t i = 0; i < b.parts.size(); ++i) {
      const auto& x = b.parts.pos[i];
      const bool inner = (x.array() > 0.09).all() && (x.array() < 0.26).all();
      if (x.z() < 0.06) b.parts.kind[i] = Kind::Dummy;
      b.parts.surface[i] = 0;
      unknown[i] = inner;
      fixed[i] = !inner && x.z() > 0.06;
      b.parts.p[i] = fixed[i] ? hydrostatic(x) : 0.0;
    }
    std::vector<double> src(b.parts.size(), 0.0);
    LaplacianPpe ppe(0.0, 1e-12, 5000);
    PpeProblem pb{b.parts, b.nl, b.c, 1e-3, rho, unknown, src};
    pb.fixed = &fixed;
    pb.gravity = Vec3(0, 0, -g);
    pb.hydrostatic_dummies = dummies;
    std::vector<double> p = b.parts.p;
    EXPECT_TRUE(ppe.solve(pb, p).converged);
    double worst = 0;
    int rows = 0;
    for (std::size_t i = 0; i < b.parts.size(); ++i)
      if (unknown[i]) worst = std::max(worst, std::abs(p[i] - hydrostatic(b.parts.pos[i]))), ++rows;
    EXPECT_EQ(rows, 4 * 4 * 4);
    return worst;
  };
  EXPECT_LT(solve(true), 1e-6 * rho * g * top);
  EXPECT_GT(solve(false), 0.05 * rho * g * 0.05);  // more than 5 % of rho g l0
}
