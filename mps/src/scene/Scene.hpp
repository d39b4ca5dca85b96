#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace overmps {

struct PressureProbe {
  std::string name;
  Vec3 position;
};

struct HeightProbe {
  std::string name;
  double x = 0, y = 0;
};

// The modes a scene names by a word. The words, in the order of the enumerators, are in the
// key table (scene/SceneKeys.cpp), which reads and prints them.
enum class Gradient { Minimum, Conservative, Difference };            ///< numerics.gradient
enum class Source { Mixed, HighOrder, HighOrderEcs };                 ///< numerics.source
enum class Shifting { None, Fickian, Optimised };                     ///< numerics.shifting
enum class WallModel { Ppe, Pushing, Neumann, Extrapolated };         ///< numerics.wall_pressure
enum class ObstacleWalls { Lattice, Faces };                          ///< numerics.obstacle_walls
enum class FreeSurface { Dirichlet, SpacePotential };                 ///< numerics.free_surface
enum class ViscosityForm { Laplacian, Residual, Approach, Closing };  ///< numerics.artificial_viscosity_form
enum class BandGradient { Difference, Conservative };                 ///< overlap.gradient
enum class VirtualNeighbour { Cell, Centroid };                       ///< overlap.virtual_neighbour
enum class Band { Buffer, Paper };                                    ///< overlap.band
enum class OverlapExchange { Flux, Cells };                           ///< overlap.exchange
enum class OverlapCrossing { Centre, Cube };                          ///< overlap.crossing
enum class ExchangeCells { Band, Inflow };                            ///< overlap.exchange_cells
enum class OverlapFill { Scene, Coarse };                             ///< overlap.fill
enum class BirthPlacement { Centre, Clear };                          ///< overlap.birth_placement
enum class VtkPrecision { Float32, Float64 };                         ///< output.vtk_precision

/// Bits of output.vtk_fields, the point arrays of a .vtu frame (bit i: the table's i-th word).
enum VtkField : unsigned {
  kVtkPressure = 1u << 0,
  kVtkVelocity = 1u << 1,
  kVtkType = 1u << 2,
  kVtkFreeSurface = 1u << 3,
  kVtkNumberDensity = 1u << 4,
  kVtkLevel = 1u << 5,
  kVtkAllFields = (1u << 6) - 1
};
/// Bit of a particle kind in output.vtk_types (bit i: Kind i).
constexpr unsigned vtkTypeBit(Kind k) { return 1u << unsigned(k); }

/// Numerical parameters the paper leaves open. The initializers are the scene keys' defaults;
/// each key's range, units and meaning are in scene/SceneKeys.cpp (docs/scene-keys.md).
/// Radii are in units of the particle spacing of the level they apply to.
struct Numerics {
  /// Kernel radius for n, surface detection, gradient, divergence. 2.5, not MLParticle's 2.1:
  /// with the minimum gradient, 2.5 was the radius at which still water stayed quiet
  /// (README, "Still water"); 2.4 and 2.1 let the lattice collapse.
  double re_number_density = 2.5;
  double re_laplacian = 2.5;           ///< kernel radius for the Laplacian (PPE and viscosity)
  double gamma = 0.01;                 ///< weight of the number-density term in the PPE (9)
  double surface_threshold = 0.9;      ///< alpha / |F|0 in (11)
  double surface_density_ratio = 0.8;  ///< also surface when n < ratio * n0 (isolated particles)
  double ppe_tolerance = 1.0e-6;       ///< relative residual of the CG solve
  int ppe_max_iterations = 2000;
  /// Edge of the cells that group the PPE unknowns into the aggregates of the two-level
  /// preconditioner, in spacings; 0: Jacobi alone (README, "Performance").
  double ppe_coarse_cell = 4.0;
  /// The cells grow beyond ppe_coarse_cell on large problems so that the coarse system, solved
  /// exactly at a cost ~ size^2, has about this many rows.
  int ppe_coarse_size = 2000;
  double compressibility = 4.5e-10;  ///< 1/Pa, water's; Ikeda et al. 2001 quasi-compressibility
  double collision_distance = 0.5;   ///< in spacings; pairs closer than this collide
  double restitution = 0.2;          ///< coefficient of the collision model (Lee et al. 2011)
  int wall_layers = 3;               ///< one wall layer and wall_layers-1 dummy layers
  /// Where an obstacle's wall and dummy particles sit: "lattice" (the tank's lattice points
  /// inside the box, so the first wall layer is up to 1.5 spacings inside a face that is not on
  /// a lattice mid-plane) or "faces" (a lattice of the box's own, its spacing per axis the
  /// box's size over a whole number of layers, so every face has its wall layer half a spacing
  /// inside it) (geometry/ParticleGenerator.hpp). "faces" is the right geometry but its P1
  /// peaks at 0.05-0.02 m converge no better and miss the 25 % at 0.04 m (+27 %; lattice +14 %)
  /// (docs/validation.md, "The box's walls at its faces").
  ObstacleWalls obstacle_walls = ObstacleWalls::Lattice;
  bool clamp_negative_pressure = true;
  double max_speed = 20.0;  ///< m/s; a particle faster than this means the run diverged
  /// Fluid particles through a wall (beyond its layers) are removed and counted; more than this
  /// fraction of the initial fluid particles gone so means the run diverged. A collapse loses
  /// hundreds within 0.1 s; the dam break at 0.04 m loses a few (README "Stability limits").
  double max_lost_fraction = 0.01;
  double probe_radius = 2.1;  ///< in spacings; Shepard mean of particle pressures for a probe
  /// Half-width of a height gauge's cloud-in-cell footprint, in spacings (probes/ProbeSampler.hpp):
  /// a whole number is exact on a resting lattice; a wider footprint averages out the ripple of
  /// a lattice the flow has stretched as it moves past the gauge (docs/validation.md, "Both
  /// dampings", the ripple on H4).
  double height_gauge_width = 1.0;
  int sort_interval = 20;  ///< steps between reorderings of the particles by cell
  /// Pressure gradient: "minimum" (p_i replaced by the neighbourhood's minimum, Koshizuka &
  /// Oka 1996), "conservative" (eq. 5 of the paper) or "difference" (eq. 4). Eq. (5) is a pair
  /// repulsion 2P W(r)/r under which the cubic lattice has growing shear modes that the PPE
  /// cannot see (mps/tools/lattice_stability.py): still water reached 2 m/s in 1 s.
  Gradient gradient = Gradient::Minimum;
  /// Multiply the gradient by the corrective matrix of Khayyer & Gotoh (2011), which makes it
  /// exact for a linear field on any neighbourhood (pressure/PressureGradient.hpp). With it,
  /// wave speed 20 and space_potential_scale 1, H4 is within 5 % of the measurement at 0.5 and
  /// 1 s at every spacing 0.05-0.02 m and the P1 1 ms peak +10 % at 0.03 and 0.02 m; without
  /// it the reservoir drains too slowly (H4 at 1 s +5.6 % at 0.02 m, +15 % at 0.04 m)
  /// (docs/validation.md, "The corrected gradient as the default"). It needs the space
  /// potential: under the Dirichlet surface it is unstable.
  bool gradient_correction = true;
  /// The corrective matrix is used where its inverse's smallest eigenvalue exceeds this times
  /// the full lattice's (below it the neighbourhood is a sheet or a splash), in (0, 1).
  double gradient_correction_threshold = 0.2;
  /// Where the corrective matrix is not used, the uncorrected gradient keeps the density floor
  /// (gradient_density_floor), so that a sheet or a splash is pushed by the neighbours it has;
  /// false: it falls back to d/n0 (Khayyer & Gotoh 2011), which slows the front at 0.02 m
  /// (docs/validation.md, "The corrected gradient's fallback keeps the density floor").
  bool gradient_correction_fallback_floor = true;
  /// PPE source: "mixed" (eq. (9)), "high_order" (Khayyer & Gotoh 2009) or "high_order_ecs"
  /// (with the error-compensating terms, Khayyer & Gotoh 2011) (pressure/SourceTerm.hpp).
  Source source = Source::Mixed;
  /// m/s; > 0: the source acts over max(dt, l0 / c) instead of dt (time-scale correction),
  /// so that the pressure does not scale with 1/dt once dt < l0/c; 0: off.
  /// 20 m/s is about five times the dam break's largest flow speed (the weakly compressible
  /// rule asks ten, Monaghan 1994): l0 / c is 2 ms at 0.04 m and 1 ms at 0.02 m, so it acts at
  /// the bench's steps of every spacing and takes the corrected gradient's first-contact
  /// overshoot out (P1 1 ms peak at 0.05-0.02 m: 40 m/s -41 / +56 / -24 / +35 %, 20 m/s
  /// -21 / +16 / -8 / +10 %; docs/validation.md, "The corrected gradient's fallback keeps
  /// the density floor").
  double pressure_wave_speed = 20.0;
  /// In spacings; > 0: dynamic stabilisation of pairs closer than this (Tsuruta et al. 2013).
  double ds_distance = 0.0;
  /// Particle shifting: "none", "fickian" (Lind et al. 2012) or "optimised" (Khayyer, Gotoh &
  /// Shimizu 2017) (regularisation/ParticleShifting.hpp).
  Shifting shifting = Shifting::None;
  /// A of the shifting's diffusion coefficient D = A l0 |u| dt (Skillen et al. 2013).
  double shifting_coefficient = 2.0;
  /// Wall and dummy pressures: "ppe" (wall particles solve the PPE, dummies extrapolate them),
  /// "pushing" (the same, a wall never pulls), "neumann" (solid neighbours mirror the fluid's
  /// pressure hydrostatically) or "extrapolated" (each solid the fluid's pressure at its mirror
  /// image across the face) (wall/WallPressure.hpp).
  WallModel wall_pressure = WallModel::Ppe;
  /// In spacings; > 0: fluid particle centres are kept this far from the tank's and the
  /// obstacles' faces, the velocity into a face removed (wall/WallGuard.hpp); 0: off.
  double wall_distance = 0.25;
  /// The free-surface condition: "dirichlet" (p = 0 on the particles the detector flags, eq.
  /// (11)) or "space_potential" (every particle solves the PPE; a thin neighbourhood gets a
  /// virtual neighbour at p = 0 for its missing weight, after Tsuruta et al. 2015, scaled so that
  /// p = 0 lies half a spacing above a flat surface layer; LevelConstants::spp_scale).
  FreeSurface free_surface = FreeSurface::SpacePotential;
  /// The space potential's virtual neighbour weighs this times the scale that is exact for the
  /// top layer of a lattice. Under the uncorrected gradient the layers below the top are short
  /// of n0 too and 2 was needed to bring still water's floor to +2.0 % of rho g h (1: +5.7 %);
  /// under the corrected gradient 1 puts it at -0.1 % (2: -2.8 %) (docs/validation.md,
  /// "The corrected gradient's fallback keeps the density floor").
  double space_potential_scale = 1.0;
  /// Under the space potential the minimum gradient's reference falls from p_min to 0 as n goes
  /// from n0 to (1 - this) n0 (pressure/PressureGradient.cpp); 0: it jumps to 0 below n0. 0.1
  /// holds the 0.025 m still water at 0.034 m/s (0: 0.087) and makes the 0.04 m P1 peak
  /// independent of halving the step (0: +9 %); H4 at 1 s is higher at 0.04 m
  /// (docs/validation.md, "Numerics: the variants", "The reference ramp as the default").
  double gradient_reference_ramp = 0.1;
  /// The uncorrected gradient divides by max(this n0, min(n_i, n0)) instead of n0, so that a
  /// particle short of neighbours (a free surface) is pushed by the mean of those it has
  /// (pressure/PressureGradient.hpp); 1: n0 (Koshizuka & Oka 1996). 0.3 with dummies_in_ppe:
  /// the dam break's face starts within 4 % of the small-time solution's acceleration (n0:
  /// 0.79-0.88 of it), and still water's top layer is supported without settling compressed
  /// (docs/validation.md, "The density floor and the dummies as the defaults").
  double gradient_density_floor = 0.3;
  /// Dummy neighbours enter the PPE rows with the hydrostatic p_d = p_i + rho g.(r_d - r_i)
  /// instead of being left out, so that a row next to the dummies is exact for a hydrostatic
  /// field (pressure/LaplacianPpe.cpp). With the floor it holds the 0.025 m still water the
  /// floor alone lets wander, and halving the step moves the 0.04 m P1 peak 9 % (floor alone:
  /// 24 points) (docs/validation.md, the same paragraph).
  bool dummies_in_ppe = true;
  /// alpha of an artificial viscosity nu_a = alpha l0 sqrt(|g| l0) added to the physical one
  /// (it damps the modes of a particle's size); 0: off.
  double artificial_viscosity = 0.2;
  /// The artificial viscosity also between fluid and wall particles (a wall friction). Measured
  /// (docs/validation.md): with it the P1 peak and still water are closer, without it H4 is.
  bool artificial_viscosity_at_walls = true;
  /// With artificial_viscosity_at_walls, its wall terms damp only the velocity along the
  /// wall's normal: a free-slip wall for the artificial term (viscosity/WallSlip.hpp).
  bool artificial_viscosity_wall_slip = false;
  /// The artificial viscosity's operator: "laplacian" (7), or "residual", among fluid
  /// particles the Laplacian of what a fitted linear velocity field leaves, which does not drag
  /// a surge front (viscosity/ResidualViscosity.hpp), or "approach", between approaching pairs
  /// only (viscosity/ApproachViscosity.hpp), or "closing", the Laplacian's terms of approaching
  /// pairs only (viscosity/ClosingViscosity.hpp); artificial_viscosity_at_walls adds the
  /// Laplacian's wall terms to the first two, the approach form's own to the third, the
  /// closing pairs' (slip as _wall_slip says) to the fourth.
  ViscosityForm artificial_viscosity_form = ViscosityForm::Laplacian;
  /// alpha of a Laplacian (7) artificial viscosity beside a form of its own (approach,
  /// residual, closing), its wall terms as artificial_viscosity_at_walls and _wall_slip say; with the
  /// Laplacian form it adds to artificial_viscosity. 0: none (docs/validation.md, "Both dampings").
  double artificial_viscosity_laplacian = 0.0;
};

/// A region of interest with finer particles (section 3 of the paper).
struct Overlap {
  double spacing = 0;
  Box region;
  /// Probe names the region is built around instead of a given `region`: their bounding box
  /// (a height probe's whole column up to the highest water) grown by `margin` coarse spacings
  /// and clipped to the tank (scene/SceneLoader.cpp, regionAround). 6 coarse spacings: around
  /// P1 and H2 of the Kleefsman tank the H2 error reaches its plateau there (3 gives the coarse
  /// run's; docs/performance.md, "The region around the probes").
  std::vector<std::string> around;
  double margin = 6.0;
  int band_layers = 3;  ///< depth of the imaginary cells along the truncated faces, in cells
  double chi0 = 0.5;    ///< a cell is covered by coarse fluid when chi = V_cover/V_cell > chi0
  /// Gradient in imaginary cells: "difference", eq. (17), p_j - p_cell; or "conservative", the
  /// paper's (18), p_j + p_cell, whose p_cell term pushes band particles out of the region:
  /// in still water it drained the region by 31 % in 0.3 s, (17) kept it within 3.2 %.
  BandGradient gradient = BandGradient::Difference;
  /// Where (16)'s virtual neighbour takes the coarse pressure: "cell" (the cell centre, the
  /// paper) or "centroid" (the weighted centroid of the missing part of the kernel, which
  /// makes the corrected Laplacian exact for a linear pressure; the gradient then gets the
  /// same virtual neighbour).
  VirtualNeighbour virtual_neighbour = VirtualNeighbour::Cell;
  double birth_clearance = 0.8;  ///< no birth within this many fine spacings of a fine particle
  /// Where in its cell a birth goes: "centre" (only there; refused when a fine particle is
  /// within birth_clearance of it) or "clear" (the point of a 3 x 3 x 3 grid over the cell,
  /// l_f / 4 apart, nearest the centre that has none within birth_clearance: the water a face
  /// owes is placed where the centre alone has no room; overlap/Exchange.hpp; docs/validation.md,
  /// "Room for a birth").
  BirthPlacement birth_placement = BirthPlacement::Clear;
  /// Coarse pressures sampled at a point are moved there hydrostatically (rho g.d) first.
  bool hydrostatic_sampling = true;
  /// Buffer band: the coarse pressure handed to the fine level is raised by rho |g| times this
  /// depth [m] where it is wet. The coarse surface particles carry p = 0 half a coarse spacing
  /// below the surface, the fine ones half a fine spacing: (l_c - l_f) / 2 lines the two up.
  /// 0 (default) hands the coarse pressure over as it is (README, "To 4 s").
  double band_pressure_shift = 0.0;
  /// The fine particles in covered imaginary cells: "buffer" (they take the coarse pressure as
  /// a Dirichlet value for the inner fine PPE and move with the coarse velocity) or "paper"
  /// (they are solved with (16) and moved by (17)/(18)). Measured in still water
  /// (README, "Overlap: the band"): "paper" lets the fine floor pressure swing by thousands
  /// of Pa and diverges within 0.4 s at a stable time step; "buffer" holds it.
  Band band = Band::Buffer;
  /// Births and removals: "flux" (they balance the coarse water that crossed each face,
  /// overlap/Exchange.hpp) or "cells" (a birth in every empty covered inflow cell, removal of
  /// every fine particle outside the box: the method before, whose fine water grew by 17 % while
  /// the flow came in; docs/validation.md, "Overlapping MPS").
  OverlapExchange exchange = OverlapExchange::Flux;
  /// When a coarse particle's water goes on the books of a face (and into the volume drift):
  /// "centre" (all of it when its centre crosses) or "cube" (as its cube of edge l_c crosses,
  /// in proportion; overlap/Exchange.hpp). A coarse front comes in lattice sheets; counted by
  /// centres, a sheet is owed at once and the fine level lags it by the time its own sheets
  /// take to clear the inflow cells (docs/validation.md, "The fine water's books").
  OverlapCrossing crossing = OverlapCrossing::Cube;
  /// Where exchange: flux bears and takes back what a face owes: "band" (births in its inflow
  /// cells, then the holes of its band, wherever the coarse level has any cover, chi > 0;
  /// removals of any fine particle in its band, nearest to the face first) or "inflow" (the
  /// method before: holes only where covered, chi > chi_0, removals only in covered inflow
  /// cells; a thin coarse layer leaving through a face covers none, and the water it owed
  /// stayed owed: docs/validation.md, "The fine water's books").
  ExchangeCells exchange_cells = ExchangeCells::Band;
  /// The fine water at t = 0: "coarse" (the cells of the coarse particles that fill the scene's
  /// fluid boxes, so that the fine level starts with the coarse water it is coupled to and the
  /// volume drift at 0: a 0.55 m column is 14 coarse layers of 0.04 m, 0.56 m, but 27 fine ones
  /// of 0.02 m, 0.54 m) or "scene" (the boxes on the fine lattice, as a uniform fine run fills
  /// them; docs/validation.md, "The fine level's first fill").
  OverlapFill fill = OverlapFill::Coarse;
  /// Time-step cap of the fine level; 0: time.max_dt scaled by spacing / resolution.spacing
  /// (the stable step of a level shrinks with its spacing: README, "Still water").
  double max_dt = 0;
};

/// A scene after loading and validation: every value resolved, defaults filled in. The
/// initializers are the defaults of the scene keys (scene/SceneKeys.cpp).
struct Scene {
  std::string file;  ///< where it was read from
  std::string name;
  double density = 1000.0;
  double viscosity = 1.01e-6;
  Vec3 gravity{0.0, 0.0, -9.8};
  Box tank;
  bool open_top = true;
  std::vector<Box> obstacles;
  std::vector<Box> fluid;
  double spacing = 0;
  double end_time = 0;
  double courant = 0.2;
  double max_dt = 1.0e-3;
  std::vector<PressureProbe> pressure_probes;
  std::vector<HeightProbe> height_probes;
  double vtk_interval = 0;  ///< 0: no VTK output
  /// s of simulated time between rows of run.json "diagnostics" (energies, fluid extent); 0: none.
  double diagnostics_interval = 0.01;
  unsigned vtk_fields = kVtkAllFields;
  unsigned vtk_types = vtkTypeBit(Kind::Fluid);  ///< walls and dummies are the tank's; fluid is what one looks at
  VtkPrecision vtk_precision = VtkPrecision::Float32;
  /// DIR/checkpoint.bin is rewritten every checkpoint_steps steps and every checkpoint_wall_s
  /// seconds of wall time (0 turns either off), at t = 0, at the end and on SIGINT/SIGTERM.
  int checkpoint_steps = 0;
  double checkpoint_wall_s = 60.0;
  Numerics numerics;
  std::optional<Overlap> overlap;
};

}  // namespace overmps
