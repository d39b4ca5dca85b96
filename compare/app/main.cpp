// overmps-compare: compare MPS runs with the OpenFOAM VOF reference and the SPHERIC Test 2
// measurements; writes metrics.json, report.md and plots, and checks optional criteria.
// Exit codes: 0 all fine (and every criterion passes), 1 a criterion failed (or names a
// metric that does not exist), 2 bad inputs, bad criteria file or bad command line.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "BuildInfo.hpp"
#include "comparison.hpp"
#include "criteria.hpp"
#include "experiment_reader.hpp"
#include "html_report.hpp"
#include "input_error.hpp"
#include "report_writer.hpp"
#include "text_table.hpp"

using namespace overmps::compare;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  CLI::App app{"overmps-compare: MPS runs vs OpenFOAM VOF vs SPHERIC Test 2 experiment"};
  std::vector<std::string> mps, vof;
  std::string exp, out, criteria_file, surface_times;
  CompareOptions opt;
  bool no_plots = false;
  app.add_option("--mps", mps, "MPS run directory (written by `overmps run`), optionally DIR:LABEL; repeatable");
  app.add_option("--vof", vof,
                 "OpenFOAM interFoam case directory, optionally DIR:LABEL; repeatable: the first is the "
                 "reference of the vs_vof metrics, the others are compared with the experiment");
  app.add_option("--exp", exp,
                 std::string("the measurements: ") + kExperimentSource +
                     " (not shipped; default: $OVERMPS_EXP_DATA; without either, MPS is compared against VOF only)");
  app.add_option("--out", out, "report directory")->required();
  app.add_option("--criteria", criteria_file, "YAML thresholds on metrics (see compare/README.md)");
  app.add_option("--surface-times", surface_times, "comma-separated times of the free-surface comparison")
      ->default_str("0.56");
  app.add_option("--depth-cell", opt.depth_cell, "cell size of the depth maps [m]")->default_val(0.04);
  app.add_flag("--no-plots", no_plots, "skip gnuplot (data files are still written)");
  std::string views;
  app.add_option("--views", views,
                 "ParaView views to embed (a directory with views.json, written by tools/paraview-views; "
                 "default: REPORT_DIR/views when it has one)");
  app.set_version_flag("--version", overmps::buildinfo::versionLine("overmps-compare"));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    for (const auto& m : mps) opt.mps.push_back(parseMpsSpec(m));
    for (std::size_t k = 0; k < vof.size(); ++k) {
      const MpsRunSpec spec = parseMpsSpec(vof[k]);
      if (k == 0)
        opt.vof = spec.dir;
      else
        opt.more_vof.push_back(spec);
    }
    if (exp.empty())
      if (const char* env = std::getenv("OVERMPS_EXP_DATA"); env && *env) exp = env;
    if (!exp.empty()) opt.exp = exp;
    opt.provenance = overmps::buildinfo::provenance(argc, argv);
    opt.out = out;
    opt.plots = !no_plots;
    if (!surface_times.empty()) {
      opt.surface_times.clear();
      for (const auto& s : split(surface_times, ','))
        if (!s.empty()) opt.surface_times.push_back(parseNumber(s, "--surface-times", 0));
    }
    if (opt.mps.empty() && !opt.vof) {
      std::cerr << "overmps-compare: give at least one --mps run or a --vof case\n";
      return 2;
    }
    std::vector<Criterion> criteria;
    if (!criteria_file.empty()) criteria = readCriteria(criteria_file);  // fail early

    Comparison cmp(opt);
    cmp.load();
    cmp.compute();
    fs::create_directories(opt.out);
    if (opt.plots) cmp.plot();
    std::vector<CriterionResult> results;
    if (!criteria_file.empty()) results = evaluateCriteria(criteria, cmp.metrics());
    nlohmann::json metrics = cmp.metrics();
    // The ParaView pictures, when they were drawn (tools/paraview-views).
    const fs::path vdir = views.empty() ? opt.out / "views" : fs::path(views);
    if (fs::is_regular_file(vdir / "views.json")) {
      std::ifstream vin(vdir / "views.json");
      nlohmann::json v = nlohmann::json::parse(vin, nullptr, false);
      if (v.is_discarded() || !v.contains("views"))
        throw InputError(vdir / "views.json", "not a views.json of tools/paraview-views");
      metrics["views"] = {{"dir", fs::relative(fs::absolute(vdir), fs::absolute(opt.out)).string()},
                          {"views", v["views"]}};
    } else if (!views.empty()) {
      throw InputError(vdir / "views.json", "not found (--views)");
    }
    if (!criteria_file.empty()) {
      nlohmann::json cj = nlohmann::json::array();
      for (const auto& r : results)
        cj.push_back({{"name", r.name},
                      {"pass", r.pass},
                      {"value", r.value ? nlohmann::json(*r.value) : nullptr},
                      {"message", r.message}});
      metrics["criteria"] = {{"file", criteria_file}, {"results", cj}};
    }
    std::ofstream(opt.out / "metrics.json") << metrics.dump(2) << "\n";
    writeReport(opt.out / "report.md", metrics, cmp.plots(), results, !criteria_file.empty());
    writeHtmlReport(opt.out / "report.md", opt.out / "report.html");
    std::cout << "overmps-compare: wrote " << (opt.out / "metrics.json").string() << ", "
              << (opt.out / "report.md").string() << " and report.html (self-contained)\n";
    int failed = 0;
    for (const auto& r : results) {
      if (r.pass) continue;
      ++failed;
      std::cout << "FAIL " << r.name << ": " << r.message << "\n";
    }
    if (!results.empty()) std::cout << "criteria: " << results.size() - failed << " passed, " << failed << " failed\n";
    return failed ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "overmps-compare: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "overmps-compare: error: " << e.what() << "\n";
    return 2;
  }
}
