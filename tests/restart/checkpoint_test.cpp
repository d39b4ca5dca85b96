// Checkpoints: the file format refuses what it cannot trust, and a simulation restored from a
// checkpoint repeats the continuous one to the last bit (same thread count).
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "output/Checkpoint.hpp"
#include "scene/SceneLoader.hpp"
#include "sim/Simulation.hpp"
#include "support/support.hpp"

namespace fs = std::filesystem;
using namespace overmps;

namespace {

using support::slurp;
/// A directory of its own for one test, removed at the end of it.
using Scratch = support::TempDir;
void spit(const fs::path& f, const std::string& text) { support::writeFile(f, text); }

/// The message of the CheckpointError that reading `file` throws ("" when none is thrown).
std::string refusal(const fs::path& file) {
  try {
    CheckpointReader r(file);
    return "";
  } catch (const CheckpointError& e) {
    return e.what();
  }
}

fs::path sample(const fs::path& dir) {
  CheckpointWriter w;
  w.tag("TEST");
  w.put(3.25);
  w.put(std::vector<Vec3>{Vec3(1, 2, 3), Vec3(-4, 5e-300, 6)});
  w.put(std::string("hello"));
  const auto f = dir / "checkpoint.bin";
  w.save(f);
  return f;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

/// Every array of two levels' particles, bit for bit.
void expectSameParticles(const Particles& a, const Particles& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_TRUE(sameBits(a.pos, b.pos)) << what << ": positions";
  EXPECT_TRUE(sameBits(a.vel, b.vel)) << what << ": velocities";
  EXPECT_TRUE(sameBits(a.p, b.p)) << what << ": pressures";
  EXPECT_TRUE(sameBits(a.n, b.n)) << what << ": number densities";
  EXPECT_TRUE(sameBits(a.kind, b.kind)) << what << ": kinds";
  EXPECT_TRUE(sameBits(a.surface, b.surface)) << what << ": surface flags";
  EXPECT_TRUE(sameBits(a.wall_ref, b.wall_ref)) << what << ": wall references";
}

}  // namespace

TEST(CheckpointFile, ReadsBackWhatWasWritten) {
  const Scratch dir("overmps_ckpt_roundtrip");
  const auto f = sample(dir);
  CheckpointReader r(f);
  r.tag("TEST");
  double x;
  std::vector<Vec3> v;
  std::string s;
  r.get(x);
  r.get(v);
  r.get(s);
  r.finish();
  EXPECT_EQ(x, 3.25);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1], Vec3(-4, 5e-300, 6));
  EXPECT_EQ(s, "hello");
}

TEST(CheckpointFile, RefusesCorruptTruncatedOrForeignFiles) {
  const Scratch dir("overmps_ckpt_corrupt");
  const auto f = sample(dir);
  const std::string good = slurp(f);
  ASSERT_EQ(refusal(f), "");

  std::string flipped = good;
  flipped[checkpoint::kHeaderSize + 9] ^= 0x10;  // one bit of a payload value
  spit(f, flipped);
  EXPECT_NE(refusal(f).find("checksum"), std::string::npos) << refusal(f);

  spit(f, good.substr(0, good.size() - 3));
  EXPECT_NE(refusal(f).find("truncated"), std::string::npos) << refusal(f);

  std::string version = good;
  version[8] = 99;  // the u32 version after the magic
  spit(f, version);
  EXPECT_NE(refusal(f).find("version 99"), std::string::npos) << refusal(f);

  spit(f, "time,floor\n0,1\n");
  EXPECT_NE(refusal(f).find("not an overmps checkpoint"), std::string::npos) << refusal(f);
  EXPECT_NE(refusal(f).find(f.string()), std::string::npos) << "the message names the file";

  spit(f, good);
  CheckpointReader r(f);
  EXPECT_THROW(r.tag("PART"), CheckpointError) << "a section out of order is refused";
}

// A small dam break (a 0.25 m column in the 0.6 m tank of hydrostatic.yaml) whose front runs
// into a fine region and out through its face at x = 0.4 (from 0.2 s on): fast particles, births and
// removals, and (max_dt 5 ms) coarse steps the fine level takes in two sub-steps,
// interpolating the coarse samples in time. Viscous
// (0.01 m2/s) so that the viscous term weighs in the bits.
namespace {
const char* kDamBreak = R"(name: dam-break-overlap
physics: {viscosity: 0.01}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [0.6, 0.3, 0.6], open_top: true}
fluid:
  - {min: [0.0, 0.0, 0.0], max: [0.25, 0.3, 0.4]}
resolution: {spacing: 0.05}
time: {end: 0.2, courant: 0.2, max_dt: 5.0e-3}
probes:
  pressure: {wall: [0.6, 0.15, 0.05]}
overlap:
  spacing: 0.025
  region: {min: [0.2, 0.0, 0.0], max: [0.4, 0.3, 0.3]}
)";

Scene testScene(const std::string& name) {
  const std::vector<std::string> sets{"numerics.sort_interval=3"};
  if (name == "dam-break-overlap") return loadSceneFromString(kDamBreak, name, sets);
  return loadScene(std::string(OVERMPS_CASES) + "/" + name, sets);
}
}  // namespace

struct RestartCase {
  const char* scene;
  int n, k;     // steps in all, steps before the checkpoint
  bool births;  // births and removals on both sides of the checkpoint (asserted)
};

void PrintTo(const RestartCase& c, std::ostream* os) {
  *os << c.scene << ", " << c.k << " + " << c.n - c.k << " steps";
}

// Runs a scene for n steps without a break and, from a second simulation of the same scene,
// k steps, a checkpoint, a third simulation restored from it, n - k steps. The sort interval
// is 3 so that reorderings of the particles fall after the restart too.
class Restart : public ::testing::TestWithParam<RestartCase> {};

TEST_P(Restart, RepeatsTheContinuousRunBitForBit) {
  const auto [name, n, k, births] = GetParam();
  const Scene scene = testScene(name);
  const Scratch dir(std::string("overmps_ckpt_restart_") + name);

  Simulation a(scene);
  for (int s = 0; s < n; ++s) ASSERT_TRUE(a.step(a.nextDt()));

  Simulation b(scene);
  for (int s = 0; s < k; ++s) ASSERT_TRUE(b.step(b.nextDt()));
  CheckpointWriter w;
  b.save(w);
  w.save(dir / "checkpoint.bin");
  const long birthsBefore = b.overlap() ? b.overlap()->stats().births : 0;
  const long removalsBefore = b.overlap() ? b.overlap()->stats().removals : 0;

  Simulation c(scene);
  CheckpointReader r(dir / "checkpoint.bin");
  c.load(r);
  r.finish();
  EXPECT_EQ(c.time(), b.time());
  for (int s = k; s < n; ++s) ASSERT_TRUE(c.step(c.nextDt()));

  EXPECT_EQ(c.time(), a.time());
  EXPECT_EQ(c.stats().steps, a.stats().steps);
  EXPECT_EQ(c.stats().ppe_iterations_sum, a.stats().ppe_iterations_sum);
  expectSameParticles(a.coarse().particles(), c.coarse().particles(), "coarse");
  ASSERT_EQ(a.fine() != nullptr, c.fine() != nullptr);
  if (a.fine()) {
    expectSameParticles(a.fine()->particles(), c.fine()->particles(), "fine");
    EXPECT_EQ(c.overlap()->stats().births, a.overlap()->stats().births);
    EXPECT_EQ(c.overlap()->stats().removals, a.overlap()->stats().removals);
    EXPECT_EQ(c.overlap()->stats().history.size(), a.overlap()->stats().history.size());
  }
  if (births) {
    EXPECT_GT(birthsBefore, 0) << "births before the restart";
    EXPECT_GT(a.overlap()->stats().births, birthsBefore) << "births after the restart";
    EXPECT_GT(a.overlap()->stats().removals, removalsBefore) << "removals after the restart";
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, Restart,
                         ::testing::Values(RestartCase{"hydrostatic.yaml", 40, 17, false},
                                           RestartCase{"hydrostatic-overlap.yaml", 50, 31,
                                                       false},  // still water: the buffer band births none
                                           RestartCase{"dam-break-overlap", 60, 50, true}),
                         [](const auto& info) {
                           std::string s = info.param.scene;
                           for (auto& ch : s)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return s;
                         });

TEST(Restart, RefusesACheckpointOfAnotherScene) {
  const Scratch dir("overmps_ckpt_other_scene");
  const std::string cases = OVERMPS_CASES;
  Simulation b(loadScene(cases + "/hydrostatic.yaml"));
  ASSERT_TRUE(b.step(b.nextDt()));
  CheckpointWriter w;
  b.save(w);
  w.save(dir / "checkpoint.bin");
  for (const auto& other :
       {loadScene(cases + "/hydrostatic-overlap.yaml"), loadScene(cases + "/hydrostatic.yaml", {"time.courant=0.3"})}) {
    Simulation c(other);
    CheckpointReader r(dir / "checkpoint.bin");
    try {
      c.load(r);
      ADD_FAILURE() << "loaded a checkpoint of another scene";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find("another scene"), std::string::npos) << e.what();
    }
  }
}

// The next step's viscous term and the coupling's searches use the neighbour lists and cell
// bins of the last build, made at the predicted positions r*, not at the corrected ones the
// particles hold at the checkpoint: a restored level has the very same lists.
TEST(Restart, RestoresTheNeighbourListsTheNextStepUses) {
  const Scene scene = testScene("dam-break-overlap");
  const Scratch dir("overmps_ckpt_lists");
  Simulation b(scene);
  for (int s = 0; s < 23; ++s) ASSERT_TRUE(b.step(b.nextDt()));
  CheckpointWriter w;
  b.save(w);
  w.save(dir / "checkpoint.bin");
  Simulation c(scene);
  CheckpointReader r(dir / "checkpoint.bin");
  c.load(r);
  using Pair = std::pair<const Level*, const Level*>;
  for (const auto& [lb, lc] : {Pair{&b.coarse(), &c.coarse()}, Pair{b.fine(), c.fine()}}) {
    EXPECT_TRUE(sameBits(lb->neighbors().start, lc->neighbors().start));
    EXPECT_TRUE(sameBits(lb->neighbors().index, lc->neighbors().index));
    EXPECT_TRUE(sameBits(lb->cells().sortedIndices(), lc->cells().sortedIndices()));
    EXPECT_TRUE(sameBits(lb->active(), lc->active()));
  }
}

// The checkpoint keys are validated like every other: file, line and key in the message.
TEST(CheckpointKeys, BadValuesNameFileLineAndKey) {
  const std::string head = R"(name: keys
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [0.6, 0.3, 0.6]}
fluid:
  - {min: [0.0, 0.0, 0.0], max: [0.6, 0.3, 0.4]}
resolution: {spacing: 0.05}
time: {end: 1.0}
output:
)";
  const Scene ok = loadSceneFromString(head + "  checkpoint_steps: 25\n  checkpoint_wall_s: 0\n", "keys.yaml");
  EXPECT_EQ(ok.checkpoint_steps, 25);
  EXPECT_EQ(ok.checkpoint_wall_s, 0.0);
  EXPECT_EQ(loadSceneFromString(head + "  vtk_interval: 0.1\n", "keys.yaml").checkpoint_wall_s, 60.0)
      << "the default: every minute of wall time";
  for (const auto& [line, key] :
       std::vector<std::pair<std::string, std::string>>{{"  checkpoint_steps: -1\n", "output.checkpoint_steps"},
                                                        {"  checkpoint_steps: 2.5\n", "output.checkpoint_steps"},
                                                        {"  checkpoint_steps: ten\n", "output.checkpoint_steps"},
                                                        {"  checkpoint_wall_s: -5\n", "output.checkpoint_wall_s"},
                                                        {"  checkpoint_wall_s: .inf\n", "output.checkpoint_wall_s"},
                                                        {"  checkpoint_wal_s: 5\n", "output.checkpoint_wal_s"}}) {
    try {
      loadSceneFromString(head + line, "keys.yaml");
      ADD_FAILURE() << "accepted " << line;
    } catch (const SceneError& e) {
      EXPECT_EQ(e.file(), "keys.yaml") << e.what();
      EXPECT_EQ(e.line(), 9) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
    }
  }
}
