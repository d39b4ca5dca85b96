// Surface detection (10)-(11) on a resting block of particles in free space.
#include <gtest/gtest.h>

#include "neighbors/CellList.hpp"
#include "operators/Operators.hpp"
#include "surface/AsymmetrySurfaceDetector.hpp"

using namespace overmps;

TEST(AsymmetrySurfaceDetector, FindsTheOuterLayerOfABlockAndNothingElse) {
  const double l0 = 0.02;
  const int m = 10;
  Particles parts;
  std::vector<std::uint8_t> outer;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        parts.add(Vec3(i, j, k) * l0, Kind::Fluid);
        outer.push_back(i == 0 || j == 0 || k == 0 || i == m - 1 || j == m - 1 || k == m - 1);
      }
  const auto c = LevelConstants::make(l0, 2.1, 2.1);
  CellList cl(Box{Vec3::Constant(-0.1), Vec3::Constant(0.3)}, 2.1 * l0);
  cl.bin(parts.pos);
  std::vector<std::uint8_t> rows(parts.size(), 1);
  NeighborList nl;
  cl.build(parts.pos, rows, nl);
  for (std::size_t i = 0; i < parts.size(); ++i) parts.n[i] = ops::numberDensity(parts.pos, nl, c.w_n, i);
  AsymmetrySurfaceDetector det(0.9, 0.8);
  det.detect(parts, nl, c, rows);
  int wrong = 0, found = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    wrong += parts.surface[i] != outer[i];
    found += parts.surface[i];
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(found, m * m * m - (m - 2) * (m - 2) * (m - 2));
}

TEST(AsymmetrySurfaceDetector, AnIsolatedParticleIsOnTheSurface) {
  Particles parts;
  parts.add(Vec3::Zero(), Kind::Fluid);
  parts.add(Vec3(0.02, 0, 0), Kind::Fluid);
  const auto c = LevelConstants::make(0.02, 2.1, 2.1);
  CellList cl(Box{Vec3::Constant(-0.1), Vec3::Constant(0.1)}, 2.1 * 0.02);
  cl.bin(parts.pos);
  std::vector<std::uint8_t> rows(parts.size(), 1);
  NeighborList nl;
  cl.build(parts.pos, rows, nl);
  for (std::size_t i = 0; i < parts.size(); ++i) parts.n[i] = ops::numberDensity(parts.pos, nl, c.w_n, i);
  AsymmetrySurfaceDetector(0.9, 0.8).detect(parts, nl, c, rows);
  EXPECT_TRUE(parts.surface[0]);
  EXPECT_TRUE(parts.surface[1]);
}
