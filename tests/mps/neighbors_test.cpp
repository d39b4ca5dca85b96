// The cell-linked list against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "neighbors/CellList.hpp"

using namespace overmps;

namespace {
std::vector<std::int32_t> sortedRow(const NeighborList& nl, std::size_t i) {
  auto r = nl.of(i);
  std::vector<std::int32_t> v(r.begin(), r.end());
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

class CellListDivisions : public ::testing::TestWithParam<int> {};

TEST_P(CellListDivisions, EqualsBruteForceOnRandomParticles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> pos;
  for (int i = 0; i < 3000; ++i) pos.emplace_back(u(rng), 0.5 * u(rng), 0.7 * u(rng));
  // A few particles outside the box (splashes) must still be found.
  pos.emplace_back(1.2, 0.2, 0.3);
  pos.emplace_back(-0.1, -0.05, 0.9);
  std::vector<std::uint8_t> need(pos.size());
  for (std::size_t i = 0; i < need.size(); ++i) need[i] = i % 3 != 0;
  const double rc = 0.07;
  CellList cl(Box{Vec3::Zero(), Vec3(1.0, 0.5, 0.7)}, rc, GetParam());
  cl.bin(pos);
  NeighborList fast, slow;
  cl.build(pos, need, fast);
  bruteForceNeighbors(pos, need, rc, slow);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    ASSERT_EQ(sortedRow(fast, i), sortedRow(slow, i)) << "particle " << i;
    pairs += fast.of(i).size();
  }
  EXPECT_GT(pairs, 10000u);    // the test exercises real neighbourhoods
  EXPECT_TRUE(fast.empty(0));  // need[0] == 0: no row
}

// Walls within the cut-off of some fluid particle must all be marked (a superset is allowed).
TEST_P(CellListDivisions, MarkNearSeedsCoversEveryCandidateWithinTheCutoff) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> pos;
  std::vector<std::uint8_t> seed, candidate;
  for (int i = 0; i < 4000; ++i) {
    pos.emplace_back(u(rng), u(rng), u(rng));
    seed.push_back(i % 50 == 0);  // sparse seeds: most candidates are far from all of them
    candidate.push_back(i % 50 != 0);
  }
  const double rc = 0.06;
  CellList cl(Box{Vec3::Zero(), Vec3::Ones()}, rc, GetParam());
  cl.bin(pos);
  std::vector<std::uint8_t> need(pos.size(), 0);
  cl.markNearSeeds(seed, candidate, need);
  std::size_t near = 0, marked = 0;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    marked += need[i];
    if (!candidate[i]) {
      EXPECT_FALSE(need[i]) << i;
      continue;
    }
    bool within = false;
    for (std::size_t j = 0; j < pos.size(); ++j) within = within || (seed[j] && (pos[j] - pos[i]).norm() < rc);
    near += within;
    if (within) {
      EXPECT_TRUE(need[i]) << "candidate " << i << " is within the cut-off of a seed";
    }
  }
  EXPECT_GT(near, 100u);
  EXPECT_LT(marked, pos.size() - pos.size() / 50);  // far candidates stay unmarked
}

INSTANTIATE_TEST_SUITE_P(CellsPerCutoff, CellListDivisions, ::testing::Values(1, 2, 3));

TEST(CellList, ForEachWithinFindsExactlyTheParticlesInRange) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> pos;
  for (int i = 0; i < 2000; ++i) pos.emplace_back(u(rng), u(rng), u(rng));
  CellList cl(Box{Vec3::Zero(), Vec3::Ones()}, 0.1);
  cl.bin(pos);
  const Vec3 x(0.5, 0.02, 0.97);
  // Within the cut-off, and beyond it (a search radius of 2.5 cut-offs).
  for (const double r : {0.08, 0.25}) {
    std::vector<std::int32_t> found, expect;
    cl.forEachWithin(pos, x, r, [&](std::int32_t j) { found.push_back(j); });
    for (std::size_t j = 0; j < pos.size(); ++j)
      if ((pos[j] - x).norm() < r) expect.push_back(std::int32_t(j));
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, expect) << "r = " << r;
    EXPECT_FALSE(expect.empty());
  }
}
