// Kernel (3) and the operators (5)-(8) on analytic fields, in the interior of a cubic lattice.
#include <gtest/gtest.h>

#include "operators/Operators.hpp"
#include "pressure/PressureGradient.hpp"
#include "support/lattice.hpp"

using namespace overmps;

namespace {
/// The lattice of every test here: 0.02 m, 9 x 9 x 9, re = 2.1 l0, off the origin so that the
/// fields' values are not trivial.
struct Lattice : support::Lattice {
  Lattice() : support::Lattice(0.02, 4, 2.1, 100, Vec3(0.3, -0.2, 0.1)) {}
};

/// The conservative gradient (5) of the correction step, as the solver computes it.
Vec3 conservativeGradient(const Lattice& lat, const std::vector<double>& p, std::size_t i) {
  Particles parts = lat.parts;
  parts.p = p;
  PressureGradient g(Gradient::Conservative, false, 0.2);
  return g.at(parts, lat.nl, lat.c, lat.w.data() + lat.nl.start[i], i);
}
}  // namespace

TEST(Kernel, MatchesEquation3) {
  Kernel w{0.1};
  EXPECT_DOUBLE_EQ(w(0.0), 1.0 / 0.15 - 1.0);
  EXPECT_NEAR(w(0.05), 0.1 / (0.85 * 0.05 + 0.015) - 1.0, 1e-15);
  EXPECT_NEAR(w(0.1 - 1e-12), 0.0, 1e-9);  // continuous at re
  EXPECT_EQ(w(0.1), 0.0);
  EXPECT_EQ(w(0.2), 0.0);
  EXPECT_GT(w(0.02), w(0.03));  // decreasing
}

TEST(LevelConstants, NumberDensityOfTheLatticeCentreIsN0) {
  Lattice lat;
  EXPECT_NEAR(ops::numberDensity(lat.parts.pos, lat.nl, lat.c.w_n, lat.centre), lat.c.n0, 1e-12);
  // lambda lies between the nearest (l0^2) and the farthest (re^2) squared distances.
  EXPECT_GT(lat.c.lambda, 0.02 * 0.02);
  EXPECT_LT(lat.c.lambda, std::pow(2.1 * 0.02, 2));
  EXPECT_GT(lat.c.f0, 0.5);
}

TEST(Operators, GradientOfALinearFieldIsExact) {
  Lattice lat;
  const Vec3 a(3.0, -1.5, 0.25);
  std::vector<double> p;
  for (const auto& x : lat.parts.pos) p.push_back(10.0 + a.dot(x));
  const auto i = lat.centre;
  const Vec3 g = conservativeGradient(lat, p, i);
  EXPECT_LT((g - a).norm(), 1e-9 * a.norm());
}

TEST(Operators, ConservativeGradientSeesTheOwnPressureWhereTheNeighbourhoodIsCut) {
  // (5) at the centre of a full lattice does not depend on p_i; on a cut lattice it does.
  Lattice lat;
  std::vector<double> p(lat.parts.size(), 1.0);
  const Vec3 g = conservativeGradient(lat, p, lat.centre);
  EXPECT_LT(g.norm(), 1e-9);
  const std::size_t corner = 0;  // a lattice corner: neighbours on one side only
  const Vec3 gc = conservativeGradient(lat, p, corner);
  EXPECT_GT(gc.norm(), 1.0);
}

TEST(Operators, LaplacianOfAQuadraticIsExact) {
  Lattice lat;
  // phi = x^2 + 2 y^2 - z^2 + x y: Laplacian 2 + 4 - 2 = 4.
  std::vector<double> phi;
  for (const auto& x : lat.parts.pos) phi.push_back(x.x() * x.x() + 2 * x.y() * x.y() - x.z() * x.z() + x.x() * x.y());
  // The lattice's isotropy makes (7) exact only for the radially symmetric part; test it on
  // |x|^2, for which (7) with lambda of (8) gives 2d exactly, and on the full field loosely.
  std::vector<double> r2;
  for (const auto& x : lat.parts.pos) r2.push_back((x - lat.parts.pos[lat.centre]).squaredNorm() + 0.5);
  EXPECT_NEAR(ops::laplacian(lat.parts.pos, r2, lat.nl, lat.c, lat.centre), 6.0, 1e-9);
  EXPECT_NEAR(ops::laplacian(lat.parts.pos, phi, lat.nl, lat.c, lat.centre), 4.0, 1e-9);
}

TEST(Operators, DivergenceOfALinearVelocityIsExact) {
  Lattice lat;
  Eigen::Matrix3d A;
  A << 1.0, 0.5, -0.2, 0.3, 2.0, 0.1, 0.0, -0.4, -1.0;  // trace 2
  std::vector<Vec3> v;
  for (const auto& x : lat.parts.pos) v.push_back(A * x + Vec3(0.1, 0.2, 0.3));
  EXPECT_NEAR(ops::divergence(lat.parts.pos, v, lat.nl, lat.c, lat.centre), 2.0, 1e-9);
}

TEST(Operators, LaplacianOfAVectorFieldActsPerComponent) {
  Lattice lat;
  std::vector<Vec3> v;
  for (const auto& x : lat.parts.pos) {
    const Vec3 d = x - lat.parts.pos[lat.centre];
    v.push_back(Vec3(d.squaredNorm(), 2 * d.squaredNorm(), 1.0));
  }
  const Vec3 l = ops::laplacian(lat.parts.pos, v, lat.nl, lat.c, lat.centre);
  EXPECT_NEAR(l.x(), 6.0, 1e-9);
  EXPECT_NEAR(l.y(), 12.0, 1e-9);
  EXPECT_NEAR(l.z(), 0.0, 1e-9);
}
