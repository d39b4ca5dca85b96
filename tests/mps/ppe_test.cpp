// The PPE matrix: symmetric, diagonally dominant; its solve recovers a known pressure.
#include <gtest/gtest.h>

#include "neighbors/CellList.hpp"
#include "operators/Operators.hpp"
#include "pressure/MixedSourcePpe.hpp"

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

TEST(MixedSourcePpe, MatrixIsSymmetricAndDiagonallyDominant) {
  Block b;
  std::vector<double> div(b.parts.size(), 0.0);
  PpeProblem pb{b.parts, b.nl, b.c, 1e-3, 1000.0, b.unknown, div};
  MixedSourcePpe ppe(0.01, 0.0, 1e-10, 1000);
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

TEST(MixedSourcePpe, SolvesForThePressureOfAKnownSource) {
  // Manufactured solution: choose p*, set the divergence so that (9) holds with gamma = 0
  // (rhs = rho/dt div), solve and compare.
  Block b;
  const double rho = 1000, dt = 1e-3;
  std::vector<double> pstar(b.parts.size(), 0.0);
  for (std::size_t i = 0; i < b.parts.size(); ++i)
    if (b.unknown[i]) pstar[i] = 100.0 * (1.0 + b.parts.pos[i].x() + 2 * b.parts.pos[i].z());
  MixedSourcePpe probe(0.0, 0.0, 1e-12, 5000);
  std::vector<double> zero(b.parts.size(), 0.0);
  PpeProblem pb0{b.parts, b.nl, b.c, dt, rho, b.unknown, zero};
  probe.assemble(pb0);
  Eigen::VectorXd x(probe.rowParticle().size());
  for (std::size_t r = 0; r < probe.rowParticle().size(); ++r) x[r] = pstar[probe.rowParticle()[r]];
  const Eigen::VectorXd ax = probe.matrix() * x;  // = -rho/dt div  =>  div = -dt/rho (A p*)
  std::vector<double> div(b.parts.size(), 0.0);
  for (std::size_t r = 0; r < probe.rowParticle().size(); ++r) div[probe.rowParticle()[r]] = -dt / rho * ax[r];
  PpeProblem pb{b.parts, b.nl, b.c, dt, rho, b.unknown, div};
  std::vector<double> p(b.parts.size(), 0.0);
  const auto st = probe.solve(pb, p);
  EXPECT_TRUE(st.converged);
  EXPECT_GT(st.iterations, 1);
  for (std::size_t i = 0; i < b.parts.size(); ++i) EXPECT_NEAR(p[i], pstar[i], 1e-6 * 300) << i;
  // Warm start from the answer: nothing left to do.
  const auto st2 = probe.solve(pb, p);
  EXPECT_LE(st2.iterations, 1);
}

TEST(MixedSourcePpe, PrescribedNeighboursAreDirichletValues) {
  // The two outer layers carry a prescribed linear pressure (the buffer band of an overlap
  // region); the 4^3 inner particles have full neighbourhoods (r_e = 2.1 l0), no source. The
  // discrete Laplacian of a linear field vanishes on a full lattice, so the solve must return
  // the same linear field inside; with the outer layers as free surface (p = 0) it cannot.
  Block b;
  const auto lin = [](const Vec3& x) { return 1000.0 + 2000.0 * x.x() - 5000.0 * x.z(); };
  std::vector<std::uint8_t> unknown(b.parts.size(), 0), fixed(b.parts.size(), 0);
  for (std::size_t i = 0; i < b.parts.size(); ++i) {
    const auto& x = b.parts.pos[i];
    const bool inner = (x.array() > 0.09).all() && (x.array() < 0.26).all();
    unknown[i] = inner;
    fixed[i] = !inner;
    b.parts.surface[i] = 0;
    b.parts.p[i] = inner ? 0.0 : lin(x);
  }
  std::vector<double> div(b.parts.size(), 0.0);
  MixedSourcePpe ppe(0.0, 0.0, 1e-12, 5000);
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
    EXPECT_NEAR(p[i], lin(b.parts.pos[i]), 1e-6) << i;
    ++inner;
  }
  EXPECT_EQ(inner, 4 * 4 * 4);
  // Without the prescribed values the same rows see p = 0 around them.
  for (std::size_t i = 0; i < b.parts.size(); ++i) b.parts.surface[i] = !unknown[i];
  PpeProblem free{b.parts, b.nl, b.c, 1e-3, 1000.0, unknown, div};
  std::vector<double> q(b.parts.size(), 0.0);
  ppe.solve(free, q);
  for (std::size_t i = 0; i < b.parts.size(); ++i)
    if (unknown[i]) EXPECT_NEAR(q[i], 0.0, 1e-6);
}
