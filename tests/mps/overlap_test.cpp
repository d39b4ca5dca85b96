// The overlapping technique: the covered length of eqs. (12)-(15), and one-way coupling.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "output/Checkpoint.hpp"
#include "overlap/CoveredLength.hpp"
#include "overlap/Exchange.hpp"
#include "overlap/ImaginaryCells.hpp"
#include "overlap/PaperBand.hpp"
#include "scene/SceneLoader.hpp"
#include "sim/Factory.hpp"
#include "sim/Simulation.hpp"

using namespace overmps;

namespace {
/// The test oracle: the overlap of eqs. (12)-(15) as one formula,
/// l = max(0, min(x_r, x_c + R) - max(x_l, x_c - R)) (FACTS.md, "Reading notes").
double coveredLengthDirect(double x_l, double x_r, double x_c, double R) {
  return std::max(0.0, std::min(x_r, x_c + R) - std::max(x_l, x_c - R));
}
}  // namespace

// Hand-computed cases, one per branch; coarse cube half-edge R = 0.02, cell half-edge r = 0.01.
TEST(CoveredLength, EachBranchOfTheText) {
  const double R = 0.02;
  // d_min >= R: the cell [0.03, 0.05] lies beyond the cube [-0.02, 0.02].
  EXPECT_DOUBLE_EQ(coveredLength(0.03, 0.05, 0.0, R), 0.0);
  EXPECT_DOUBLE_EQ(coveredLength(-0.05, -0.03, 0.0, R), 0.0);
  // one side, d_max > R: cell [0.01, 0.03] sticks out; covered 0.02 - 0.01 = 0.01 (= R + r - d).
  EXPECT_NEAR(coveredLength(0.01, 0.03, 0.0, R), 0.01, 1e-15);
  EXPECT_NEAR(coveredLength(-0.035, -0.015, 0.0, R), 0.005, 1e-15);
  // one side, d_max <= R: cell [0.0, 0.02] inside the cube: 2r.
  EXPECT_NEAR(coveredLength(0.0, 0.02, 0.0, R), 0.02, 1e-15);
  EXPECT_NEAR(coveredLength(0.002, 0.018, 0.0, R), 0.016, 1e-15);
  // straddling, d_max > R: cell [-0.005, 0.025]: R + d_min = 0.02 + 0.005.
  EXPECT_NEAR(coveredLength(-0.005, 0.025, 0.0, R), 0.025, 1e-15);
  // straddling, d_max <= R: cell [-0.01, 0.01]: 2r.
  EXPECT_NEAR(coveredLength(-0.01, 0.01, 0.0, R), 0.02, 1e-15);
}

TEST(CoveredLength, EqualsTheDirectOverlapFormula) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.06, 0.06);
  for (int k = 0; k < 20000; ++k) {
    const double xl = u(rng), xc = u(rng), R = 0.02, r = 0.01;
    EXPECT_NEAR(coveredLength(xl, xl + 2 * r, xc, R), coveredLengthDirect(xl, xl + 2 * r, xc, R), 1e-15)
        << xl << " " << xc;
  }
}

// The coarse particles of an overlapping run equal, bit for bit, those of the same scene
// run without `overlap:` (fixed thread count): fine particles never act on coarse ones, with
// either band.
class CoarseUntouched : public ::testing::TestWithParam<const char*> {};
TEST_P(CoarseUntouched, ByTheFineLevel) {
  const std::string base = std::string(OVERMPS_CASES) + "/hydrostatic-overlap.yaml";
  Scene withFine = loadScene(base, {"time.end=0.05", std::string("overlap.band=") + GetParam()});
  Scene alone = withFine;
  alone.overlap.reset();
  Simulation a(withFine), b(alone);
  ASSERT_NE(a.fine(), nullptr);
  for (int k = 0; k < 8; ++k) {
    const double dt = a.nextDt();
    ASSERT_EQ(dt, b.nextDt());
    ASSERT_TRUE(a.step(dt));
    ASSERT_TRUE(b.step(dt));
  }
  const auto& pa = a.coarse().particles();
  const auto& pb = b.coarse().particles();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.pos[i], pb.pos[i]) << i;
    ASSERT_EQ(pa.vel[i], pb.vel[i]) << i;
    ASSERT_EQ(pa.p[i], pb.p[i]) << i;
  }
  EXPECT_GT(a.fine()->particles().count(Kind::Fluid), 0u);
}
INSTANTIATE_TEST_SUITE_P(Overlap, CoarseUntouched, ::testing::Values("buffer", "paper"));

namespace {
/// Still water (hydrostatic-overlap.yaml, band paper) with a linear pressure p = rho g (1 - z)
/// on every coarse and fine particle (positive everywhere, so that the coarse samples, moved
/// hydrostatically, read it exactly), the coarse level sampled at the imaginary cells and the
/// band's surface flags set, as the fine step has them before its PPE.
struct PaperBandSetUp {
  Scene scene;
  std::unique_ptr<Level> coarse, fine;
  std::unique_ptr<ImaginaryCells> cells;
  static double exact(const Vec3& x) { return 1000.0 * 9.8 * (1.0 - x.z()); }
  explicit PaperBandSetUp(const std::string& virtual_neighbour) {
    scene = loadScene(std::string(OVERMPS_CASES) + "/hydrostatic-overlap.yaml",
                      {"overlap.band=paper", "overlap.virtual_neighbour=" + virtual_neighbour});
    coarse = makeLevel(scene, scene.spacing, std::nullopt);
    coarse->prepare();
    for (std::size_t i = 0; i < coarse->particles().size(); ++i)
      coarse->particles().p[i] = exact(coarse->particles().pos[i]);
    Box clip = scene.overlap->region;
    clip.min.array() -= 3 * scene.overlap->spacing;
    clip.max.array() += 3 * scene.overlap->spacing;
    fine = makeLevel(scene, scene.overlap->spacing, clip);
    auto& f = fine->particles();
    std::vector<std::uint8_t> outside(f.size(), 0);
    for (std::size_t i = 0; i < f.size(); ++i)
      outside[i] = f.kind[i] == Kind::Fluid && !scene.overlap->region.contains(f.pos[i]);
    f.erase(outside);
    fine->prepare();
    for (std::size_t i = 0; i < f.size(); ++i) f.p[i] = exact(f.pos[i]);
    cells = std::make_unique<ImaginaryCells>(scene, *coarse);
    cells->sampleCoarse(1);
  }
};

/// hydrostatic-overlap.yaml under overlap.exchange: cells (a birth in every eligible covered
/// inflow cell, so that no books are needed) and `keys`: both levels, the coarse one sampled at
/// the imaginary cells, and a covered inflow cell k of an x face (with `mid_y`, within l_f of
/// the region's middle in y) emptied of its one fine particle; the fine lists are not built.
struct EmptiedInflowCell {
  Scene scene;
  std::unique_ptr<Level> coarse, fine;
  std::unique_ptr<ImaginaryCells> cells;
  std::size_t k = 0;
  std::ptrdiff_t emptied = 0;  // fine particles taken out of cell k (1 expected)
  EmptiedInflowCell(const std::vector<std::string>& keys, bool mid_y) {
    std::vector<std::string> all{"overlap.exchange=cells"};
    all.insert(all.end(), keys.begin(), keys.end());
    scene = loadScene(std::string(OVERMPS_CASES) + "/hydrostatic-overlap.yaml", all);
    coarse = makeLevel(scene, scene.spacing, std::nullopt);
    coarse->prepare();
    Box clip = scene.overlap->region;
    clip.min.array() -= 3 * scene.overlap->spacing;
    clip.max.array() += 3 * scene.overlap->spacing;
    fine = makeLevel(scene, scene.overlap->spacing, clip);
    cells = std::make_unique<ImaginaryCells>(scene, *coarse);
    cells->sampleCoarse(1);
    const double lf = cells->spacing(), y_mid = 0.5 * (scene.overlap->region.min.y() + scene.overlap->region.max.y());
    k = cells->size();
    for (std::size_t c = 0; c < cells->size() && k == cells->size(); ++c)
      if (cells->outer(c) && cells->covered(c) && cells->faces()[std::size_t(cells->face(c))].axis == 0 &&
          (!mid_y || std::abs(cells->centre(c).y() - y_mid) < lf))
        k = c;
    auto& f = fine->particles();
    std::vector<std::uint8_t> out(f.size(), 0);
    for (std::size_t i = 0; i < f.size() && k < cells->size(); ++i)
      out[i] = f.kind[i] == Kind::Fluid && cells->cellOf(f.pos[i]) == std::int64_t(k);
    emptied = std::count(out.begin(), out.end(), 1);
    f.erase(out);
  }
  /// A cell was found and held one fine particle.
  bool found() const { return k < cells->size() && emptied == 1; }
};
}  // namespace

// Eq. (16) with the virtual neighbour at the centroid of the missing part of the kernel: the
// corrected Laplacian sum_j (p_j - p_i) W_ij + (n0 - n_i)(p_virtual - p_i) of a linear pressure
// vanishes for every cut band particle (sum_j r_ij W_ij + (n0 - n_i) delta = 0), while the
// uncorrected sum does not. At the cell centre (the paper's choice) it does not vanish: a
// particle on the lattice sits at its cell's centre, so p_cell = p_i and (16) adds nothing
// (measured: the largest residual 1.12 (n0 - n_i) rho g l_f, as uncorrected; centroid 4e-14).
TEST(PaperBand, VirtualNeighbourAtTheCentroidMakesTheLaplacianExactForALinearPressure) {
  for (const char* where : {"centroid", "cell"}) {
    SCOPED_TRACE(where);
    PaperBandSetUp s(where);
    PaperBand band(*s.cells, true, std::string(where) == "centroid");
    band.afterSurface(*s.fine);
    std::vector<double> weight, pv;
    ASSERT_TRUE(band.ppeCorrection(*s.fine, weight, pv));
    const auto& p = s.fine->particles();
    const auto& c = s.fine->constants();
    std::size_t cut = 0;
    double worst = 0, uncorrected = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (weight[i] < 0.1 * c.n0_lap) continue;  // neighbourhood cut by a truncated face
      ++cut;
      EXPECT_GE(s.cells->cellOf(p.pos[i]), 0) << "corrected outside the imaginary cells";
      double lap = 0;
      for (auto j : s.fine->neighbors().of(i)) lap += (p.p[j] - p.p[i]) * c.w_lap((p.pos[j] - p.pos[i]).norm());
      const double corrected = lap + weight[i] * (pv[i] - p.p[i]);
      // The scale: the missing weight times the pressure change over a fine spacing.
      const double scale = weight[i] * 1000.0 * 9.8 * c.l0;
      worst = std::max(worst, std::abs(corrected) / scale);
      uncorrected = std::max(uncorrected, std::abs(lap) / scale);
    }
    EXPECT_GT(cut, 100u);
    EXPECT_GT(uncorrected, 0.3);  // the top face's particles miss the water above them
    if (std::string(where) == "centroid")
      EXPECT_LT(worst, 1e-9);
    else
      EXPECT_GT(worst, 0.05);
  }
}

// The exchange's books (overlap/Exchange.hpp) on a front that enters the region through a
// truncated face: overlap-overturn.yaml (coarse 0.05 m, fine 0.025 m, region [0, 1] x [0, 0.2]
// x [0, 0.7], the front through x = 1.0 from about 0.5 s on) to 0.7 s, single thread (20 s of
// CPU). With overlap.exchange: flux the fine water born through each face equals the coarse
// water that crossed it to within 2 % of what went through (measured: 0.1 of 1 155 fine
// particles); births in every empty covered inflow cell (exchange: cells, the method before) do
// not follow the coarse flux (measured: 239 of 1 155 too many; 107 with births at the cells'
// centres only), which the same measure sees.
namespace {
struct FaceBalance {
  double throughput = 0;  // coarse water through the face, in and out, in fine particles
  double imbalance = 0;   // (l_c/l_f)^3 (coarse in - out) - (fine in - out)
};
struct FrontRun {
  std::vector<FaceBalance> faces;
  double drift = 0;  // the fine-volume drift at the end
  double worst = 0;  // its largest magnitude after any coarse step once 200 fine particles exist
};
FrontRun runThroughFront(const std::string& exchange, const std::string& crossing = "cube",
                         const std::string& placement = "clear") {
  const std::string scene = std::string(OVERMPS_CASES) + "/../../tests/stress/scenes/overlap-overturn.yaml";
  Simulation sim(loadScene(scene, {"overlap.exchange=" + exchange, "overlap.crossing=" + crossing,
                                   "overlap.birth_placement=" + placement, "output.vtk_interval=0"}));
  FrontRun run;
  // A dry region costs nothing: until the front comes (after 0.4 s) the fine level is not stepped.
  const double explicitBefore = sim.overlap()->fine().times().explicit_s;
  while (sim.time() < 0.3 - 1e-9)
    if (!sim.step(sim.nextDt())) ADD_FAILURE() << "step failed at " << sim.time();
  EXPECT_EQ(sim.overlap()->fine().particles().count(Kind::Fluid), 0u);
  EXPECT_EQ(sim.overlap()->fine().times().explicit_s, explicitBefore);
  while (sim.time() < 0.7 - 1e-9) {
    if (!sim.step(sim.nextDt())) ADD_FAILURE() << "step failed at " << sim.time();
    if (sim.overlap()->fine().particles().count(Kind::Fluid) >= 200)
      run.worst = std::max(run.worst, std::abs(sim.overlap()->volumeDrift()));
  }
  EXPECT_GT(sim.overlap()->fine().times().explicit_s, explicitBefore);
  const auto& ex = sim.overlap()->exchange();
  const double ratio = 8.0;                           // (0.05 / 0.025)^3
  for (std::size_t s = 0; s + 1 < ex.sides(); ++s) {  // the last side: the tank walls
    const auto& t = ex.total()[s];
    run.faces.push_back(
        {ratio * (t.coarse_in + t.coarse_out), ratio * (t.coarse_in - t.coarse_out) - double(t.fine_in - t.fine_out)});
  }
  EXPECT_NEAR(ex.unattributed(), 0.0, 1e-9);  // every coarse particle that came or went crossed a side
  run.drift = sim.overlap()->volumeDrift();
  return run;
}
}  // namespace

TEST(Exchange, BirthsAndRemovalsBalanceTheCoarseFluxThroughEachFace) {
  const auto flux = runThroughFront("flux");
  ASSERT_EQ(flux.faces.size(), 2u);                // x = 1.0 and z = 0.7
  EXPECT_GT(flux.faces[0].throughput, 8.0 * 100);  // the front came through x = 1.0 (measured 118 coarse)
  for (std::size_t f = 0; f < flux.faces.size(); ++f)
    EXPECT_LE(std::abs(flux.faces[f].imbalance), 0.02 * flux.faces[f].throughput + 1.0) << "face " << f;
  EXPECT_LT(std::abs(flux.drift), 0.05);  // the rest: coarse particles in the walls (measured 0.3 %)

  // overlap.crossing: a coarse front comes in lattice sheets. Booked by centres, a whole sheet
  // is owed in one coarse step and, births only at the cells' centres, the fine level lags it
  // by the sub-steps its own sheets take to clear the inflow cells; booked by cubes (the
  // default) the water is owed as it crosses, and the drift stays small after every coarse
  // step, not only at the output times (measured: largest 0.23 % by cubes, 6.7 % by centres
  // with births at the centres; with birth_placement clear, the default, 0.23 and 0.00 %).
  EXPECT_LT(flux.worst, 0.02) << "measured " << flux.worst;
  const auto centre = runThroughFront("flux", "centre", "centre");
  EXPECT_GT(centre.worst, 2 * flux.worst) << "measured " << centre.worst;

  const auto before = runThroughFront("cells");
  EXPECT_GT(std::abs(before.faces[0].imbalance), 0.02 * before.faces[0].throughput + 1.0);  // the measure sees it
}

// The fine level loses the particles that leave the region after every sub-step. Its lists
// must then still be those of the particles that are there: the next explicit phase's viscous
// rows, and the searches between steps (the probes, the births' clearance). Erased without
// them, the rows and the cells kept the old indices: the viscous term was dropped for the
// whole level for one sub-step and the probes read the particles shifted into those indices.
TEST(FineRemoval, KeepsTheListsAFreshBuildFromTheSamePositionsWouldHave) {
  const Scene scene = loadScene(std::string(OVERMPS_CASES) + "/hydrostatic-overlap.yaml");
  Box clip = scene.overlap->region;
  clip.min.array() -= 3 * scene.overlap->spacing;
  clip.max.array() += 3 * scene.overlap->spacing;
  auto a = makeLevel(scene, scene.overlap->spacing, clip);
  auto& p = a->particles();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid) p.vel[i] = Vec3(u(rng), u(rng), u(rng));  // a viscous term to see
  a->prepare();
  std::vector<std::uint8_t> gone(p.size(), 0);
  std::vector<Vec3> removedAt;
  std::size_t fluid = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid && fluid++ % 5 == 0) gone[i] = 1, removedAt.push_back(p.pos[i]);
  a->removeParticles(gone);

  // The same level restored from a checkpoint builds its lists afresh from the positions of
  // the last build.
  CheckpointWriter w;
  a->save(w);
  auto b = makeLevel(scene, scene.overlap->spacing, clip);
  CheckpointReader r("(level a)", w.payload());
  b->load(r);
  const auto& q = b->particles();
  ASSERT_EQ(p.size(), q.size());
  EXPECT_TRUE(std::equal(a->cells().sortedIndices().begin(), a->cells().sortedIndices().end(),
                         b->cells().sortedIndices().begin(), b->cells().sortedIndices().end()));
  std::size_t rows = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const auto ra = a->neighbors().of(i), rb = b->neighbors().of(i);
    ASSERT_TRUE(std::equal(ra.begin(), ra.end(), rb.begin(), rb.end())) << "row " << i;
    ++rows;
  }
  EXPECT_EQ(rows, fluid - removedAt.size());
  // Around each removed particle a search finds exactly the particles now within reach.
  const double re = a->cells().cutoff();
  for (const auto& x : removedAt) {
    std::vector<std::int32_t> found, brute;
    a->cells().forEachWithin(p.pos, x, re, [&](std::int32_t j) { found.push_back(j); });
    for (std::size_t j = 0; j < p.size(); ++j)
      if ((p.pos[j] - x).squaredNorm() < re * re) brute.push_back(std::int32_t(j));
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, brute);
  }
  // The next step: the same from the kept lists as from the fresh ones, viscous term included.
  const auto sa = a->step(1e-3), sb = b->step(1e-3);
  EXPECT_LT(sa.energy.viscous, 0.0) << "the random velocities lose energy to viscosity";
  EXPECT_EQ(sa.energy.viscous, sb.energy.viscous);
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.vel[i], q.vel[i]) << i;
    ASSERT_EQ(p.pos[i], q.pos[i]) << i;
  }
}

// overlap.birth_placement: an empty inflow cell whose centre has a fine particle within the
// clearance (here one of the next cell's, moved 0.4 l_f toward it) takes no birth at its
// centre; placed "clear", it takes one at the nearest point of the cell's grid (l_f / 4 apart)
// that is clearance away from every fine particle.
TEST(Exchange, ClearPlacementFindsRoomInACellWhoseCentreIsTaken) {
  for (const char* placement : {"centre", "clear"}) {
    SCOPED_TRACE(placement);
    // A covered inflow cell away from the region's edges, emptied.
    EmptiedInflowCell set({std::string("overlap.birth_placement=") + placement}, true);
    const auto& scene = set.scene;
    auto& fine = set.fine;
    auto& f = fine->particles();
    ASSERT_TRUE(set.found());
    const auto& cells = *set.cells;
    const std::size_t k = set.k;
    const double lf = cells.spacing(), clear = scene.overlap->birth_clearance * lf;
    const Vec3 centre = cells.centre(k);
    // The next cell's particle in +y comes 0.4 l_f nearer (0.6 l_f from the centre), the one in
    // -y goes 0.2 l_f away: room at 0.25 l_f toward -y, none at the centre.
    std::size_t moved = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (f.kind[i] != Kind::Fluid) continue;
      for (double side : {1.0, -1.0})
        if ((f.pos[i] - (centre + Vec3(0, side * lf, 0))).norm() < 0.1 * lf)
          f.pos[i].y() += side > 0 ? -0.4 * lf : -0.2 * lf, ++moved;
    }
    ASSERT_EQ(moved, 2u);
    fine->prepare();  // the lists of these positions, as after a fine step
    Exchange ex(scene, cells, *set.coarse);
    const std::size_t before = f.size();
    ex.birth(*fine, 1e-3);
    std::vector<std::size_t> born;
    for (std::size_t i = before; i < f.size(); ++i)
      if (cells.cellOf(f.pos[i]) == std::int64_t(k)) born.push_back(i);
    if (std::string(placement) == "centre") {
      EXPECT_TRUE(born.empty()) << "born at a centre 0.6 l_f from a fine particle";
      continue;
    }
    ASSERT_EQ(born.size(), 1u);
    const Vec3 at = f.pos[born[0]];
    EXPECT_NEAR((at - centre).norm(), 0.25 * lf, 1e-12);  // the nearest grid point with room
    for (std::size_t i = 0; i < before; ++i)
      if (f.kind[i] == Kind::Fluid) {
        EXPECT_GE((f.pos[i] - at).norm(), clear) << i;
      }
  }
}

// The birth search reads the fine level's bins, which are those of its last neighbour build: a
// fine particle that moved since (the pressure step's correction comes after the build) into
// an empty cell's clearance from a bin the search would not visit must still keep the birth
// away. Here one is carried from the far end of the fine water to 0.6 l_f from the centre of
// an empty inflow cell after the lists were built.
TEST(Exchange, BirthSearchSeesAParticleThatMovedSinceTheListsWereBuilt) {
  EmptiedInflowCell set({"overlap.birth_placement=centre"}, false);
  auto& fine = set.fine;
  auto& f = fine->particles();
  ASSERT_TRUE(set.found());
  const auto& cells = *set.cells;
  const std::size_t k = set.k;
  const double lf = cells.spacing();
  const Vec3 centre = cells.centre(k);
  fine->prepare();  // the lists, before the move
  std::size_t far = f.size();
  double farthest = 0;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.kind[i] == Kind::Fluid && (f.pos[i] - centre).norm() > farthest)
      far = i, farthest = (f.pos[i] - centre).norm();
  ASSERT_GT(farthest, 3 * fine->cells().cutoff());  // binned well outside the search's cells
  f.pos[far] = centre + Vec3(0, 0.6 * lf, 0);
  Exchange ex(set.scene, cells, *set.coarse);
  const std::size_t before = f.size();
  ex.birth(*fine, 1e-3);
  for (std::size_t i = before; i < f.size(); ++i) {
    EXPECT_NE(cells.cellOf(f.pos[i]), std::int64_t(k)) << "born 0.6 l_f from a particle the bins hold elsewhere";
  }
}

// The region overlap.around builds around P1 and H2 (probe positions 6 coarse spacings out, off
// the fine lattice) has, on each truncated face, a layer of inflow cells at the face and a band
// band_layers cells deep: built at the raw box, the x = 1.232 face had its nearest cells 1.1 l_f
// in, so no inflow cell, two layers of band, and the film that came through bore nothing (the
// fine water 27 % short at 0.391 s; docs/validation.md, "The fine water's books").
TEST(ImaginaryCells, EveryFaceOfABuiltRegionHasItsInflowLayerAndFullBand) {
  const std::string scene = std::string(OVERMPS_CASES) + "/kleefsman-uni-coarse.yaml";
  Simulation sim(loadScene(
      scene, {"overlap.spacing=0.02", "overlap.around=[P1, H2]", "overlap.margin=6", "output.vtk_interval=0"}));
  const auto& cells = sim.overlap()->cells();
  ASSERT_EQ(cells.faces().size(), 5u);  // x and y, min and max, and the top; the floor is the tank's
  for (std::size_t f = 0; f < cells.faces().size(); ++f) {
    const auto& face = cells.faces()[f];
    SCOPED_TRACE("face " + std::to_string(f));
    std::size_t outer = 0;
    std::vector<long> layers;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (std::size_t(cells.face(k)) != f) continue;
      outer += cells.outer(k);
      const double depth = std::abs(cells.centre(k)[face.axis] - face.at) / cells.spacing();
      EXPECT_NEAR(depth - std::floor(depth), 0.5, 1e-9) << "a cell centre not half a cell off the face";
      layers.push_back(long(depth));
    }
    EXPECT_GT(outer, 100u);
    std::sort(layers.begin(), layers.end());
    layers.erase(std::unique(layers.begin(), layers.end()), layers.end());
    EXPECT_EQ(layers.size(), 3u);  // overlap.band_layers' default
  }
}

// overlap.fill: a region through the 0.55 m column of the Kleefsman tank. The coarse lattice
// (0.04 m) fills it with 14 layers (0.56 m), the fine one (0.02 m) with 27 (0.54 m): filled from
// the scene the fine level starts 1/28 short of the coarse water it is coupled to (the -3.6 %
// first row of the region through the column's foot, docs/validation.md); filled from the
// coarse cells it starts with that water to the particle, on its own lattice.
TEST(OverlapFill, FromTheCoarseCellsTheFineLevelStartsWithTheCoarseWater) {
  const std::string file = std::string(OVERMPS_CASES) + "/kleefsman-uni-coarse.yaml";
  auto start = [&](const std::string& fill) {
    return std::make_unique<Simulation>(
        loadScene(file, {"overlap.spacing=0.02", "overlap.region={min: [2.1, 0.22, 0.0], max: [2.6, 0.74, 0.7]}",
                         "overlap.fill=" + fill, "output.vtk_interval=0"}));
  };
  const auto scene = start("scene"), coarse = start("coarse");
  EXPECT_NEAR(scene->overlap()->volumeDrift(), -1.0 / 28, 1e-9);
  EXPECT_NEAR(coarse->overlap()->volumeDrift(), 0.0, 1e-9);
  const auto& a = scene->overlap()->fine().particles();
  const auto& b = coarse->overlap()->fine().particles();
  EXPECT_EQ(28 * a.count(Kind::Fluid), 27 * b.count(Kind::Fluid));
  double top = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.kind[i] != Kind::Fluid) continue;
    top = std::max(top, b.pos[i].z());
    for (int d = 0; d < 3; ++d) {  // on the fine lattice, min + (k + 1/2) 0.02
      const double k = b.pos[i][d] / 0.02 - 0.5;
      ASSERT_NEAR(k, std::round(k), 1e-9);
    }
  }
  EXPECT_NEAR(top, 0.55, 1e-9);  // the 28th fine layer, in the coarse top layer's cell [0.52, 0.56)
}
