// The overmps-compare executable end to end on a small synthetic MPS run, VOF case and
// experiment file: metrics.json, report.md, exit codes 0 / 1 / 2.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_fixtures.hpp"

using namespace overmps::compare::testing;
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
        if (x < 1.5) frame.push_back({{x, y, 0.30}, 0, 1, 1});
        else frame.push_back({{x, y, 0.32}, 0, 1, 0});
        frame.push_back({{x, y, 0.10}, 0, 0, x < 1.5 ? 1 : 0});
        if (x < 1.5) frame.push_back({{x, y, 0.31}, 0, 1, 0});  // coarse in the overlap: ignored
        frame.push_back({{x, y, -0.02}, 1, 0, 0});
      }
    write_mps_run(run, csv.str(),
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
    write_plane(vof / "postProcessing/freeSurface/0.56/freeSurface.vtp", 0.25, -0.1, 3.4, -0.1, 1.1, 20);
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
  int run_tool(const std::string& args, std::string* out = nullptr) {
    const int rc = support::runCommand(std::string(OVERMPS_COMPARE_EXE) + " " + args, d / "stdout.txt");
    if (out) *out = support::slurp(d / "stdout.txt");
    return rc;
  }
  std::string common() const {
    return "--mps " + run.string() + ":ov --vof " + vof.string() + " --exp " + exp.string();
  }
};

nlohmann::json load(const fs::path& f) { return nlohmann::json::parse(support::slurp(f)); }

}  // namespace

TEST(App, WritesMetricsReportAndPlots) {
  Fixture f;
  std::string out;
  int rc = f.run_tool(f.common() + " --out " + (f.d / "rep").string(), &out);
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
  std::ifstream rep(f.d / "rep" / "report.md");
  std::stringstream ss;
  ss << rep.rdbuf();
  EXPECT_NE(ss.str().find("### P1"), std::string::npos);
  EXPECT_NE(ss.str().find("plots/P1.png"), std::string::npos);
  EXPECT_TRUE(fs::exists(f.d / "rep" / "plots" / "P1_experiment.dat"));
  if (std::system("gnuplot --version >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(f.d / "rep" / "plots" / "P1.png"));
    EXPECT_TRUE(fs::exists(f.d / "rep" / "plots" / "runtime_P1.png"));
  }
}

TEST(App, CriteriaExitCodes) {
  Fixture f;
  writeFile(f.d / "ok.yaml", "runs.ov.P1.vs_exp.peak_rel_error: {max: 0.5}\nruns.*.P1.peak: {min: 1000}\n");
  writeFile(f.d / "fail.yaml", "runs.ov.P1.vs_exp.peak_rel_error: {max: 0.1}\n");
  writeFile(f.d / "missing.yaml", "runs.ov.P7.vs_exp.peak_rel_error: {max: 0.1}\n");
  writeFile(f.d / "bad.yaml", "runs.ov.P1.peak: {max: 1}\nruns.ov.P1.peak_time: {upper: 1}\n");
  std::string out;
  EXPECT_EQ(f.run_tool(f.common() + " --no-plots --out " + (f.d / "r1").string() + " --criteria " + (f.d / "ok.yaml").string(), &out), 0) << out;
  EXPECT_EQ(f.run_tool(f.common() + " --no-plots --out " + (f.d / "r2").string() + " --criteria " + (f.d / "fail.yaml").string(), &out), 1) << out;
  EXPECT_NE(out.find("FAIL runs.ov.P1.vs_exp.peak_rel_error"), std::string::npos) << out;
  EXPECT_EQ(f.run_tool(f.common() + " --no-plots --out " + (f.d / "r3").string() + " --criteria " + (f.d / "missing.yaml").string(), &out), 1) << out;
  EXPECT_NE(out.find("no such metric"), std::string::npos) << out;
  EXPECT_EQ(f.run_tool(f.common() + " --no-plots --out " + (f.d / "r4").string() + " --criteria " + (f.d / "bad.yaml").string(), &out), 2) << out;
  EXPECT_NE(out.find("bad.yaml:2"), std::string::npos) << out;
  EXPECT_NE(out.find("runs.ov.P1.peak_time"), std::string::npos) << out;
}

TEST(App, BadInputsExitTwoNamingTheFile) {
  Fixture f;
  std::string out;
  EXPECT_EQ(f.run_tool("--mps " + (f.d / "nope").string() + " --out " + (f.d / "r").string(), &out), 2);
  EXPECT_NE(out.find("nope"), std::string::npos) << out;
  writeFile(f.run / "probes.csv", "time,P1\n0,0\n0.001,zz\n");
  EXPECT_EQ(f.run_tool(f.common() + " --out " + (f.d / "r").string(), &out), 2);
  EXPECT_NE(out.find("probes.csv:3"), std::string::npos) << out;
}

TEST(App, MissingExperimentComparesAgainstVofOnly) {
  Fixture f;
  std::string out;
  ASSERT_EQ(f.run_tool("--mps " + f.run.string() + " --vof " + f.vof.string() + " --exp " +
                           (f.d / "absent.dat").string() + " --no-plots --out " + (f.d / "r").string(), &out), 0) << out;
  auto m = load(f.d / "r" / "metrics.json");
  EXPECT_FALSE(m["inputs"]["experiment"]["available"].get<bool>());
  EXPECT_FALSE(m["runs"]["synthetic-ov"]["P1"].contains("vs_exp"));  // label = scene name
  EXPECT_TRUE(m["runs"]["synthetic-ov"]["P1"].contains("vs_vof"));
  std::ifstream rep(f.d / "r" / "report.md");
  std::stringstream ss;
  ss << rep.rdbuf();
  EXPECT_NE(ss.str().find("compared against VOF only"), std::string::npos);
}
