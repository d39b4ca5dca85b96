// OpenFOAM output readers: probes with a restart (two start-time directories), alpha height
// columns, volFieldValue, the interFoam log, and a whole case with parts missing.
#include <gtest/gtest.h>

#include "foam_table_reader.hpp"
#include "input_error.hpp"
#include "test_fixtures.hpp"
#include "vof_case_reader.hpp"

using namespace overmps::compare;
using namespace overmps::compare::testing;

namespace {
std::string probesHeader() {
  return "# Probe 0 (0.8245 0.471 0.021)\n# Probe 1 (0.8245 0.471 0.061)\n"
         "#       Probe             0             1\n#        Time\n";
}
}  // namespace

TEST(FoamProbes, LocationsAndRows) {
  TempDir d;
  writeFile(d / "p", probesHeader() + "0.001 1.5 2.5\n0.002 3 4\n");
  auto t = readFoamTable(d / "p");
  auto loc = probeLocations(t);
  ASSERT_EQ(loc.size(), 2u);
  EXPECT_DOUBLE_EQ(loc[1][2], 0.061);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.rows[1][2], 4);
}

TEST(FoamProbes, RestartDirectoriesAreMergedLaterOverriding) {
  TempDir d;
  auto pp = d / "case" / "postProcessing" / "probes";
  writeFile(pp / "0" / "p", probesHeader() + "0.1 1 1\n0.2 2 2\n0.3 3 3\n0.4 4 4\n");
  // restart from 0.25: 0.3 and 0.4 are overridden; note "0.25" sorts after "0" but the
  // numeric order matters ("0.25" < "1")
  writeFile(pp / "0.25" / "p", probesHeader() + "0.3 30 30\n0.5 50 50\n");
  writeFile(pp / "1" / "p", probesHeader() + "1.0 100 100\n");
  auto t = readMergedFoamTable(pp, "p");
  ASSERT_EQ(t.rows.size(), 5u);
  EXPECT_DOUBLE_EQ(t.rows[0][0], 0.1);
  EXPECT_DOUBLE_EQ(t.rows[1][0], 0.2);
  EXPECT_DOUBLE_EQ(t.rows[2][0], 0.3);
  EXPECT_DOUBLE_EQ(t.rows[2][1], 30);  // from the restart directory
  EXPECT_DOUBLE_EQ(t.rows[3][0], 0.5);
  EXPECT_DOUBLE_EQ(t.rows[4][1], 100);
}

TEST(FoamProbes, BadNumberNamesLine) {
  TempDir d;
  writeFile(d / "p", probesHeader() + "0.001 1.5 2.5\n0.002 x 4\n");
  const auto e = inputErrorOf([&] { readFoamTable(d / "p"); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 6);
}

TEST(FoamCase, ReadsHeightsVolumeLogAndSurfaces) {
  TempDir d;
  auto c = d / "case";
  auto pp = c / "postProcessing";
  writeFile(pp / "probes" / "0" / "p", probesHeader() + "0.001 1 2\n0.002 1000 2000\n");
  // H2: 5 probes at z = 0.1, 0.3, ... 0.9 (dz = 0.2): alpha 1 1 0.5 0 0 -> h = 2.5 * 0.2 = 0.5
  std::string hh;
  for (int i = 0; i < 5; ++i)
    hh += "# Probe " + std::to_string(i) + " (0.992 0.5 " + std::to_string(0.1 + 0.2 * i) + ")\n";
  hh += "#  Probe 0 1 2 3 4\n#  Time\n";
  writeFile(pp / "heightH2" / "0" / "alpha.water", hh + "0.001 1 1 0.5 0 0\n0.002 1 1 1 1 0\n");
  writeFile(
      pp / "waterVolume" / "0" / "volFieldValue.dat",
      "# Region : all\n# Cells : 10\n# Volume : 3.2\n# Time volIntegrate(alpha.water)\n0.00012 0.6754\n0.5 0.6750\n");
  writeFile(pp / "freeSurface" / "0.56" / "freeSurface.vtp", "");
  writeFile(pp / "freeSurface" / "0.54" / "freeSurface.vtp", "");
  writeFile(c / "log.interFoam",
            "Time = 0.001\n\nExecutionTime = 1.5 s  ClockTime = 2 s\n\nTime = 0.002\n"
            "ExecutionTime = 3.25 s  ClockTime = 4 s\n\nEnd\n");
  auto v = readVofCase(c);
  ASSERT_EQ(v.pressure.size(), 2u);
  EXPECT_DOUBLE_EQ(v.pressure.at("P2").v[1], 2000);
  ASSERT_EQ(v.height.count("H2"), 1u);
  EXPECT_NEAR(v.height.at("H2").v[0], 0.5, 1e-12);
  EXPECT_NEAR(v.height.at("H2").v[1], 0.8, 1e-12);
  EXPECT_EQ(v.height.count("H1"), 0u);
  ASSERT_TRUE(v.water_volume.has_value());
  EXPECT_DOUBLE_EQ(v.water_volume->v.back(), 0.6750);
  EXPECT_DOUBLE_EQ(*v.wall_time_s, 4);
  EXPECT_DOUBLE_EQ(*v.execution_time_s, 3.25);
  EXPECT_DOUBLE_EQ(*v.end_time, 0.002);
  ASSERT_EQ(v.surfaces.size(), 2u);
  EXPECT_DOUBLE_EQ(nearestSurface(v, 0.561)->first, 0.56);
  // H1, H3, H4 missing are reported, not fatal
  int missing_heights = 0;
  for (const auto& m : v.missing) missing_heights += m.find("heightH") != std::string::npos;
  EXPECT_EQ(missing_heights, 3);
}

TEST(FoamCase, EmptyCaseReportsEverythingMissingAndAbsentDirThrows) {
  TempDir d;
  std::filesystem::create_directories(d / "empty");
  auto v = readVofCase(d / "empty");
  EXPECT_TRUE(v.pressure.empty());
  EXPECT_GE(v.missing.size(), 7u);  // probes, 4 heights, surface, volume, log
  EXPECT_THROW(readVofCase(d / "nope"), InputError);
}

// solverInfo (what v1912's function object writes, as in foamCases/damBreakObstacle): the steps,
// the last time and the first p_rgh solve's iterations, a restart's file overriding the times
// it covers; the cell count from polyMesh/owner's note; the log still gives the wall time.
TEST(FoamCase, ReadsSolverInfoAndTheMeshCells) {
  TempDir d;
  auto c = d / "case";
  const std::string head =
      "# Solver information\n# Time          \tp_rgh_solver    \tp_rgh_initial   \t"
      "p_rgh_final     \tp_rgh_iters     \tp_rgh_converged \n";
  writeFile(c / "postProcessing/solverInfo/0/solverInfo.dat",
            head +
                "0.00011999      \tGAMG\t1.0e+00\t1.7e-03\t1\ttrue\n"
                "0.000263965     \tGAMG\t1.5e-04\t4.2e-06\t2\ttrue\n"
                "0.000436705     \tGAMG\t9.1e-05\t1.6e-06\t9\ttrue\n");
  writeFile(c / "postProcessing/solverInfo/0.0004/solverInfo.dat",
            head + "0.0004\tGAMG\t1.0e-04\t1.0e-06\t4\ttrue\n0.0005\tGAMG\t1.0e-04\t1.0e-06\t3\tfalse\n");
  writeFile(c / "constant/polyMesh/owner",
            "FoamFile\n{\n    version     2.0;\n    format      binary;\n    class       labelList;\n"
            "    note        \"nPoints:35876  nCells:32284  nFaces:100336  nInternalFaces:93368\";\n"
            "    location    \"constant/polyMesh\";\n    object      owner;\n}\n100336\n(\x01\x02)\n");
  writeFile(c / "log.interFoam", "Time = 0.0005\nExecutionTime = 3.25 s  ClockTime = 4 s\nTime = 0.0006\nEnd\n");
  auto v = readVofCase(c);
  ASSERT_TRUE(v.steps.has_value());
  EXPECT_EQ(*v.steps, 4);  // 0.00012, 0.00026 of the first file; 0.0004, 0.0005 of the restart
  EXPECT_DOUBLE_EQ(*v.end_time, 0.0005);
  EXPECT_DOUBLE_EQ(*v.p_rgh_iterations_mean, (1 + 2 + 4 + 3) / 4.0);
  EXPECT_EQ(*v.p_rgh_iterations_max, 4);
  ASSERT_TRUE(v.cells.has_value());
  EXPECT_EQ(*v.cells, 32284);
  EXPECT_DOUBLE_EQ(*v.wall_time_s, 4);
  for (const auto& m : v.missing) EXPECT_EQ(m.find("solverInfo"), std::string::npos) << m;

  writeFile(c / "postProcessing/solverInfo/0.0004/solverInfo.dat", head + "0.0004\tGAMG\t1.0e-04\t1.0e-06\n");
  const auto e = inputErrorOf([&] { readVofCase(c); });  // a row without p_rgh_iters
  ASSERT_TRUE(e);
  EXPECT_NE(std::string(e->what()).find("solverInfo.dat:3"), std::string::npos) << e->what();
}
