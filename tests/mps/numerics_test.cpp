// The numerical methods a scene chooses (issue 12): the source terms, the corrected gradient,
// the regularisers, each on a lattice with a known answer.
#include <gtest/gtest.h>

#include <cmath>

#include "neighbors/CellList.hpp"
#include "operators/Operators.hpp"
#include "pressure/PressureGradient.hpp"
#include "pressure/SourceTerm.hpp"
#include "regularisation/Collisions.hpp"
#include "regularisation/DynamicStabilisation.hpp"
#include "regularisation/ParticleShifting.hpp"

using namespace overmps;

namespace {
constexpr double kL0 = 0.02;

/// A cubic lattice of (2 half + 1)^3 fluid particles around the origin (z <= zmax * l0 kept:
/// a flat free surface when zmax < half), with neighbour rows, stored kernel values and n.
struct Lattice {
  Particles parts;
  NeighborList nl;
  LevelConstants c = LevelConstants::make(kL0, 2.5, 2.5);
  std::vector<double> w;
  std::vector<std::int32_t> all;
  std::size_t centre = 0;
  explicit Lattice(int half = 4, int zmax = 100) {
    for (int i = -half; i <= half; ++i)
      for (int j = -half; j <= half; ++j)
        for (int k = -half; k <= std::min(half, zmax); ++k) {
          if (i == 0 && j == 0 && k == 0) centre = parts.size();
          parts.add(Vec3(i, j, k) * kL0, Kind::Fluid);
        }
    index();
  }
  void index() {
    CellList cl(Box{Vec3::Constant(-1.0), Vec3::Constant(1.0)}, c.w_n.re * 1.05);
    cl.bin(parts.pos);
    std::vector<std::uint8_t> need(parts.size(), 1);
    cl.build(parts.pos, need, nl);
    w.assign(nl.index.size(), 0.0);
    all.clear();
    for (std::size_t i = 0; i < parts.size(); ++i) {
      all.push_back(std::int32_t(i));
      double n = 0;
      for (auto k = nl.start[i]; k < nl.start[i + 1]; ++k) {
        w[std::size_t(k)] = c.w_n((parts.pos[nl.index[std::size_t(k)]] - parts.pos[i]).norm());
        n += w[std::size_t(k)];
      }
      parts.n[i] = n;
    }
  }
  bool interior(std::size_t i, int half) const {
    return (parts.pos[i].array().abs() < (half - 2.6) * kL0).all();
  }
};

std::vector<double> source(const SourceTerm& s, const Lattice& l, double dt) {
  std::vector<std::uint8_t> unknown(l.parts.size(), 1);
  std::vector<double> out(l.parts.size(), 0.0);
  s.compute(SourceInput{l.parts, l.nl, l.c, l.w, l.all, unknown, dt, dt, 1000.0}, out);
  return out;
}
}  // namespace

TEST(Kernel, DerivativeMatchesFiniteDifferences) {
  const Kernel w{0.05};
  for (double r : {0.001, 0.01, 0.02, 0.04, 0.049}) {
    const double h = 1e-7;
    EXPECT_NEAR(w.derivative(r), (w(r + h) - w(r - h)) / (2 * h), 1e-5 * std::abs(w.derivative(r))) << r;
  }
  EXPECT_EQ(w.derivative(0.05), 0.0);
}

// A uniform expansion u = a x: the higher-order source is -rho/(n_rate dt) Dn/Dt with Dn/Dt =
// a sum r W'(r), which n_rate makes exactly rho/dt 3a on the lattice; the mixed source with
// gamma = 0 is rho/dt times the divergence (6), which the lattice sum gets within 2 %.
TEST(SourceTerm, UniformExpansionGivesRhoOverDtTimesDivergence) {
  Lattice l;
  const double a = 0.5, dt = 1e-3;
  for (std::size_t i = 0; i < l.parts.size(); ++i) l.parts.vel[i] = a * l.parts.pos[i];
  const auto hs = source(HighOrderSource(false), l, dt);
  const auto mixed = source(MixedSource(0.0), l, dt);
  const double expect = 1000.0 / dt * 3 * a;
  EXPECT_NEAR(mixed[l.centre], expect, 0.02 * expect);
  EXPECT_NEAR(hs[l.centre], expect, 1e-9 * expect);
  EXPECT_NEAR(l.c.n_rate / l.c.n0, 1.33, 0.01);
  // at n = n0 the error-compensating terms vanish
  const auto ecs = source(HighOrderSource(true), l, dt);
  EXPECT_NEAR(ecs[l.centre], hs[l.centre], 1e-9 * std::abs(expect));
}

// At rest the higher-order source sees no motion, whatever the density error; the mixed one
// answers a compressed neighbourhood with a positive pressure (negative source).
TEST(SourceTerm, AtRestOnlyTheMixedSourceSeesADensityError) {
  Lattice l;
  for (std::size_t i = 0; i < l.parts.size(); ++i) l.parts.pos[i] *= 0.97;  // 9 % denser
  l.index();
  ASSERT_GT(l.parts.n[l.centre], l.c.n0);
  EXPECT_LT(source(MixedSource(0.01), l, 1e-3)[l.centre], 0.0);
  EXPECT_EQ(source(HighOrderSource(false), l, 1e-3)[l.centre], 0.0);
  EXPECT_EQ(source(HighOrderSource(true), l, 1e-3)[l.centre], 0.0);
}

// The error-compensating terms push harder where a compressed neighbourhood is being
// compressed further, and ease off where the flow is already undoing the error.
TEST(SourceTerm, ErrorCompensationActsWithTheDensityError) {
  Lattice l;
  for (std::size_t i = 0; i < l.parts.size(); ++i) l.parts.pos[i] *= 0.97;
  l.index();
  const double dt = 1e-3;
  for (double a : {-0.5, 0.5}) {
    for (std::size_t i = 0; i < l.parts.size(); ++i) l.parts.vel[i] = a * l.parts.pos[i];
    const double hs = source(HighOrderSource(false), l, dt)[l.centre];
    const double ecs = source(HighOrderSource(true), l, dt)[l.centre];
    // compression (a < 0) makes both sources negative, the ECS one more so; an expansion
    // (a > 0) already undoing the compression gets no extra term (they cancel)
    if (a < 0) {
      EXPECT_LT(ecs, hs);
    } else {
      EXPECT_NEAR(ecs, hs, 1e-9 * std::abs(hs));
    }
  }
}

// The corrective matrix makes the difference gradient exact for a linear field on a cut
// neighbourhood (the free-surface layer), where the plain form is off by the missing half.
TEST(PressureGradient, CorrectionIsExactForALinearFieldAtASurface) {
  const int half = 4;
  Lattice l(half, 0);  // z <= 0: the layer z = 0 is the free surface
  const Vec3 a(300.0, -150.0, 9800.0);
  for (std::size_t i = 0; i < l.parts.size(); ++i) l.parts.p[i] = 5000.0 + a.dot(l.parts.pos[i]);
  PressureGradient plain(Gradient::Difference, false, 0.2), corrected(Gradient::Difference, true, 0.2);
  plain.prepare(l.parts, l.nl, l.c, l.w, l.all);
  corrected.prepare(l.parts, l.nl, l.c, l.w, l.all);
  const std::size_t top = l.centre;  // (0, 0, 0) is on the surface layer
  const double* w = l.w.data() + l.nl.start[top];
  const Vec3 gc = corrected.at(l.parts, l.nl, l.c, w, top);
  const Vec3 gp = plain.at(l.parts, l.nl, l.c, w, top);
  EXPECT_LT((gc - a).norm(), 1e-9 * a.norm());
  EXPECT_GT((gp - a).norm(), 0.2 * a.norm());
  EXPECT_GT(corrected.correctedCount(), long(l.parts.size() / 2));
}

// A lone pair has no usable corrective matrix: the gradient falls back to the plain form.
TEST(PressureGradient, ThinNeighbourhoodFallsBackToThePlainForm) {
  Lattice l(1, 100);
  Particles pair;
  pair.add(Vec3::Zero(), Kind::Fluid);
  pair.add(Vec3(kL0, 0, 0), Kind::Fluid);
  pair.p = {0.0, 1000.0};
  l.parts = pair;
  l.index();
  PressureGradient plain(Gradient::Difference, false, 0.2), corrected(Gradient::Difference, true, 0.2);
  plain.prepare(l.parts, l.nl, l.c, l.w, l.all);
  corrected.prepare(l.parts, l.nl, l.c, l.w, l.all);
  EXPECT_EQ(corrected.correctedCount(), 0);
  const double* w = l.w.data() + l.nl.start[0];
  EXPECT_EQ(corrected.at(l.parts, l.nl, l.c, w, 0), plain.at(l.parts, l.nl, l.c, w, 0));
}

namespace {
struct Regularise {
  Lattice& l;
  std::vector<Vec3> dv, dx;
  RegulariseStats run(const Regulariser& r, double dt) {
    dv.assign(l.parts.size(), Vec3::Zero());
    dx.assign(l.parts.size(), Vec3::Zero());
    std::vector<std::int32_t> fluid;
    for (std::size_t i = 0; i < l.parts.size(); ++i)
      if (l.parts.kind[i] == Kind::Fluid) fluid.push_back(std::int32_t(i));
    RegulariseContext ctx{l.parts, l.nl, l.c, fluid, nullptr, dt, 1.0, Vec3(0, 0, -9.8), dv, dx};
    return r.apply(ctx);
  }
};
Vec3 momentum(const Particles& p) {
  Vec3 m = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid) m += p.vel[i];
  return m;
}
}  // namespace

// Dynamic stabilisation restores a pair pushed to 0.6 l0 to the set distance in one step,
// moving both alike (momentum conserved), and leaves the lattice spacing alone.
TEST(Regularisers, DynamicStabilisationRestoresACloseFluidPairAndConservesMomentum) {
  Lattice l(3);
  const std::size_t i = l.centre;
  std::size_t j = 0;
  for (std::size_t k = 0; k < l.parts.size(); ++k)
    if ((l.parts.pos[k] - Vec3(kL0, 0, 0)).norm() < 1e-12) j = k;
  l.parts.pos[j] = l.parts.pos[i] + Vec3(0.6 * kL0, 0, 0);
  l.index();
  Regularise r{l};
  const auto st = r.run(DynamicStabilisation(0.8), 1e-3);
  EXPECT_EQ(st.events, 2);  // the pair, seen from both sides
  EXPECT_NEAR((l.parts.pos[j] - l.parts.pos[i]).norm(), 0.8 * kL0, 1e-12);
  EXPECT_LT(momentum(l.parts).norm(), 1e-12);
  EXPECT_GT(st.energy, 0.0);  // separating a pair at rest gives it kinetic energy
}

// Collisions remove the approaching normal velocity of a close pair (restitution e) and leave
// a receding pair alone.
TEST(Regularisers, CollisionsStopAnApproachingPairOnly) {
  Lattice l(1);
  Particles pair;
  pair.add(Vec3::Zero(), Kind::Fluid, Vec3(1.0, 0, 0));
  pair.add(Vec3(0.4 * kL0, 0, 0), Kind::Fluid, Vec3(-1.0, 0, 0));
  l.parts = pair;
  l.index();
  Regularise r{l};
  const auto st = r.run(Collisions(0.5, 0.2), 1e-4);
  EXPECT_EQ(st.events, 2);
  EXPECT_NEAR(l.parts.vel[0].x(), -0.2, 1e-12);
  EXPECT_NEAR(l.parts.vel[1].x(), 0.2, 1e-12);
  EXPECT_LT(st.energy, 0.0);
  EXPECT_EQ(r.run(Collisions(0.5, 0.2), 1e-4).events, 0);  // now receding
}

// Shifting: nothing moves on a perfect lattice; a particle displaced towards a neighbour moves
// back away from it; at a free surface the optimised form keeps the normal position.
TEST(Regularisers, ShiftingEvensOutAndKeepsTheSurface) {
  Lattice l(4);
  for (auto& v : l.parts.vel) v = Vec3(1.0, 0, 0);
  Regularise r{l};
  const auto before = l.parts.pos;
  r.run(ParticleShifting(false, 2.0), 1e-3);
  EXPECT_LT((l.parts.pos[l.centre] - before[l.centre]).norm(), 1e-12);
  l.parts.pos[l.centre] += Vec3(0.2 * kL0, 0, 0);
  l.index();
  const Vec3 x0 = l.parts.pos[l.centre];
  r.run(ParticleShifting(false, 2.0), 1e-3);
  EXPECT_LT(l.parts.pos[l.centre].x(), x0.x());

  Lattice s(4, 0);  // surface layer z = 0, a particle raised above its neighbours' plane
  for (std::size_t i = 0; i < s.parts.size(); ++i) {
    s.parts.vel[i] = Vec3(1.0, 0, 0);
    s.parts.surface[i] = s.parts.pos[i].z() > -0.5 * kL0;
  }
  s.parts.pos[s.centre] += Vec3(0.1 * kL0, 0, 0);
  s.index();
  Regularise rs{s};
  const Vec3 y0 = s.parts.pos[s.centre];
  rs.run(ParticleShifting(true, 2.0), 1e-3);
  const Vec3 d = s.parts.pos[s.centre] - y0;
  EXPECT_LT(d.x(), 0.0);                      // tangentially back towards its place
  EXPECT_LT(std::abs(d.z()), 0.1 * std::abs(d.x()));  // hardly off the surface (measured 4 %)
  // plain Fickian shifting leaves free-surface particles where they are
  Lattice f(4, 0);
  for (std::size_t i = 0; i < f.parts.size(); ++i) {
    f.parts.vel[i] = Vec3(1.0, 0, 0);
    f.parts.surface[i] = f.parts.pos[i].z() > -0.5 * kL0;
  }
  f.parts.pos[f.centre] += Vec3(0.1 * kL0, 0, 0);
  f.index();
  Regularise rf{f};
  const Vec3 z0 = f.parts.pos[f.centre];
  rf.run(ParticleShifting(false, 2.0), 1e-3);
  EXPECT_EQ(f.parts.pos[f.centre], z0);
}
