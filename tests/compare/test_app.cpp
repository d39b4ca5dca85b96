// The overmps-compare executable end to end on a small synthetic MPS run, VOF case and
// experiment file: metrics.json, report.md, exit codes 0 / 1 / 2.
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "html_report.hpp"
#include "test_fixtures.hpp"

using namespace overmps::compare::testing;
using overmps::compare::base64;
using support::slurp;
namespace fs = std::filesystem;

namespace {

double pulse(double t, double a, double t0) { return a * std::exp(-0.5 * std::pow((t - t0) / 0.01, 2)); }
double rise(double t, double t0, double h) { return t < t0 ? 0.0 : h * std::min(1.0, (t - t0) / 0.2); }

struct Fixture {
  TempDir d;
  fs::path run, vof, exp;
  Fixture() {
    run = d / "mps-run";
    vof = d / "foam";
    exp = d / "exp.dat";
    // MPS: P1 peaks 8000 Pa at 0.44 s, H2 rises at 0.40 s to 0.30 m; uneven dt
    std::ostringstream csv;
    csv << "time,P1,H2\n";
    double t = 0;
    for (int k = 0; t <= 1.0; ++k, t += (k % 3 ? 0.8e-3 : 1.1e-3))
      csv << t << "," << pulse(t, 8000, 0.44) << "," << rise(t, 0.40, 0.30) << "\n";
    std::vector<FixtureParticle> frame;
    // fine free-surface particles at z = 0.30 inside the overlap region x < 1.5, coarse ones
    // at z = 0.32 outside; the VOF surface is the plane z = 0.25
    for (int i = 0; i < 30; ++i)
      for (int j = 0; j < 10; ++j) {
        double x = 0.05 + 0.1 * i, y = 0.05 + 0.1 * j;
        if (x < 1.5)
          frame.push_back({{x, y, 0.30}, 0, 1, 1});
        else
          frame.push_back({{x, y, 0.32}, 0, 1, 0});
        frame.push_back({{x, y, 0.10}, 0, 0, x < 1.5 ? 1 : 0});
        if (x < 1.5) frame.push_back({{x, y, 0.31}, 0, 1, 0});  // coarse in the overlap: ignored
        frame.push_back({{x, y, -0.02}, 1, 0, 0});
      }
    writeMpsRun(run, csv.str(),
                R"({"status": "completed", "end_time": 1.0, "steps": 1000, "wall_time_s": 12.5,
                      "particles": {"fluid": 900, "wall": 300, "dummy": 0, "total": 1200},
                      "ppe_iterations": {"mean": 20, "max": 40}, "fluid_volume": {"initial": 0.6754, "final": 0.6754},
                      "scene": {"name": "synthetic-ov", "resolution": {"spacing": 0.04},
                        "geometry": {"tank": {"min": [0,0,0], "max": [3.22,1,1]}, "obstacles": []},
                        "overlap": {"spacing": 0.02, "region": {"min": [0,0,0], "max": [1.5,1,1]}}}})",
                {{0.5, frame}, {0.56, frame}});
    // VOF: P1 peaks 9000 Pa at 0.43 s; H2 from alpha columns (10 probes, dz 0.1), 0.2 m
    std::ostringstream p, h;
    p << "# Probe 0 (0.8245 0.471 0.021)\n# Probe 1 (0.8245 0.471 0.061)\n#  Probe 0 1\n#  Time\n";
    for (int i = 0; i < 10; ++i) h << "# Probe " << i << " (0.992 0.5 " << 0.05 + 0.1 * i << ")\n";
    h << "#  Probe 0 1 2 3 4 5 6 7 8 9\n#  Time\n";
    for (int k = 1; k <= 1000; ++k) {
      double tt = k * 1e-3;
      p << tt << " " << pulse(tt, 9000, 0.43) << " " << 0.5 * pulse(tt, 9000, 0.43) << "\n";
      h << tt;
      for (int i = 0; i < 10; ++i) h << " " << (tt > 0.4 && i < 2 ? 1 : 0);
      h << "\n";
    }
    writeFile(vof / "postProcessing/probes/0/p", p.str());
    writeFile(vof / "postProcessing/heightH2/0/alpha.water", h.str());
    writeFile(vof / "log.interFoam", "Time = 1\nExecutionTime = 80 s  ClockTime = 90 s\nEnd\n");
    writePlane(vof / "postProcessing/freeSurface/0.56/freeSurface.vtp", 0.25, -0.1, 3.4, -0.1, 1.1, 20);
    // experiment: P1 peaks 10000 Pa at 0.42 s; H2 (column 11) 0.25 m after 0.38 s
    std::ostringstream e;
    e << "Time (s) P1 (Pa) P2 (Pa) P3 (Pa) P4 (Pa) P5 (Pa) P6 (Pa) P7 (Pa) P8 (Pa) H1 (m) H2 (m) H3 (m) H4 (m)\n";
    t = 2e-5;
    for (int k = 0; t <= 1.2; ++k, t += (k % 4 ? 1.007e-3 : 0.981e-3)) {
      e << t << " " << pulse(t, 10000, 0.42);
      for (int c = 0; c < 7; ++c) e << " 0";
      e << " 0.01 " << rise(t, 0.38, 0.25) << " 0.02 0.55\n";
    }
    writeFile(exp, e.str());
  }
  int runTool(const std::string& args, std::string* out = nullptr) {
    const int rc = support::runCommand(std::string(OVERMPS_COMPARE_EXE) + " " + args, d / "stdout.txt");
    if (out) *out = slurp(d / "stdout.txt");
    return rc;
  }
  std::string common() const {
    return "--mps " + run.string() + ":ov --vof " + vof.string() + " --exp " + exp.string();
  }
};

nlohmann::json load(const fs::path& f) { return nlohmann::json::parse(slurp(f)); }

}  // namespace

TEST(App, WritesMetricsReportAndPlots) {
  Fixture f;
  std::string out;
  int rc = f.runTool(f.common() + " --out " + (f.d / "rep").string(), &out);
  ASSERT_EQ(rc, 0) << out;
  auto m = load(f.d / "rep" / "metrics.json");
  const auto& r = m["runs"]["ov"];
  EXPECT_NEAR(r["P1"]["peak"].get<double>(), 8000, 5);
  EXPECT_NEAR(r["P1"]["vs_exp"]["peak_rel_error"].get<double>(), 0.2, 1e-3);
  EXPECT_NEAR(r["P1"]["vs_exp"]["peak_time_error"].get<double>(), 0.02, 1.2e-3);
  EXPECT_NEAR(r["P1"]["vs_vof"]["peak_time_error"].get<double>(), 0.01, 1.2e-3);
  EXPECT_NEAR(m["vof"]["P1"]["vs_exp"]["peak_rel_error"].get<double>(), 0.1, 1e-3);
  EXPECT_NEAR(m["vof"]["H2"]["max"].get<double>(), 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(m["vof"]["wall_time_s"].get<double>(), 90);
  EXPECT_NEAR(r["H2"]["arrival_time"].get<double>(), 0.40 + 0.2 * 0.01 / 0.3, 2e-3);
  EXPECT_GT(r["H2"]["vs_exp"]["nmae"].get<double>(), 0.0);
  // free surface: fine particles at 0.30 inside the overlap, coarse at 0.32 outside,
  // surface at 0.25 -> overlap mean 0.05, whole: 150 at 0.05 + 150 at 0.07 -> mean 0.06
  const auto& s = r["surface"]["0.56"];
  EXPECT_DOUBLE_EQ(s["frame_time"].get<double>(), 0.56);
  EXPECT_EQ(s["overlap"]["count"].get<int>(), 150);
  EXPECT_NEAR(s["overlap"]["mean"].get<double>(), 0.05, 1e-6);
  EXPECT_EQ(s["whole"]["count"].get<int>(), 300);
  EXPECT_NEAR(s["whole"]["mean"].get<double>(), 0.06, 1e-6);
  EXPECT_NEAR(s["whole"]["max"].get<double>(), 0.07, 1e-6);
  EXPECT_TRUE(s["depth"]["mean_abs_diff"].is_number());
  EXPECT_TRUE(fs::exists(f.d / "rep" / "report.md"));
  const std::string ss = slurp(f.d / "rep" / "report.md");
  EXPECT_NE(ss.find("### P1"), std::string::npos);
  EXPECT_NE(ss.find("plots/P1.png"), std::string::npos);
  EXPECT_TRUE(fs::exists(f.d / "rep" / "plots" / "P1_experiment.dat"));
  if (std::system("gnuplot --version >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(f.d / "rep" / "plots" / "P1.png"));
    EXPECT_TRUE(fs::exists(f.d / "rep" / "plots" / "runtime_P1.png"));
  }
}

// A uniform run beside an overlapping one is read over the overlapping run's region too
// (surface.<t>.overlap, with overlap_region_of), so the two compare on the same surface: its
// particles at z = 0.28 over the whole tank, the plane at 0.25, the region x < 1.5 holds 150.
TEST(App, AUniformRunIsReadOverTheOverlappingRunsRegion) {
  Fixture f;
  const fs::path uni = f.d / "uniform-run";
  std::vector<FixtureParticle> frame;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 10; ++j) {
      const double x = 0.05 + 0.1 * i, y = 0.05 + 0.1 * j;
      frame.push_back({{x, y, 0.28}, 0, 1, 0});
      frame.push_back({{x, y, 0.10}, 0, 0, 0});
    }
  writeMpsRun(uni, "time,P1,H2\n0,0,0\n1,0,0\n",
              R"({"status": "completed", "end_time": 1.0, "steps": 1000, "wall_time_s": 50,
                  "scene": {"name": "synthetic-uni", "resolution": {"spacing": 0.02},
                    "geometry": {"tank": {"min": [0,0,0], "max": [3.22,1,1]}, "obstacles": []}}})",
              {{0.56, frame}});
  std::string out;
  ASSERT_EQ(f.runTool("--mps " + uni.string() + ":uni " + f.common() + " --out " + (f.d / "rep").string(), &out), 0)
      << out;
  const auto m = load(f.d / "rep" / "metrics.json");
  const auto& s = m["runs"]["uni"]["surface"]["0.56"];
  EXPECT_EQ(s["whole"]["count"].get<int>(), 300);
  ASSERT_TRUE(s.contains("overlap")) << s.dump();
  EXPECT_EQ(s["overlap"]["count"].get<int>(), 150);
  EXPECT_NEAR(s["overlap"]["mean"].get<double>(), 0.03, 1e-6);
  EXPECT_EQ(s["overlap_region_of"].get<std::string>(), "ov");
  // the overlapping run reads its own region, as before
  EXPECT_NEAR(m["runs"]["ov"]["surface"]["0.56"]["overlap"]["mean"].get<double>(), 0.05, 1e-6);
  EXPECT_FALSE(m["runs"]["ov"]["surface"]["0.56"].contains("overlap_region_of"));
}

// Against the uniform run at the region's fine spacing (surface.<t>.vs_reference): lattice
// blocks of water with their top at z = 0.2 m; the overlapping run's fine level (x < 0.6 m)
// lies 4 mm higher, its coarse level and a uniform 0.04 m run at the uniform run's height.
TEST(App, TheFineSurfaceIsMeasuredAgainstTheUniformFineRun) {
  TempDir d;
  auto lattice = [](double l, double x1, double lift, int level, std::vector<FixtureParticle>& out) {
    const int nx = static_cast<int>(std::lround(x1 / l)), ny = static_cast<int>(std::lround(0.4 / l)),
              nz = static_cast<int>(std::lround(0.2 / l));
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        for (int k = 0; k < nz; ++k)
          out.push_back({{(i + 0.5) * l, (j + 0.5) * l, (k + 0.5) * l + lift}, 0, k == nz - 1, level});
  };
  auto json = [](const std::string& name, double l, const std::string& overlap) {
    return R"({"status": "completed", "end_time": 1.0, "scene": {"name": ")" + name +
           R"(", "resolution": {"spacing": )" + std::to_string(l) +
           R"(}, "geometry": {"tank": {"min": [0,0,0], "max": [1.0,0.4,1]}, "obstacles": []})" + overlap + "}}";
  };
  std::vector<FixtureParticle> fine, coarse, ovl;
  lattice(0.02, 1.0, 0, 0, fine);
  lattice(0.04, 1.0, 0, 0, coarse);
  ovl = coarse;
  lattice(0.02, 0.6, 0.004, 1, ovl);
  const std::string csv = "time,P1\n0,0\n1,0\n";
  writeMpsRun(d / "c", csv, json("c", 0.04, ""), {{0.56, coarse}});
  writeMpsRun(d / "u", csv, json("u", 0.02, ""), {{0.56, fine}});
  writeMpsRun(d / "o", csv,
              json("o", 0.04, R"(, "overlap": {"spacing": 0.02, "region": {"min": [0,0,0], "max": [0.6,0.4,0.4]}})"),
              {{0.56, ovl}});
  const std::string cmd = std::string(OVERMPS_COMPARE_EXE) + " --mps " + (d / "c").string() + ":c --mps " +
                          (d / "u").string() + ":u --mps " + (d / "o").string() + ":o --no-plots --out " +
                          (d / "rep").string();
  ASSERT_EQ(support::runCommand(cmd, d / "stdout.txt"), 0) << slurp(d / "stdout.txt");
  const auto m = load(d / "rep" / "metrics.json");
  const auto& g = m["runs"]["o"]["surface"]["0.56"]["vs_reference"];
  ASSERT_TRUE(g.contains("both")) << g.dump();
  EXPECT_EQ(g["reference"].get<std::string>(), "u");
  // counted inside the region less 4 fine spacings at its faces in the water (x = 0.6, z = 0.4)
  EXPECT_NEAR(g["counted_in"]["max"][0].get<double>(), 0.52, 1e-9);
  EXPECT_NEAR(g["counted_in"]["max"][1].get<double>(), 0.4, 1e-9);
  EXPECT_GT(g["both"]["count"].get<int>(), 100);
  EXPECT_NEAR(g["run_to_reference"]["mean"].get<double>(), 0.004, 6e-4);
  EXPECT_NEAR(g["reference_to_run"]["mean"].get<double>(), 0.004, 6e-4);
  // the coarse uniform run is read over the same region, its water drawn at the same height
  // (the tank's walls mirrored: no wall is a surface)
  const auto& gc = m["runs"]["c"]["surface"]["0.56"]["vs_reference"];
  EXPECT_EQ(gc["reference"].get<std::string>(), "u");
  EXPECT_LT(gc["both"]["mean"].get<double>(), 0.0005);
  EXPECT_FALSE(m["runs"]["u"]["surface"]["0.56"].contains("vs_reference"));
  EXPECT_NE(slurp(d / "rep" / "report.md").find("Against the uniform run at the region's fine spacing"),
            std::string::npos);
}

TEST(App, CriteriaExitCodes) {
  Fixture f;
  writeFile(f.d / "ok.yaml", "runs.ov.P1.vs_exp.peak_rel_error: {max: 0.5}\nruns.*.P1.peak: {min: 1000}\n");
  writeFile(f.d / "fail.yaml", "runs.ov.P1.vs_exp.peak_rel_error: {max: 0.1}\n");
  writeFile(f.d / "missing.yaml", "runs.ov.P7.vs_exp.peak_rel_error: {max: 0.1}\n");
  writeFile(f.d / "bad.yaml", "runs.ov.P1.peak: {max: 1}\nruns.ov.P1.peak_time: {upper: 1}\n");
  std::string out;
  EXPECT_EQ(
      f.runTool(f.common() + " --no-plots --out " + (f.d / "r1").string() + " --criteria " + (f.d / "ok.yaml").string(),
                &out),
      0)
      << out;
  EXPECT_EQ(f.runTool(f.common() + " --no-plots --out " + (f.d / "r2").string() + " --criteria " +
                          (f.d / "fail.yaml").string(),
                      &out),
            1)
      << out;
  EXPECT_NE(out.find("FAIL runs.ov.P1.vs_exp.peak_rel_error"), std::string::npos) << out;
  EXPECT_EQ(f.runTool(f.common() + " --no-plots --out " + (f.d / "r3").string() + " --criteria " +
                          (f.d / "missing.yaml").string(),
                      &out),
            1)
      << out;
  EXPECT_NE(out.find("no such metric"), std::string::npos) << out;
  EXPECT_EQ(f.runTool(f.common() + " --no-plots --out " + (f.d / "r4").string() + " --criteria " +
                          (f.d / "bad.yaml").string(),
                      &out),
            2)
      << out;
  EXPECT_NE(out.find("bad.yaml:2"), std::string::npos) << out;
  EXPECT_NE(out.find("runs.ov.P1.peak_time"), std::string::npos) << out;
}

TEST(App, BadInputsExitTwoNamingTheFile) {
  Fixture f;
  std::string out;
  EXPECT_EQ(f.runTool("--mps " + (f.d / "nope").string() + " --out " + (f.d / "r").string(), &out), 2);
  EXPECT_NE(out.find("nope"), std::string::npos) << out;
  writeFile(f.run / "probes.csv", "time,P1\n0,0\n0.001,zz\n");
  EXPECT_EQ(f.runTool(f.common() + " --out " + (f.d / "r").string(), &out), 2);
  EXPECT_NE(out.find("probes.csv:3"), std::string::npos) << out;
}

TEST(App, MissingExperimentComparesAgainstVofOnly) {
  Fixture f;
  std::string out;
  ASSERT_EQ(f.runTool("--mps " + f.run.string() + " --vof " + f.vof.string() + " --exp " +
                          (f.d / "absent.dat").string() + " --no-plots --out " + (f.d / "r").string(),
                      &out),
            0)
      << out;
  auto m = load(f.d / "r" / "metrics.json");
  EXPECT_FALSE(m["inputs"]["experiment"]["available"].get<bool>());
  EXPECT_FALSE(m["runs"]["synthetic-ov"]["P1"].contains("vs_exp"));  // label = scene name
  EXPECT_TRUE(m["runs"]["synthetic-ov"]["P1"].contains("vs_vof"));
  const std::string ss = slurp(f.d / "r" / "report.md");
  EXPECT_NE(ss.find("compared against VOF only"), std::string::npos);
}

// A second --vof (another cell size) is compared with the experiment and listed with the runs
// in the run-time table and plot; the first stays the reference of vs_vof.
TEST(App, FurtherVofCasesJoinTheRunTimeComparison) {
  Fixture f;
  fs::copy(f.vof, f.d / "vof2", fs::copy_options::recursive);
  std::string out;
  ASSERT_EQ(
      f.runTool(f.common() + " --vof " + (f.d / "vof2").string() + ":vof-coarse --out " + (f.d / "r").string(), &out),
      0)
      << out;
  auto m = load(f.d / "r" / "metrics.json");
  ASSERT_TRUE(m["vof_runs"].contains("vof-coarse")) << m["vof_runs"].dump();
  const auto& v = m["vof_runs"]["vof-coarse"];
  EXPECT_DOUBLE_EQ(v["P1"]["vs_exp"]["peak_rel_error"].get<double>(),
                   m["vof"]["P1"]["vs_exp"]["peak_rel_error"].get<double>());  // the same case copied
  EXPECT_FALSE(v["P1"].contains("vs_vof"));
  EXPECT_DOUBLE_EQ(v["wall_time_s"].get<double>(), 90);
  EXPECT_NEAR(m["runs"]["ov"]["P1"]["vs_vof"]["peak_time_error"].get<double>(), 0.01, 1.2e-3);  // still the first
  EXPECT_NE(slurp(f.d / "r" / "report.md").find("| vof-coarse | 90.0 |"), std::string::npos);
  const std::string pts = slurp(f.d / "r" / "plots" / "runtime_P1.dat");
  EXPECT_NE(pts.find("\"vof-coarse\""), std::string::npos) << pts;
  EXPECT_NE(pts.find("\"VOF\""), std::string::npos) << pts;
}

// The measurement file: its sha256 against the published series, said in metrics.json and the
// report; OVERMPS_EXP_DATA stands in for --exp; without either the report says where to get it.
TEST(App, ExperimentFileIsIdentifiedBySha256) {
  Fixture f;
  std::string out;
  ASSERT_EQ(f.runTool(f.common() + " --no-plots --out " + (f.d / "r").string(), &out), 0) << out;
  EXPECT_NE(out.find("differs from the SPHERIC Test 2 series"), std::string::npos) << out;
  auto e = load(f.d / "r" / "metrics.json")["inputs"]["experiment"];
  EXPECT_FALSE(e["sha256_matches"].get<bool>());
  EXPECT_EQ(e["sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(e["expected_sha256"], "427f4f3952b0dfccbf8c2687148fdc83b3b9579421805935f4e872a5bbe6403e");
  const std::string ss = slurp(f.d / "r" / "report.md");
  EXPECT_NE(ss.find("differs from the published SPHERIC Test 2 series"), std::string::npos);

  // No --exp: OVERMPS_EXP_DATA is read; neither: the report names the source and both ways.
  const std::string noExp = "--mps " + f.run.string() + ":ov --vof " + f.vof.string() + " --no-plots --out ";
  const std::string env = "OVERMPS_EXP_DATA=" + f.exp.string() + " ";
  ASSERT_EQ(
      std::system((env + OVERMPS_COMPARE_EXE + " " + noExp + (f.d / "env").string() + " >/dev/null 2>&1").c_str()), 0);
  EXPECT_TRUE(load(f.d / "env" / "metrics.json")["inputs"]["experiment"]["available"].get<bool>());
  ASSERT_EQ(std::system(("env -u OVERMPS_EXP_DATA " + std::string(OVERMPS_COMPARE_EXE) + " " + noExp +
                         (f.d / "none").string() + " >/dev/null 2>&1")
                            .c_str()),
            0);
  const std::string s2 = slurp(f.d / "none" / "report.md");
  EXPECT_NE(s2.find("spheric-sph.org/tests/test-02"), std::string::npos) << s2;
  EXPECT_NE(s2.find("OVERMPS_EXP_DATA"), std::string::npos);
  EXPECT_NE(s2.find("Kleefsman et al. 2005"), std::string::npos);
}

// The published series, where this machine has it (../shared/data beside the repository).
TEST(App, PublishedSeriesMatchesItsSha256) {
  const fs::path real =
      fs::path(OVERMPS_SOURCE_DIR) / ".." / "shared" / "data" / "kleefsman" / "test_case_2_exp_data.dat";
  if (!fs::exists(real)) GTEST_SKIP() << real << " not present";
  Fixture f;
  std::string out;
  ASSERT_EQ(
      f.runTool("--mps " + f.run.string() + ":ov --exp " + real.string() + " --no-plots --out " + (f.d / "r").string(),
                &out),
      0)
      << out;
  EXPECT_TRUE(load(f.d / "r" / "metrics.json")["inputs"]["experiment"]["sha256_matches"].get<bool>());
}

// --version; metrics.json and the report carry the provenance of the report and of each run.
TEST(App, VersionAndProvenance) {
  Fixture f;
  std::string out;
  ASSERT_EQ(f.runTool("--version", &out), 0);
  EXPECT_EQ(out.rfind("overmps-compare " OVERMPS_VERSION " (commit ", 0), 0u) << out;
  auto rj = load(f.run / "run.json");
  rj["provenance"] = {{"version", "0.0.7"},
                      {"commit", "feedc0ffee12"},
                      {"build_type", "Release"},
                      {"compiler", "GNU 12.2.0"},
                      {"host", "rig-3"},
                      {"date", "2026-12-17T10:00:00Z"},
                      {"command", "overmps run a.yaml --out 'a|b'"}};
  writeFile(f.run / "run.json", rj.dump());
  ASSERT_EQ(f.runTool(f.common() + " --no-plots --out " + (f.d / "r").string(), &out), 0) << out;
  const auto m = load(f.d / "r" / "metrics.json");
  EXPECT_EQ(m["provenance"]["version"], OVERMPS_VERSION);
  EXPECT_NE(m["provenance"]["command"].get<std::string>().find("--no-plots"), std::string::npos);
  EXPECT_EQ(m["runs"]["ov"]["provenance"]["commit"], "feedc0ffee12");
  const std::string r = slurp(f.d / "r" / "report.md");
  ASSERT_NE(r.find("## Provenance"), std::string::npos);
  EXPECT_NE(r.find("| MPS run `ov` | 0.0.7 | feedc0ffee12 | Release | GNU 12.2.0 | rig-3 | 2026-12-17T10:00:00Z |"),
            std::string::npos)
      << r.substr(r.find("## Provenance"));
  EXPECT_NE(r.find("'a\\|b'"), std::string::npos);  // a | in a command does not break the table
  EXPECT_NE(r.find("| this report (overmps-compare) | " OVERMPS_VERSION " |"), std::string::npos);
}

namespace {
std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}
/// The images of a Markdown report whose PNG exists (gnuplot may be missing: then none of its).
std::size_t drawnImages(const std::string& md, const fs::path& dir) {
  std::size_t n = 0;
  for (auto at = md.find("!["); at != std::string::npos; at = md.find("![", at + 1)) {
    const auto open = md.find("](", at), close = md.find(')', open);
    n += fs::exists(dir / md.substr(open + 2, close - open - 2));
  }
  return n;
}
}  // namespace

// report.html is report.md as one page: a <table> per Markdown table, every PNG inlined; with
// views.json in REPORT_DIR/views the ParaView pictures are a section of both.
TEST(App, HtmlReportIsSelfContained) {
  Fixture f;
  fs::create_directories(f.d / "rep" / "views");
  // A 1x1 PNG standing for a ParaView picture.
  const unsigned char png[] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
                               0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00,
                               0x00, 0x1f, 0x15, 0xc4, 0x89, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x44, 0x41, 0x54, 0x78,
                               0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0xf0, 0x1f, 0x00, 0x05, 0x00, 0x01, 0xff, 0x89, 0x99,
                               0x3d, 0x1d, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  writeFile(f.d / "rep" / "views" / "mps-0.56.png", std::string(reinterpret_cast<const char*>(png), sizeof png));
  writeFile(f.d / "rep" / "views" / "views.json",
            R"({"views": [{"time": 0.56, "mps_time": 0.56, "mps_png": "mps-0.56.png"}]})");
  std::string out;
  ASSERT_EQ(f.runTool(f.common() + " --out " + (f.d / "rep").string(), &out), 0) << out;
  const std::string md = slurp(f.d / "rep" / "report.md");
  const std::string html = slurp(f.d / "rep" / "report.html");
  ASSERT_NE(md.find("## ParaView views"), std::string::npos);
  EXPECT_NE(md.find("](views/mps-0.56.png)"), std::string::npos);
  EXPECT_EQ(count(html, "<table>"), count(md, "\n|---"));
  EXPECT_EQ(count(html, "<img "), drawnImages(md, f.d / "rep"));
  EXPECT_EQ(count(html, "<img ") + count(html, "was not drawn]"), count(md, "!["));
  EXPECT_NE(html.find("data:image/png;base64," + base64(slurp(f.d / "rep" / "views" / "mps-0.56.png"))),
            std::string::npos);
  EXPECT_NE(html.find("<h2>Provenance</h2>"), std::string::npos);
  // A views directory given but empty is bad input.
  fs::create_directories(f.d / "noviews");
  EXPECT_EQ(
      f.runTool(f.common() + " --no-plots --views " + (f.d / "noviews").string() + " --out " + (f.d / "r2").string(),
                &out),
      2);
  EXPECT_NE(out.find("views.json"), std::string::npos) << out;
}

// The page in a real browser: headless Chromium loads it (no network, a fresh profile) and a
// harness page counts its tables and the images that decoded. Skipped without /usr/bin/chromium.
TEST(App, HtmlReportRendersInChromium) {
  const fs::path chromium = "/usr/bin/chromium";
  if (!fs::exists(chromium)) GTEST_SKIP() << "no /usr/bin/chromium: report.html not rendered (Debian: chromium)";
  Fixture f;
  std::string out;
  ASSERT_EQ(f.runTool(f.common() + " --out " + (f.d / "rep").string(), &out), 0) << out;
  const std::string md = slurp(f.d / "rep" / "report.md");
  writeFile(f.d / "rep" / "harness.html",
            "<!DOCTYPE html><html><head><title>loading</title></head><body>"
            "<iframe id=\"r\" src=\"report.html\" width=\"1400\" height=\"900\"></iframe><script>"
            "document.getElementById('r').onload = function () {"
            "  var d = this.contentDocument, imgs = d.images, ok = 0;"
            "  for (var i = 0; i < imgs.length; ++i) if (imgs[i].complete && imgs[i].naturalWidth > 0) ++ok;"
            "  document.title = 'tables=' + d.getElementsByTagName('table').length + ' images=' + imgs.length +"
            "                   ' decoded=' + ok; };"
            "</script></body></html>");
  const fs::path profile = f.d / "chromium-profile";
  const std::string cmd = chromium.string() +
                          " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                          " --disable-background-networking --disable-component-update --disable-sync"
                          " --user-data-dir=" +
                          profile.string() +
                          " --allow-file-access-from-files --virtual-time-budget=20000 --dump-dom file://" +
                          (f.d / "rep" / "harness.html").string() + " >" + (f.d / "dom.html").string() + " 2>" +
                          (f.d / "chromium.log").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(f.d / "chromium.log");
  const std::string dom = slurp(f.d / "dom.html");
  const std::size_t images = drawnImages(md, f.d / "rep");
  const std::string want = "tables=" + std::to_string(count(md, "\n|---")) + " images=" + std::to_string(images) +
                           " decoded=" + std::to_string(images);
  EXPECT_NE(dom.find("<title>" + want + "</title>"), std::string::npos) << "want " << want << "\n"
                                                                        << dom.substr(0, 400);
  EXPECT_GT(images, 0u);
}
