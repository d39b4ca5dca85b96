// Particle generation: fluid blocks, wall and dummy layers, obstacles, open top.
#include <gtest/gtest.h>

#include "geometry/ParticleGenerator.hpp"

using namespace overmps;

TEST(ParticleGenerator, FillsTheBlockAndLinesTheTank) {
  GeometrySpec g;
  g.tank = {Vec3::Zero(), Vec3(0.4, 0.2, 0.3)};
  g.fluid = {{Vec3::Zero(), Vec3(0.4, 0.2, 0.1)}};
  g.spacing = 0.05;
  g.wall_layers = 3;
  const auto p = generateParticles(g);
  EXPECT_EQ(p.count(Kind::Fluid), 8u * 4 * 2);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& x = p.pos[i];
    EXPECT_LT(x.z(), 0.3) << "open top: nothing at or above the rim";
    if (p.kind[i] == Kind::Fluid)
      EXPECT_TRUE(g.tank.containsOpen(x));
    else
      EXPECT_FALSE(g.tank.containsOpen(x));
    if (p.kind[i] == Kind::Dummy) {
      ASSERT_GE(p.wall_ref[i], 0);
      EXPECT_EQ(p.kind[p.wall_ref[i]], Kind::Wall);
      EXPECT_LE((p.pos[p.wall_ref[i]] - x).norm(), 2.0 * g.spacing * std::sqrt(3.0) + 1e-12);
    }
  }
  // Floor: (8+6) x (4+6) lattice points per layer, three layers.
  std::size_t below = 0;
  for (std::size_t i = 0; i < p.size(); ++i) below += p.pos[i].z() < 0;
  EXPECT_EQ(below, 3u * 14 * 10);
}

TEST(ParticleGenerator, AnObstacleIsSolidWithAWallSkin) {
  GeometrySpec g;
  g.tank = {Vec3::Zero(), Vec3(1.0, 0.5, 0.5)};
  g.obstacles = {{Vec3(0.4, 0.1, 0.0), Vec3(0.6, 0.4, 0.2)}};
  g.fluid = {{Vec3(0.0, 0.0, 0.0), Vec3(0.3, 0.5, 0.3)}};
  g.spacing = 0.05;
  const auto p = generateParticles(g);
  std::size_t inBox = 0, wallsInBox = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!g.obstacles[0].containsOpen(p.pos[i])) continue;
    ++inBox;
    EXPECT_NE(p.kind[i], Kind::Fluid);
    wallsInBox += p.kind[i] == Kind::Wall;
  }
  EXPECT_EQ(inBox, 4u * 6 * 4);
  // The skin facing the fluid (sides and top) is wall; the 2 x 4 x 3 core below it dummy.
  EXPECT_EQ(wallsInBox, 4u * 6 * 4 - 2 * 4 * 3);
}

// numerics.obstacle_walls=faces: a box whose faces fall between the tank lattice's mid-planes
// gets its wall layer half a (per-axis) spacing inside every face the fluid can touch, whereas
// the tank's lattice would put it 0.7 spacings inside the x = 0.61 face and 0.1 under the top.
TEST(ParticleGenerator, ObstacleFacesHaveTheirWallHalfASpacingInside) {
  GeometrySpec g;
  g.tank = {Vec3::Zero(), Vec3(1.0, 0.5, 0.5)};
  const Box box{Vec3(0.4, 0.1, 0.0), Vec3(0.61, 0.4, 0.23)};
  g.obstacles = {box};
  g.fluid = {{Vec3(0.7, 0.0, 0.0), Vec3(1.0, 0.5, 0.3)}};
  g.spacing = 0.05;
  g.obstacle_faces = true;
  const auto p = generateParticles(g);
  const Vec3 h(0.21 / 4, 0.3 / 6, 0.23 / 5);  // size over round(size / spacing) layers
  std::size_t walls = 0, dummies = 0;
  double frontGap = INFINITY, topGap = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.pos[i];
    if (!box.containsOpen(x)) continue;
    ASSERT_NE(p.kind[i], Kind::Fluid);
    // On the box's own lattice: min + (k + 1/2) h_a in every axis.
    for (int a = 0; a < 3; ++a) {
      const double k = (x[a] - box.min[a]) / h[a] - 0.5;
      EXPECT_NEAR(k, std::round(k), 1e-9) << "axis " << a;
    }
    if (p.kind[i] == Kind::Wall) {
      ++walls;
      frontGap = std::min(frontGap, box.max.x() - x.x());
      topGap = std::min(topGap, box.max.z() - x.z());
    } else {
      ++dummies;
      ASSERT_GE(p.wall_ref[i], 0);
      EXPECT_EQ(p.kind[p.wall_ref[i]], Kind::Wall);
      EXPECT_TRUE(box.containsOpen(p.pos[p.wall_ref[i]])) << "a dummy takes its own box's wall pressure";
    }
  }
  EXPECT_NEAR(frontGap, 0.5 * h.x(), 1e-12);
  EXPECT_NEAR(topGap, 0.5 * h.z(), 1e-12);
  // 4 x 6 x 5 points; the core more than 3 layers from the sides and the top (none: the box
  // is 4 wide) is empty, and the skin of the sides and top is wall: all but the 2 x 4 x 4 below.
  EXPECT_EQ(walls + dummies, 4u * 6 * 5);
  EXPECT_EQ(walls, 4u * 6 * 5 - 2 * 4 * 4);
  // Nothing of the tank's lattice is left in the box, and its outside is unchanged.
  GeometrySpec lattice = g;
  lattice.obstacle_faces = false;
  const auto q = generateParticles(lattice);
  std::size_t outside = 0, outsideLattice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) outside += !box.containsOpen(p.pos[i]);
  for (std::size_t i = 0; i < q.size(); ++i) outsideLattice += !box.containsOpen(q.pos[i]);
  EXPECT_EQ(outside, outsideLattice);
  EXPECT_EQ(p.count(Kind::Fluid), q.count(Kind::Fluid));
}
