// The gnuplot plotter: the Pareto front of the run-time plots (what bench/run-vs-error's own
// plot drew before it went through overmps-compare).
#include <gtest/gtest.h>

#include "gnuplot_plotter.hpp"
#include "test_fixtures.hpp"

using namespace overmps::compare;
using namespace overmps::compare::testing;

// |P1 error| against wall time: ovl 100 s 82 %, vof-0.04 200 s 25 %, vof-0.02 800 s 20 %;
// uni-0.02 at 400 s, 78 %, is beaten in both by vof-0.04.
TEST(Plotter, ParetoFrontKeepsThePointsNoneBeatsInBoth) {
  const std::vector<GnuplotPlotter::Point> pts{
      {"uni-0.02", 400, 0.78}, {"ovl-0.04+0.02-small", 100, 0.82}, {"vof-0.02", 800, 0.20}, {"vof-0.04", 200, 0.25}};
  const auto front = GnuplotPlotter::paretoFront(pts);
  ASSERT_EQ(front.size(), 3u);
  EXPECT_EQ(front[0].label, "ovl-0.04+0.02-small");
  EXPECT_EQ(front[1].label, "vof-0.04");
  EXPECT_EQ(front[2].label, "vof-0.02");
  EXPECT_TRUE(GnuplotPlotter::paretoFront({}).empty());
}

TEST(Plotter, ScatterWritesItsFrontBesideItsPoints) {
  TempDir d;
  GnuplotPlotter gp(d.path());
  EXPECT_EQ(gp.scatter("rt", "t", "x", "y", {{"a", 1, 2}, {"b", 2, 1}, {"c", 3, 3}}, true), "rt.png");
  const std::string front = support::slurp(d / "rt-front.dat");
  EXPECT_NE(front.find("1 2 \"a\""), std::string::npos) << front;
  EXPECT_NE(front.find("2 1 \"b\""), std::string::npos) << front;
  EXPECT_EQ(front.find("\"c\""), std::string::npos) << front;
  EXPECT_NE(support::slurp(d / "rt.gp").find("rt-front.dat"), std::string::npos);
}
