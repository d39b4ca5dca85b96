// Bad input (issue 7): every scene in bad-scenes/ is the valid bad-input-base.yaml with one
// fault. `overmps run SCENE --out DIR` must exit 2 with a message holding each `# expect:`
// fragment of the file ({scene}: the scene's path, {out}: the --out path) and leave DIR
// absent (or as it was). Directives in a case file:
//   # expect: TEXT      a fragment the error message must contain (one or more)
//   # args: ARGS        extra arguments, split at spaces
//   # out: KIND         under-a-file | read-only | not-empty | /an/absolute/path
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "geometry/ParticleGenerator.hpp"
#include "scene/Footprint.hpp"
#include "scene/SceneLoader.hpp"
#include "support/support.hpp"

namespace fs = std::filesystem;
using namespace overmps;
using support::slurp;

namespace {
const fs::path kDir = BAD_INPUT_DIR;  // tests/stress
const std::string kBin = OVERMPS_BIN;

struct Case {
  std::string name;
  fs::path scene;
  std::vector<std::string> expect, args;
  std::string out;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.scene; }

Case readCase(const fs::path& scene) {
  Case c{scene.stem().string(), scene, {}, {}, ""};
  std::ifstream in(scene);
  auto after = [](const std::string& line, const std::string& tag) {
    return line.rfind(tag, 0) == 0 ? line.substr(tag.size()) : std::string("\x01");
  };
  for (std::string line; std::getline(in, line);) {
    if (auto v = after(line, "# expect: "); v != "\x01") c.expect.push_back(v);
    if (auto v = after(line, "# out: "); v != "\x01") c.out = v;
    if (auto v = after(line, "# args: "); v != "\x01") {
      std::stringstream ss(v);
      for (std::string a; ss >> a;) c.args.push_back(a);
    }
  }
  return c;
}

std::vector<Case> allCases() {
  std::vector<Case> cases;
  for (const auto& e : fs::directory_iterator(kDir / "bad-scenes"))
    if (e.path().extension() == ".yaml") cases.push_back(readCase(e.path()));
  std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.name < b.name; });
  return cases;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

/// Runs the binary; returns the exit code, the output in `log`.
int run(const std::vector<std::string>& args, std::string& log) {
  std::string cmd = support::shellQuote(kBin);
  for (const auto& a : args) cmd.append(" ").append(support::shellQuote(a));
  return support::runCommand(cmd, log);
}

class BadScene : public testing::TestWithParam<Case> {};

TEST_P(BadScene, ExitsTwoNamingTheFaultAndWritesNothing) {
  const Case& c = GetParam();
  ASSERT_FALSE(c.expect.empty()) << c.scene << " states no '# expect:' fragment";
  if (c.out == "read-only" && ::geteuid() == 0)
    GTEST_SKIP() << "root may write into a read-only directory; out-in-proc covers unwritable output as root";
  const fs::path tmp = support::scratchDir("bad", c.name);
  fs::create_directories(tmp);
  fs::path out = tmp / "out";
  fs::path guard;  // a file that must come out of the run unchanged
  if (c.out == "under-a-file") {
    guard = tmp / "a-file";
    std::ofstream(guard) << "not a directory\n";
    out = guard / "out";
  } else if (c.out == "read-only") {
    fs::create_directories(tmp / "ro");
    fs::permissions(tmp / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    out = tmp / "ro" / "out";
  } else if (c.out == "not-empty") {
    fs::create_directories(out);
    guard = out / "notes.txt";
    std::ofstream(guard) << "someone else's file\n";
  } else if (!c.out.empty()) {
    ASSERT_EQ(c.out[0], '/') << "unknown '# out:' kind " << c.out;
    out = c.out;
  }
  const std::string before = guard.empty() ? "" : slurp(guard);

  std::vector<std::string> args{"run", c.scene.string(), "--out", out.string()};
  args.insert(args.end(), c.args.begin(), c.args.end());
  std::string log;
  const int rc = run(args, log);
  EXPECT_EQ(rc, 2) << log;
  EXPECT_EQ(log.rfind("overmps: error: ", 0), 0u) << "the message is not the first thing printed:\n" << log;
  for (auto e : c.expect) {
    e = replaceAll(replaceAll(e, "{scene}", c.scene.string()), "{out}", out.string());
    EXPECT_NE(log.find(e), std::string::npos) << "expected '" << e << "' in:\n" << log;
  }
  // Nothing written: --out absent, or (not-empty) holding only what was there.
  if (c.out == "not-empty") {
    std::vector<fs::path> left;
    for (const auto& e : fs::directory_iterator(out)) left.push_back(e.path());
    EXPECT_EQ(left, std::vector<fs::path>{guard});
  } else {
    EXPECT_FALSE(fs::exists(out)) << out << " was created";
  }
  if (!guard.empty()) {
    EXPECT_EQ(slurp(guard), before);
  }
  if (c.out == "read-only") fs::permissions(tmp / "ro", fs::perms::owner_all);
  fs::remove_all(tmp);
  std::error_code ec;
  fs::remove(tmp.parent_path(), ec);  // when empty: ctest runs each case in a process of its own
}

INSTANTIATE_TEST_SUITE_P(Cases, BadScene, testing::ValuesIn(allCases()),
                         [](const testing::TestParamInfo<Case>& i) { return replaceAll(i.param.name, "-", "_"); });

// The expectations cannot quietly degrade: a fault in the scene names the file and a line
// (except an empty scene, which has none) or the --set override, an output fault names the
// --out path, a faulty option names the option.
TEST(BadSceneCases, AtLeastTwentyFiveAndEachNamesFileAndLine) {
  const auto cases = allCases();
  EXPECT_GE(cases.size(), 25u);
  const std::regex fileLine(R"(\{scene\}:[0-9]+:)"), fileSet(R"(\{scene\} \(--set )");
  for (const auto& c : cases) {
    const bool any = std::any_of(c.expect.begin(), c.expect.end(), [&](const std::string& e) {
      if (!c.out.empty()) return e.find("{out}") != std::string::npos;
      if (!c.args.empty() && c.args[0] != "--set") return e.rfind(c.args[0] + ": ", 0) == 0;
      if (c.name == "empty") return e.find("{scene}: ") == 0;
      return std::regex_search(e, fileLine) || std::regex_search(e, fileSet);
    });
    EXPECT_TRUE(any) << c.name << ": no expectation names the file and line, the override, the option or --out";
  }
}

// Each rejection is due to the fault alone: the scene they all break is accepted.
TEST(BadSceneCases, TheBaseSceneIsValid) {
  std::string log;
  EXPECT_EQ(run({"check", (kDir / "bad-input-base.yaml").string()}, log), 0) << log;
}

// The memory guard refuses on an estimate, so the estimate must be honest: particle counts of
// the shipped scenes' coarse levels as the generator makes them (fluid exact, walls and
// dummies within 2 %).
TEST(Footprint, ParticleCountsMatchTheGenerator) {
  for (const char* name : {"hydrostatic", "kleefsman-uni-coarse", "kleefsman-opt"}) {
    const Scene s = loadScene(std::string(OVERMPS_CASES) + "/" + name + ".yaml");
    const auto f = estimateFootprint(s, s.spacing, std::nullopt);
    const auto p =
        generateParticles({s.tank, s.open_top, s.obstacles, s.fluid, s.spacing, s.numerics.wall_layers, std::nullopt});
    EXPECT_EQ(f.fluid, double(p.count(Kind::Fluid))) << name;
    EXPECT_NEAR(f.wall, double(p.count(Kind::Wall)), 0.02 * f.wall) << name;
    EXPECT_NEAR(f.dummy, double(p.count(Kind::Dummy)), 0.02 * f.dummy) << name;
    EXPECT_GT(f.bytesPerParticle(), 300) << name;
  }
}

// A fine level: the estimate is its region full of water (what births can fill it with); in
// hydrostatic-overlap the region lies under water, so that is what the generator makes there.
// Walls and dummies are those the generator keeps within wall_layers fine spacings of it.
TEST(Footprint, FineLevelMatchesTheGenerator) {
  const Scene s = loadScene(std::string(OVERMPS_CASES) + "/hydrostatic-overlap.yaml");
  const auto& o = *s.overlap;
  const auto f = estimateFootprint(s, o.spacing, o.region);
  Box clip = o.region;
  clip.min.array() -= s.numerics.wall_layers * o.spacing;
  clip.max.array() += s.numerics.wall_layers * o.spacing;
  const auto p = generateParticles({s.tank, s.open_top, s.obstacles, s.fluid, o.spacing, s.numerics.wall_layers, clip});
  double inRegion = 0;
  for (std::size_t i = 0; i < p.size(); ++i) inRegion += p.kind[i] == Kind::Fluid && o.region.contains(p.pos[i]);
  EXPECT_EQ(f.fluid, inRegion);
  EXPECT_NEAR(f.wall + f.dummy, double(p.count(Kind::Wall) + p.count(Kind::Dummy)), 0.05 * (f.wall + f.dummy));
}

}  // namespace
