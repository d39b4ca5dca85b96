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
