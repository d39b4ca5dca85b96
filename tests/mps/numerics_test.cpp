// The numerical methods a scene chooses (issue 12): the source terms, the corrected gradient,
// the regularisers, each on a lattice with a known answer.
#include <gtest/gtest.h>

#include <cmath>

#include "operators/Operators.hpp"
#include "pressure/PressureGradient.hpp"
#include "pressure/SourceTerm.hpp"
#include "regularisation/Collisions.hpp"
#include "regularisation/DynamicStabilisation.hpp"
#include "regularisation/ParticleShifting.hpp"
#include "support/lattice.hpp"
#include "viscosity/ApproachViscosity.hpp"
#include "viscosity/ClosingViscosity.hpp"
#include "viscosity/ResidualViscosity.hpp"
#include "viscosity/WallSlip.hpp"
#include "wall/WallGuard.hpp"
#include "wall/WallPressure.hpp"

using namespace overmps;

namespace {
constexpr double kL0 = 0.02;

using Lattice = support::Lattice;
constexpr double kRe = 2.5;

std::vector<double> source(const SourceTerm& s, const Lattice& l, double dt) {
  std::vector<std::uint8_t> unknown(l.parts.size(), 1);
  std::vector<double> out(l.parts.size(), 0.0);
  s.compute(SourceInput{l.parts, l.nl, l.c, l.w, l.all, unknown, dt, 1000.0}, out);
  return out;
}

/// Sets every particle's velocity to f(its position less the centre's).
template <class F>
void setField(Lattice& l, F f) {
  const Vec3 o = l.parts.pos[l.centre];
  for (std::size_t i = 0; i < l.parts.size(); ++i) l.parts.vel[i] = f(l.parts.pos[i] - o);
}

/// The tip of a front stretching toward it: the top of a half lattice (k <= 0), u_z growing
/// toward the top, which the Laplacian drags.
Lattice stretchingFront() {
  Lattice half(kL0, 3, kRe, 0);
  setField(half, [](const Vec3& d) { return Vec3(0.0, 0.0, 3.0 + 40.0 * d.z()); });
  return half;
}

/// Water over a floor: the lattice's lower half (z < -l0/2) made wall.
void floorUnder(Lattice& l) {
  for (std::size_t i = 0; i < l.parts.size(); ++i)
    if (l.parts.pos[i].z() < -0.5 * kL0) l.parts.kind[i] = Kind::Wall;
}

/// Every fluid particle moving at u, the walls at rest.
void moveFluid(Lattice& l, const Vec3& u) {
  for (std::size_t i = 0; i < l.parts.size(); ++i) l.parts.vel[i] = l.parts.kind[i] == Kind::Fluid ? u : Vec3::Zero();
}

/// What the centre's neighbours take from a viscosity form: sum over j of a_j.
template <class V>
Vec3 neighboursTake(const V& visc, const Lattice& l) {
  Vec3 sum = Vec3::Zero();
  for (auto j : l.nl.of(l.centre)) sum += visc.accel(l.parts, l.nl, l.c, j);
  return sum;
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
  Lattice l(kL0, 4, kRe);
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
  Lattice l(kL0, 4, kRe);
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
  Lattice l(kL0, 4, kRe);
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
  Lattice l(kL0, half, kRe, 0);  // z <= 0: the layer z = 0 is the free surface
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

// numerics.gradient_reference_ramp: under the space potential the minimum gradient's reference
// is p_min at n >= n0 and 0 below; a surface particle whose n crosses n0 gets a push of
// p_min sum W r / r^2 at once. With a ramp the gradient is continuous at n0 and reaches the
// jump's value at (1 - ramp) n0.
TEST(PressureGradient, ReferenceRampIsContinuousAtN0) {
  Lattice l(kL0, 4, kRe, 0);  // z <= 0: the layer z = 0 is the free surface
  for (std::size_t i = 0; i < l.parts.size(); ++i) l.parts.p[i] = 500.0 - 9800.0 * l.parts.pos[i].z();
  const std::size_t top = l.centre;
  const double* w = l.w.data() + l.nl.start[top];
  const double n0 = l.c.n0;
  auto at = [&](const PressureGradient& g, double n) {
    l.parts.n[top] = n;
    return g.at(l.parts, l.nl, l.c, w, top);
  };
  const PressureGradient jump(Gradient::Minimum, false, 0.2, SolidNeighbours::Value, Vec3::Zero(), true, 0.0);
  const PressureGradient ramp(Gradient::Minimum, false, 0.2, SolidNeighbours::Value, Vec3::Zero(), true, 0.3);
  const double eps = 1e-9 * n0, scale = 9800.0;
  EXPECT_GT((at(jump, n0 - eps) - at(jump, n0 + eps)).norm(), 0.1 * scale);
  EXPECT_LT((at(ramp, n0 - eps) - at(ramp, n0 + eps)).norm(), 1e-6 * scale);
  EXPECT_EQ(at(ramp, n0 + eps), at(jump, n0 + eps));
  EXPECT_LT((at(ramp, 0.69 * n0) - at(jump, 0.69 * n0)).norm(), 1e-9 * scale);
}

// numerics.gradient_density_floor: on a flat surface layer (the space potential's p = 0 half a
// spacing above it) the hydrostatic gradient over d/n0 is 0.73 rho g, so a surface particle is
// under-supported and a dam-break face under-accelerated; over its own n it is within 5 % of
// rho g. Inside the water (n = n0) the floor changes nothing.
TEST(PressureGradient, DensityFloorGivesASurfaceParticleTheGradientOfItsNeighbours) {
  Lattice l(kL0, 4, kRe, 0);  // z <= 0: the layer z = 0 is the free surface
  const double rhoG = 9800.0;
  for (std::size_t i = 0; i < l.parts.size(); ++i) l.parts.p[i] = rhoG * (0.5 * kL0 - l.parts.pos[i].z());
  auto gradient = [&](double floor, std::size_t i) {
    const PressureGradient g(Gradient::Minimum, false, 0.2, SolidNeighbours::Value, Vec3::Zero(), true, 0.1, floor);
    return g.at(l.parts, l.nl, l.c, l.w.data() + l.nl.start[i], i);
  };
  const std::size_t top = l.centre;
  ASSERT_LT(l.parts.n[top], 0.8 * l.c.n0);
  EXPECT_LT(-gradient(1.0, top).z(), 0.8 * rhoG);
  EXPECT_NEAR(-gradient(0.5, top).z(), rhoG, 0.05 * rhoG);
  EXPECT_LT(gradient(0.5, top).head<2>().norm(), 1e-9 * rhoG);
  std::size_t inner = l.parts.size();  // two layers down, in the middle: a full neighbourhood
  for (std::size_t i = 0; i < l.parts.size(); ++i)
    if ((l.parts.pos[i] - Vec3(0, 0, -2 * kL0)).norm() < 1e-12) inner = i;
  ASSERT_LT(inner, l.parts.size());
  ASSERT_GE(l.parts.n[inner], l.c.n0 * (1 - 1e-12));
  EXPECT_EQ(gradient(0.5, inner), gradient(1.0, inner));
}

namespace {
/// Two fluid particles a spacing apart, at 0 and 1000 Pa: no usable corrective matrix.
void makeLonePair(Lattice& l) {
  Particles pair;
  pair.add(Vec3::Zero(), Kind::Fluid);
  pair.add(Vec3(kL0, 0, 0), Kind::Fluid);
  pair.p = {0.0, 1000.0};
  l.parts = pair;
  l.index();
}
}  // namespace

// A lone pair has no usable corrective matrix: the gradient falls back to the plain form.
TEST(PressureGradient, ThinNeighbourhoodFallsBackToThePlainForm) {
  Lattice l(kL0, 1, kRe);
  makeLonePair(l);
  PressureGradient plain(Gradient::Difference, false, 0.2), corrected(Gradient::Difference, true, 0.2);
  plain.prepare(l.parts, l.nl, l.c, l.w, l.all);
  corrected.prepare(l.parts, l.nl, l.c, l.w, l.all);
  EXPECT_EQ(corrected.correctedCount(), 0);
  const double* w = l.w.data() + l.nl.start[0];
  EXPECT_EQ(corrected.at(l.parts, l.nl, l.c, w, 0), plain.at(l.parts, l.nl, l.c, w, 0));
}

// Where the corrective matrix is unusable the fallback is the uncorrected gradient the scene
// has, density floor included: a lone pair (n far below n0) gets d / (f n0), not d / n0.
TEST(PressureGradient, ThinNeighbourhoodFallsBackWithItsDensityFloor) {
  Lattice l(kL0, 1, kRe);
  makeLonePair(l);
  ASSERT_LT(l.parts.n[0], 0.3 * l.c.n0);
  const PressureGradient floored(Gradient::Difference, false, 0.2, SolidNeighbours::Value, Vec3::Zero(), false, 0, 0.3),
      plain(Gradient::Difference, false, 0.2);
  PressureGradient corrected(Gradient::Difference, true, 0.2, SolidNeighbours::Value, Vec3::Zero(), false, 0, 0.3);
  corrected.prepare(l.parts, l.nl, l.c, l.w, l.all);
  EXPECT_EQ(corrected.correctedCount(), 0);
  const double* w = l.w.data() + l.nl.start[0];
  const Vec3 g = corrected.at(l.parts, l.nl, l.c, w, 0);
  EXPECT_EQ(g, floored.at(l.parts, l.nl, l.c, w, 0));
  EXPECT_NEAR(g.x(), plain.at(l.parts, l.nl, l.c, w, 0).x() / 0.3, 1e-9 * std::abs(g.x()));
  // numerics.gradient_correction_fallback_floor=false: d/n0 there, as before
  PressureGradient before(Gradient::Difference, true, 0.2, SolidNeighbours::Value, Vec3::Zero(), false, 0, 0.3, false);
  before.prepare(l.parts, l.nl, l.c, l.w, l.all);
  EXPECT_EQ(before.at(l.parts, l.nl, l.c, w, 0), plain.at(l.parts, l.nl, l.c, w, 0));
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
  Lattice l(kL0, 3, kRe);
  const std::size_t i = l.centre;
  std::size_t j = 0;
  for (std::size_t k = 0; k < l.parts.size(); ++k)
    if ((l.parts.pos[k] - Vec3(kL0, 0, 0)).norm() < 1e-12) j = k;
  l.parts.pos[j] = l.parts.pos[i] + Vec3(0.6 * kL0, 0, 0);
  l.index();
  Regularise r{l, {}, {}};
  const auto st = r.run(DynamicStabilisation(0.8), 1e-3);
  EXPECT_EQ(st.events, 2);  // the pair, seen from both sides
  EXPECT_NEAR((l.parts.pos[j] - l.parts.pos[i]).norm(), 0.8 * kL0, 1e-12);
  EXPECT_LT(momentum(l.parts).norm(), 1e-12);
  EXPECT_GT(st.energy, 0.0);  // separating a pair at rest gives it kinetic energy
}

// Collisions remove the approaching normal velocity of a close pair (restitution e) and leave
// a receding pair alone.
TEST(Regularisers, CollisionsStopAnApproachingPairOnly) {
  Lattice l(kL0, 1, kRe);
  Particles pair;
  pair.add(Vec3::Zero(), Kind::Fluid, Vec3(1.0, 0, 0));
  pair.add(Vec3(0.4 * kL0, 0, 0), Kind::Fluid, Vec3(-1.0, 0, 0));
  l.parts = pair;
  l.index();
  Regularise r{l, {}, {}};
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
  Lattice l(kL0, 4, kRe);
  for (auto& v : l.parts.vel) v = Vec3(1.0, 0, 0);
  Regularise r{l, {}, {}};
  const auto before = l.parts.pos;
  r.run(ParticleShifting(false, 2.0), 1e-3);
  EXPECT_LT((l.parts.pos[l.centre] - before[l.centre]).norm(), 1e-12);
  l.parts.pos[l.centre] += Vec3(0.2 * kL0, 0, 0);
  l.index();
  const Vec3 x0 = l.parts.pos[l.centre];
  r.run(ParticleShifting(false, 2.0), 1e-3);
  EXPECT_LT(l.parts.pos[l.centre].x(), x0.x());

  // The surface layer z = 0 flagged, its centre particle displaced along it.
  const auto displacedAtTheSurface = [] {
    Lattice m(kL0, 4, kRe, 0);
    for (std::size_t i = 0; i < m.parts.size(); ++i) {
      m.parts.vel[i] = Vec3(1.0, 0, 0);
      m.parts.surface[i] = m.parts.pos[i].z() > -0.5 * kL0;
    }
    m.parts.pos[m.centre] += Vec3(0.1 * kL0, 0, 0);
    m.index();
    return m;
  };
  Lattice s = displacedAtTheSurface();
  Regularise rs{s, {}, {}};
  const Vec3 y0 = s.parts.pos[s.centre];
  rs.run(ParticleShifting(true, 2.0), 1e-3);
  const Vec3 d = s.parts.pos[s.centre] - y0;
  EXPECT_LT(d.x(), 0.0);                              // tangentially back towards its place
  EXPECT_LT(std::abs(d.z()), 0.1 * std::abs(d.x()));  // hardly off the surface (measured 4 %)
  // plain Fickian shifting leaves free-surface particles where they are
  Lattice f = displacedAtTheSurface();
  Regularise rf{f, {}, {}};
  const Vec3 z0 = f.parts.pos[f.centre];
  rf.run(ParticleShifting(false, 2.0), 1e-3);
  EXPECT_EQ(f.parts.pos[f.centre], z0);
}

// The wall guard (the default's numerics.wall_distance) puts a centre that crossed the floor
// back at the set distance and removes only the velocity into the face; a centre inside an
// obstacle leaves through its nearest face that is not on the tank's floor; the energy it
// takes is counted.
TEST(WallGuard, PutsCentresBackAndRemovesOnlyTheMotionIntoTheFace) {
  Lattice l(kL0, 1, kRe);
  Particles p;
  p.add(Vec3(0.2, 0.5, -0.1 * kL0), Kind::Fluid, Vec3(1.0, 0, -2.0));  // through the floor
  p.add(Vec3(0.5, 0.5, 0.5), Kind::Fluid, Vec3(0, 0, -2.0));           // free
  p.add(Vec3(0.41, 0.5, 0.1), Kind::Fluid, Vec3(1.0, 0, -1.0));        // in the box, by x-min
  l.parts = p;
  l.index();
  const Box tank{Vec3::Zero(), Vec3::Ones()};
  const Box obstacle{Vec3(0.4, 0, 0), Vec3(0.6, 1, 0.3)};
  Regularise r{l, {}, {}};
  const auto st = r.run(WallGuard(tank, true, {obstacle}, 0.25), 1e-3);
  EXPECT_EQ(st.events, 2);
  EXPECT_DOUBLE_EQ(l.parts.pos[0].z(), 0.25 * kL0);
  EXPECT_EQ(l.parts.vel[0], Vec3(1.0, 0, 0));
  EXPECT_EQ(l.parts.pos[1], Vec3(0.5, 0.5, 0.5));
  EXPECT_EQ(l.parts.vel[1], Vec3(0, 0, -2.0));
  EXPECT_DOUBLE_EQ(l.parts.pos[2].x(), 0.4 - 0.25 * kL0);
  EXPECT_EQ(l.parts.vel[2], Vec3(0, 0, -1.0));
  // kinetic energy taken (2 + 0.5 per unit mass) against the potential given back by lifting
  EXPECT_NEAR(st.energy, -(0.5 * 4.0 + 0.5 * 1.0) + 9.8 * 0.35 * kL0, 1e-12);
}

// The extrapolated wall's mirror image: across the floor, through a corner (every face the
// point lies beyond), and across the nearest free face of an obstacle (not the one on the floor).
TEST(ExtrapolatedWall, GhostIsTheMirrorImageAcrossTheNearestFace) {
  const Box tank{Vec3::Zero(), Vec3::Ones()};
  const ExtrapolatedWall wall(tank, true, {Box{Vec3(0.4, 0, 0), Vec3(0.6, 1, 0.3)}});
  EXPECT_TRUE(wall.ghost(Vec3(0.2, 0.5, -0.03)).isApprox(Vec3(0.2, 0.5, 0.03)));
  EXPECT_TRUE(wall.ghost(Vec3(-0.01, 0.5, -0.03)).isApprox(Vec3(0.01, 0.5, 0.03)));
  EXPECT_TRUE(wall.ghost(Vec3(0.42, 0.5, 0.1)).isApprox(Vec3(0.38, 0.5, 0.1)));
  EXPECT_TRUE(wall.ghost(Vec3(0.5, 0.5, 0.29)).isApprox(Vec3(0.5, 0.5, 0.31)));
  // an open top is no face: a point above the rim is its own image
  EXPECT_TRUE(wall.ghost(Vec3(0.2, 0.5, 1.02)).isApprox(Vec3(0.2, 0.5, 1.02)));
}

// Under a hydrostatic pressure plus a linear field k x + q z the wall and dummy layers get the
// hydrostatic part's continuation and the linear part at their mirror image, rho g (H - z) + k x
// - q z, to rounding (the fit is first-order: a Shepard mean would lean on the water above the
// image), so the bottom layer's gradient sees the wall as more of the same water; a solid no
// fluid particle sees (the third layer, 3 spacings under the bottom one; a wall away from the
// water) gets 0.
TEST(ExtrapolatedWall, ContinuesALinearFieldIntoTheWall) {
  const double rho = 1000, h = 0.5, k = 2000, q = -3000;
  const Vec3 g(0, 0, -9.81);
  Particles p;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) {
      const double x = 0.3 + i * kL0, y = 0.3 + j * kL0;
      for (int m = 0; m < 6; ++m) p.add(Vec3(x, y, (m + 0.5) * kL0), Kind::Fluid);
      p.add(Vec3(x, y, -0.5 * kL0), Kind::Wall);
      for (int m = 1; m < 3; ++m) p.add(Vec3(x, y, -(m + 0.5) * kL0), Kind::Dummy);
    }
  p.add(Vec3(0.9, 0.9, -0.5 * kL0), Kind::Wall);  // far from the water
  Lattice l(kL0, 1, kRe);
  l.parts = p;
  l.index();
  for (std::size_t i = 0; i < l.parts.size(); ++i)
    l.parts.p[i] = l.parts.kind[i] == Kind::Fluid
                       ? rho * 9.81 * (h - l.parts.pos[i].z()) + k * l.parts.pos[i].x() + q * l.parts.pos[i].z()
                       : -1.0;
  CellList cells(Box{Vec3::Constant(-1.0), Vec3::Constant(1.0)}, l.c.w_n.re * 1.05);
  cells.bin(l.parts.pos);
  const ExtrapolatedWall wall(Box{Vec3::Zero(), Vec3::Ones()}, true, {});
  wall.assign(l.parts, l.nl, cells, l.c, {}, rho, g);
  int checked = 0;
  for (std::size_t i = 0; i < l.parts.size(); ++i) {
    const Vec3& x = l.parts.pos[i];
    if (l.parts.kind[i] == Kind::Fluid) continue;
    if (x.x() > 0.8 || x.z() < -2 * kL0) {
      EXPECT_EQ(l.parts.p[i], 0.0) << "z = " << x.z();
      continue;
    }
    // the middle of the patch, where the ghost's neighbourhood is whole in x and y
    if (std::abs(x.x() - 0.38) > 1e-9 || std::abs(x.y() - 0.38) > 1e-9) continue;
    EXPECT_NEAR(l.parts.p[i], rho * 9.81 * (h - x.z()) + k * x.x() - q * x.z(), 1e-6) << "z = " << x.z();
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

// The space potential's virtual neighbour: at the scale LevelConstants computes (scale 1), a
// particle of a flat top layer under a hydrostatic pressure with p = 0 half a spacing above the
// layer satisfies its PPE row exactly, sum_j W (p_j - p_i) = spp_scale (n0 - n_i) p_i.
TEST(SpacePotential, LatticeScalePutsTheSurfaceHalfASpacingAboveTheTopLayer) {
  Lattice l(kL0, 4, kRe, 0);  // the layer z = 0 is the top
  const double rhoG = 1000.0 * 9.8;
  for (std::size_t i = 0; i < l.parts.size(); ++i) l.parts.p[i] = rhoG * (0.5 * kL0 - l.parts.pos[i].z());
  const std::size_t i = l.centre;
  double lhs = 0;
  for (auto k = l.nl.start[i]; k < l.nl.start[i + 1]; ++k)
    lhs += l.w[std::size_t(k)] * (l.parts.p[l.nl.index[std::size_t(k)]] - l.parts.p[i]);
  const double rhs = l.c.spp_scale * (l.c.n0 - l.parts.n[i]) * l.parts.p[i];
  EXPECT_GT(lhs, 0.0);
  EXPECT_NEAR(lhs, rhs, 1e-9 * lhs);
  // a surface placed a quarter spacing higher does not satisfy it
  EXPECT_GT(std::abs(lhs - l.c.spp_scale * (l.c.n0 - l.parts.n[i]) * rhoG * 0.75 * kL0), 0.3 * lhs);
}

TEST(ResidualViscosity, LeavesALinearFieldAloneAtASurfaceWhereTheLaplacianDragsIt) {
  // The top layer of a half lattice: a one-sided neighbourhood, as at a surge front.
  Lattice lat(kL0, 3, kRe, 0);
  setField(lat, [](const Vec3& d) { return Vec3(3.0 + 40.0 * d.x() + 25.0 * d.z(), -10.0 * d.y(), 15.0 * d.z()); });
  const double nu = 1e-3;
  const ResidualViscosity visc(nu, true);  // fluid only here: walls change nothing
  const Vec3 lap = nu * ops::laplacian(lat.parts.pos, lat.parts.vel, lat.nl, lat.c, lat.centre);
  const Vec3 res = visc.accel(lat.parts, lat.nl, lat.c, lat.centre);
  EXPECT_GT(lap.norm(), 1.0);  // the Laplacian of a linear field is not zero here
  EXPECT_LT(res.norm(), 1e-9 * lap.norm());

  // A particle moving against its neighbours is slowed, about as the Laplacian slows it.
  const Vec3 kick(0.5, -0.2, 0.3);
  lat.parts.vel[lat.centre] += kick;
  const Vec3 damp = visc.accel(lat.parts, lat.nl, lat.c, lat.centre);
  const Vec3 lapKick = nu * ops::laplacian(lat.parts.pos, lat.parts.vel, lat.nl, lat.c, lat.centre) - lap;
  EXPECT_LT(damp.dot(kick), 0.0);
  EXPECT_GT(damp.norm(), 0.3 * lapKick.norm());
  EXPECT_LT(damp.norm(), 1.5 * lapKick.norm());
}

// Water over a floor (the lattice's lower half made wall): sliding along the floor, the
// Laplacian's wall terms brake it and the free-slip terms do not; moving into the floor, both
// damp it alike; the residual form takes the same wall terms.
TEST(WallSlipViscosity, BrakesNothingAlongTheWallAndDampsMotionIntoIt) {
  Lattice lat(kL0, 3, kRe);
  floorUnder(lat);
  auto move = [&](const Vec3& u) { moveFluid(lat, u); };
  auto noslip = [&] {  // the Laplacian's wall terms of (7)
    return Vec3(ops::laplacian(lat.parts.pos, lat.parts.vel, lat.nl, lat.c, lat.centre) -
                ops::laplacianAmongFluid(lat.parts, lat.parts.vel, lat.nl, lat.c, lat.centre));
  };
  auto slip = [&] { return viscosity::wallSlipTerm(lat.parts, lat.nl, lat.c, lat.centre); };

  move(Vec3(1.0, 0.0, 0.0));
  EXPECT_LT(noslip().x(), -100.0);  // 2d/(n0 lambda) sum_w w: of order 1/l0^2
  EXPECT_LT(slip().norm(), 1e-9 * noslip().norm());

  move(Vec3(0.0, 0.0, -0.5));
  EXPECT_GT(slip().z(), 50.0);  // against the motion
  EXPECT_NEAR(slip().z(), noslip().z(), 1e-9 * std::abs(noslip().z()));
  EXPECT_LT(Vec3(slip().x(), slip().y(), 0.0).norm(), 1e-9 * std::abs(slip().z()));

  // the residual form: the same wall terms added to its fluid ones (zero for a uniform field)
  const double nu = 1e-3;
  move(Vec3(1.0, 0.0, -0.5));
  const Vec3 resNoslip = ResidualViscosity(nu, true).accel(lat.parts, lat.nl, lat.c, lat.centre);
  const Vec3 resSlip = ResidualViscosity(nu, true, true).accel(lat.parts, lat.nl, lat.c, lat.centre);
  EXPECT_NEAR(resNoslip.x(), nu * noslip().x(), 1e-9 * std::abs(nu * noslip().x()));
  EXPECT_NEAR(resSlip.x(), 0.0, 1e-9 * std::abs(resNoslip.x()));
  EXPECT_NEAR(resSlip.z(), resNoslip.z(), 1e-9 * std::abs(resNoslip.z()));
}

// The approach form: a shear flow and a uniform expansion on a full neighbourhood feel nothing,
// a front stretching toward its tip (one-sided) nothing, where the Laplacian drags it; a
// particle driven into its neighbours is slowed (less than by the Laplacian along the kick),
// its neighbours take the opposite momentum; over a floor, sliding along it and leaving it are
// free, moving into it is damped.
TEST(ApproachViscosity, DampsClosingPairsAndLeavesShearAndExpansionAlone) {
  Lattice lat(kL0, 3, kRe);
  const double nu = 1e-3;
  const ApproachViscosity visc(nu, true);
  setField(lat, [](const Vec3& d) { return Vec3(50.0 * d.z(), 0.0, 0.0); });  // shear
  EXPECT_LT(visc.accel(lat.parts, lat.nl, lat.c, lat.centre).norm(), 1e-9);
  setField(lat, [](const Vec3& d) { return Vec3(30.0 * d); });  // expansion
  EXPECT_LT(visc.accel(lat.parts, lat.nl, lat.c, lat.centre).norm(), 1e-9);
  const Lattice half = stretchingFront();
  EXPECT_GT((nu * ops::laplacian(half.parts.pos, half.parts.vel, half.nl, half.c, half.centre)).norm(), 1.0);
  EXPECT_LT(visc.accel(half.parts, half.nl, half.c, half.centre).norm(), 1e-9);

  setField(lat, [](const Vec3&) { return Vec3::Zero(); });
  const Vec3 kick(0.5, -0.2, 0.3);
  lat.parts.vel[lat.centre] = kick;
  const Vec3 damp = visc.accel(lat.parts, lat.nl, lat.c, lat.centre);
  const Vec3 lapKick = nu * ops::laplacian(lat.parts.pos, lat.parts.vel, lat.nl, lat.c, lat.centre);
  EXPECT_LT(damp.dot(kick), 0.0);
  EXPECT_GT(-damp.dot(kick), 0.1 * -lapKick.dot(kick));
  EXPECT_LT(-damp.dot(kick), -lapKick.dot(kick));
  EXPECT_NEAR((neighboursTake(visc, lat) + damp).norm(), 0.0, 1e-9 * damp.norm());

  floorUnder(lat);
  auto move = [&](const Vec3& u) { moveFluid(lat, u); };
  move(Vec3(1.0, 0.0, 0.0));
  EXPECT_LT(visc.accel(lat.parts, lat.nl, lat.c, lat.centre).norm(), 1e-9);
  move(Vec3(0.0, 0.0, 0.5));
  EXPECT_LT(visc.accel(lat.parts, lat.nl, lat.c, lat.centre).norm(), 1e-9);
  move(Vec3(0.0, 0.0, -0.5));
  EXPECT_GT(visc.accel(lat.parts, lat.nl, lat.c, lat.centre).z(), 0.01);
  EXPECT_EQ(ApproachViscosity(nu, false).accel(lat.parts, lat.nl, lat.c, lat.centre), Vec3::Zero());
}

// The closing form: where every pair approaches it is the Laplacian; a shear and an expansion on
// a full neighbourhood and a front stretching toward its tip feel nothing; a kicked particle is
// slowed by the pairs it runs into, across their line too (the whole kick's direction, as the
// Laplacian, about half its amount), its neighbours taking the opposite momentum; over a floor
// moving into it is damped, leaving it is free, sliding along it is braked by the wall
// particles ahead unless the wall slips.
TEST(ClosingViscosity, IsTheLaplacianOfApproachingPairsOnly) {
  Lattice lat(kL0, 3, kRe);
  const double nu = 1e-3;
  const ClosingViscosity visc(nu, true, false);
  auto lap = [&](const auto& l) { return Vec3(nu * ops::laplacian(l.parts.pos, l.parts.vel, l.nl, l.c, l.centre)); };
  // a compression with a curvature: every pair closes (30 |r|^2 > 100 |r|^3 within re)
  setField(lat, [](const Vec3& d) { return Vec3(-30.0 * d + Vec3(100.0 * d.z() * d.z(), 0.0, 0.0)); });
  const Vec3 squeezed = visc.accel(lat.parts, lat.nl, lat.c, lat.centre);
  EXPECT_GT(lap(lat).norm(), 0.1);
  EXPECT_NEAR((squeezed - lap(lat)).norm(), 0.0, 1e-9 * lap(lat).norm());
  setField(lat, [](const Vec3& d) { return Vec3(50.0 * d.z(), 0.0, 0.0); });  // shear
  EXPECT_LT(visc.accel(lat.parts, lat.nl, lat.c, lat.centre).norm(), 1e-9);
  setField(lat, [](const Vec3& d) { return Vec3(30.0 * d); });  // expansion
  EXPECT_LT(visc.accel(lat.parts, lat.nl, lat.c, lat.centre).norm(), 1e-9);
  const Lattice half = stretchingFront();
  EXPECT_GT(lap(half).norm(), 1.0);
  EXPECT_LT(visc.accel(half.parts, half.nl, half.c, half.centre).norm(), 1e-9);

  setField(lat, [](const Vec3&) { return Vec3::Zero(); });
  const Vec3 kick(0.5, -0.2, 0.3);
  lat.parts.vel[lat.centre] = kick;
  const Vec3 damp = visc.accel(lat.parts, lat.nl, lat.c, lat.centre);
  const Vec3 lapKick = lap(lat);
  EXPECT_NEAR(damp.normalized().dot(-kick.normalized()), 1.0, 1e-9) << "along the kick, not only along pair lines";
  EXPECT_GT(damp.norm(), 0.3 * lapKick.norm());
  EXPECT_LT(damp.norm(), 0.5 * lapKick.norm());
  EXPECT_NEAR((neighboursTake(visc, lat) + damp).norm(), 0.0, 1e-9 * damp.norm());

  floorUnder(lat);
  auto move = [&](const Vec3& u) { moveFluid(lat, u); };
  const ClosingViscosity slip(nu, true, true);
  move(Vec3(1.0, 0.0, 0.0));
  EXPECT_LT(visc.accel(lat.parts, lat.nl, lat.c, lat.centre).x(), -0.01) << "no-slip: the wall ahead brakes";
  EXPECT_LT(slip.accel(lat.parts, lat.nl, lat.c, lat.centre).norm(), 1e-9);
  move(Vec3(0.0, 0.0, 0.5));
  EXPECT_LT(visc.accel(lat.parts, lat.nl, lat.c, lat.centre).norm(), 1e-9);
  move(Vec3(0.0, 0.0, -0.5));
  EXPECT_GT(visc.accel(lat.parts, lat.nl, lat.c, lat.centre).z(), 0.01);
  EXPECT_NEAR(slip.accel(lat.parts, lat.nl, lat.c, lat.centre).z(),
              visc.accel(lat.parts, lat.nl, lat.c, lat.centre).z(), 1e-9);
  EXPECT_EQ(ClosingViscosity(nu, false, false).accel(lat.parts, lat.nl, lat.c, lat.centre), Vec3::Zero());
}
