// Readers of the MPS run output and of the experiment file, on fixtures written here.
#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "experiment_reader.hpp"
#include "html_report.hpp"
#include "input_error.hpp"
#include "particle_frames.hpp"
#include "probes_csv_reader.hpp"
#include "run_info_reader.hpp"
#include "sha256.hpp"
#include "test_fixtures.hpp"

using namespace overmps::compare;
using namespace overmps::compare::testing;

TEST(ProbesCsv, ReadsColumnsByNameWithUnevenTime) {
  TempDir d;
  writeFile(d / "probes.csv", "time,P1,H2\n0,0,0.001\n0.0007,100.5,0.002\n0.0021,-3,0.25\n");
  auto p = readProbesCsv(d / "probes.csv");
  ASSERT_EQ(p.size(), 2u);
  ASSERT_EQ(p.at("P1").size(), 3u);
  EXPECT_DOUBLE_EQ(p.at("P1").t[1], 0.0007);
  EXPECT_DOUBLE_EQ(p.at("P1").v[1], 100.5);
  EXPECT_DOUBLE_EQ(p.at("H2").v[2], 0.25);
  EXPECT_NEAR(p.at("P1").at(0.0014), (100.5 - 3) / 2, 1e-9);  // midway, linear
}

TEST(ProbesCsv, MalformedRowNamesFileAndLine) {
  TempDir d;
  writeFile(d / "probes.csv", "time,P1\n0,1\n0.001,abc\n");
  const auto e = inputErrorOf([&] { readProbesCsv(d / "probes.csv"); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 3);
  EXPECT_NE(std::string(e->what()).find("probes.csv:3"), std::string::npos) << e->what();
  writeFile(d / "short.csv", "time,P1,P2\n0,1,2\n0.001,1\n");
  EXPECT_THROW(readProbesCsv(d / "short.csv"), InputError);
  writeFile(d / "nohdr.csv", "t,P1\n0,1\n");
  EXPECT_THROW(readProbesCsv(d / "nohdr.csv"), InputError);
  EXPECT_THROW(readProbesCsv(d / "absent.csv"), InputError);
}

TEST(RunJson, ReadsSummaryAndScene) {
  TempDir d;
  writeFile(d / "run.json", R"({"status": "completed", "end_time": 1.0, "steps": 1234,
    "wall_time_s": 56.5, "particles": {"fluid": 10, "wall": 5, "dummy": 3, "total": 18},
    "ppe_iterations": {"mean": 30, "max": 80}, "fluid_volume": {"initial": 0.6754, "final": 0.67},
    "scene": {"name": "kleefsman-ov", "resolution": {"spacing": 0.04},
      "geometry": {"tank": {"min": [0,0,0], "max": [3.22,1,1]},
                   "obstacles": [{"min": [0.6635,0.295,0], "max": [0.8245,0.698,0.161]}]},
      "overlap": {"spacing": 0.02, "region": {"min": [0.4,0,0], "max": [1.2,1,0.6]}}}})");
  auto r = readRunInfo(d / "run.json");
  EXPECT_EQ(r.status, "completed");
  EXPECT_EQ(r.scene_name, "kleefsman-ov");
  EXPECT_DOUBLE_EQ(*r.wall_time_s, 56.5);
  EXPECT_EQ(*r.steps, 1234);
  EXPECT_DOUBLE_EQ(*r.spacing, 0.04);
  ASSERT_TRUE(r.overlap_region.has_value());
  EXPECT_DOUBLE_EQ(r.overlap_region->max[0], 1.2);
  EXPECT_DOUBLE_EQ(*r.overlap_spacing, 0.02);
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(r.obstacles[0].max[2], 0.161);
}

TEST(RunJson, MalformedJsonNamesLine) {
  TempDir d;
  writeFile(d / "run.json", "{\n  \"status\": \"completed\",\n  \"steps\": ,\n}\n");
  const auto e = inputErrorOf([&] { readRunInfo(d / "run.json"); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 3) << e->what();
}

TEST(ParticleFrames, PvdListsFramesAndVtuArraysAreRead) {
  TempDir d;
  std::vector<FixtureParticle> a = {{{0.1, 0.2, 0.3}, 0, 1, 0}, {{1, 1, 1}, 1, 0, 0}, {{2, 0.5, 0.1}, 0, 0, 1}};
  writeMpsRun(d / "run", "time,P1\n0,0\n", "{}", {{0.0, a}, {0.54, a}, {0.58, a}});
  auto pvd = readPvd(d / "run" / "particles.pvd");
  ASSERT_EQ(pvd.size(), 3u);
  EXPECT_DOUBLE_EQ(pvd[1].time, 0.54);
  const auto& near = nearestFrame(pvd, 0.561);
  EXPECT_DOUBLE_EQ(near.time, 0.58);
  EXPECT_DOUBLE_EQ(nearestFrame(pvd, 0.559).time, 0.54);
  auto f = readVtu(near.file);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_DOUBLE_EQ(f.position[2][0], 2.0);
  EXPECT_EQ(f.type[1], 1);
  EXPECT_EQ(f.free_surface[0], 1);
  EXPECT_EQ(f.level[2], 1);
}

TEST(ParticleFrames, LevelAbsentMeansCoarseAndCompositeMask) {
  TempDir d;
  std::vector<FixtureParticle> p = {
      {{0.5, 0.5, 0.1}, 0, 1, 1}, {{0.5, 0.5, 0.1}, 0, 1, 1}, {{2.0, 0.5, 0.1}, 0, 1, 0}, {{0.5, 0.5, 0.1}, 2, 0, 0}};
  writeVtu(d / "nolevel.vtu", p, false);
  auto f = readVtu(d / "nolevel.vtu");
  for (int l : f.level) EXPECT_EQ(l, 0);
  writeVtu(d / "level.vtu", {{{0.5, 0.5, 0.1}, 0, 1, 1},
                             {{0.55, 0.5, 0.1}, 0, 1, 0},
                             {{2.0, 0.5, 0.1}, 0, 1, 0},
                             {{0.5, 0.5, 0.1}, 2, 0, 0}});
  auto g = readVtu(d / "level.vtu");
  Box ov{{0, 0, 0}, {1, 1, 1}};
  auto m = compositeFluidMask(g, &ov);
  EXPECT_TRUE(m[0]);   // fine inside the overlap
  EXPECT_FALSE(m[1]);  // coarse inside the overlap: replaced by the fine level
  EXPECT_TRUE(m[2]);   // coarse outside
  EXPECT_FALSE(m[3]);  // dummy
  EXPECT_THROW(readVtu(d / "missing.vtu"), InputError);
}

// A frame without the type array: an error, unless the run wrote fluid only.
TEST(ParticleFrames, TypeMayBeAbsentWhenTheRunWroteFluidOnly) {
  TempDir d;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0.1, 0.2, 0.3);
  pts->InsertNextPoint(0.4, 0.5, 0.6);
  vtkNew<vtkUnstructuredGrid> g;
  g->SetPoints(pts);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName((d / "f.vtu").c_str());
  w->SetInputData(g);
  ASSERT_EQ(w->Write(), 1);
  EXPECT_THROW(readVtu(d / "f.vtu"), InputError);
  const auto f = readVtu(d / "f.vtu", true);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f.type, std::vector<int>({0, 0}));
  EXPECT_FLOAT_EQ(float(f.position[1][2]), 0.6f);  // vtkPoints of float
}

TEST(Experiment, SwapsH1AndH3AndReadsAllColumns) {
  TempDir d;
  // 13 columns; file-labelled H1 (col 10) = 0.11.., labelled H3 (col 12) = 0.33..
  writeFile(d / "exp.dat",
            "Time (s) P1 (Pa) P2 (Pa) P3 (Pa) P4 (Pa) P5 (Pa) P6 (Pa) P7 (Pa) P8 (Pa) H1 (m) H2 (m) H3 (m) H4 (m)\n"
            "0.0 1 2 3 4 5 6 7 8 0.11 0.22 0.33 0.44\n"
            "0.001007 10 20 30 40 50 60 70 80 0.111 0.222 0.333 0.444\n \n");
  auto e = readExperiment(d / "exp.dat");
  ASSERT_EQ(e.size(), 12u);
  EXPECT_DOUBLE_EQ(e.at("P1").v[1], 10);
  EXPECT_DOUBLE_EQ(e.at("P8").v[0], 8);
  EXPECT_DOUBLE_EQ(e.at("H1").v[0], 0.33);  // true H1 (x = 0.496) is the column labelled H3
  EXPECT_DOUBLE_EQ(e.at("H3").v[0], 0.11);
  EXPECT_DOUBLE_EQ(e.at("H2").v[1], 0.222);
  EXPECT_DOUBLE_EQ(e.at("H4").v[1], 0.444);
  EXPECT_DOUBLE_EQ(e.at("H4").t[1], 0.001007);
}

TEST(Experiment, WrongColumnCountNamesLine) {
  TempDir d;
  writeFile(d / "exp.dat", "header\n0 1 2 3 4 5 6 7 8 9 10 11 12\n0.001 1 2 3\n");
  const auto e = inputErrorOf([&] { readExperiment(d / "exp.dat"); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 3);
}

// FIPS 180-4 test vectors; the 56-byte one needs a second padding block, the long one many blocks.
TEST(Sha256, KnownDigests) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  TempDir d;
  writeFile(d / "abc", "abc");
  EXPECT_EQ(sha256File(d / "abc"), sha256Hex("abc"));
  EXPECT_THROW(sha256File(d / "absent"), InputError);
}

TEST(HtmlReport, Base64AndTheMarkdownSubset) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  TempDir d;
  writeFile(d / "a.png", "PNGDATA");
  const std::string h = markdownToHtml(
      "# T\n\n| a | b \\| c |\n|---|---|\n| 1 | **2** |\n\n- `x<y`\n\n"
      "![pic](a.png)\n![gone](nope.png)\n",
      d, "t");
  EXPECT_NE(h.find("<h1>T</h1>"), std::string::npos);
  EXPECT_NE(h.find("<tr><th>a</th><th>b | c</th></tr>"), std::string::npos) << h;
  EXPECT_NE(h.find("<tr><td>1</td><td><strong>2</strong></td></tr>"), std::string::npos) << h;
  EXPECT_NE(h.find("<li><code>x&lt;y</code></li>"), std::string::npos) << h;
  EXPECT_NE(h.find("src=\"data:image/png;base64," + base64("PNGDATA") + "\""), std::string::npos);
  EXPECT_NE(h.find("[gone: nope.png was not drawn]"), std::string::npos);
}
