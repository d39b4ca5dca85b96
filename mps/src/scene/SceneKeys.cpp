// The scene keys: one row per key, the only place a key is defined.
//
// The loader (SceneLoader.cpp) reads and checks every key from this table, sceneToJson prints
// the resolved scene from it (run.json, `overmps check`), and `overmps schema` writes the JSON
// Schema and, with --markdown, docs/scene-keys.md from it. A key's default is the initializer of
// its field in scene/Scene.hpp, read through the row's accessor, never written twice.
//
// To add a key:
//   1. add the field with its default to the struct in scene/Scene.hpp (a mode: an enum there);
//   2. add a row below, after its section's row (the order is the order of run.json):
//        {"numerics.my_key", SCENE_FIELD(numerics.my_key), positive(), "m", "what it does"},
//      a mode: {"numerics.my_mode", SCENE_CHOICE(numerics.my_mode, "word0", "word1"), ...}
//      with the words in the order of the enumerators; a list of words stored as bits:
//      SCENE_FLAGS(member, "word0", ...) (bit i: word i); a required key ends with `, true`;
//   3. regenerate the docs: build/bin/overmps schema --markdown > docs/scene-keys.md
//      (ctest `SceneKeys.DocsAreGenerated` fails until they match).
// Checks between keys (blocks inside the tank, ...) stay in SceneLoader.cpp's validate().
#include "scene/SceneKeys.hpp"

#include <cstdio>

namespace overmps {

// clang-format reads the lambdas in these macros as expressions and scatters them.
// clang-format off
#define SCENE_FIELD(member) +[](Scene& s) -> auto& { return s.member; }
#define SCENE_CHOICE(member, ...)                                                              \
  Choice {                                                                                     \
    +[](const Scene& s) { return static_cast<int>(s.member); },                                \
        +[](Scene& s, int v) { s.member = static_cast<std::remove_cvref_t<decltype(s.member)>>(v); }, \
    { __VA_ARGS__ }                                                                            \
  }

#define SCENE_FLAGS(member, ...) \
  ChoiceSet { +[](Scene& s) -> unsigned& { return s.member; }, { __VA_ARGS__ } }
// clang-format on

namespace {

const Section kAlways{};
const Section kOverlap{+[](Scene& s) { s.overlap.emplace(); }, +[](const Scene& s) { return s.overlap.has_value(); }};

std::vector<SceneKey> makeTable() {
  return {
      {"name", SCENE_FIELD(name), nonEmpty(), "", "the scene's name: run.json, the comparison's labels", true},

      {"physics", kAlways, any(), "", "the fluid"},
      {"physics.density", SCENE_FIELD(density), positive(), "kg/m3", "density"},
      {"physics.viscosity", SCENE_FIELD(viscosity), nonNegative(), "m2/s", "kinematic viscosity"},
      {"physics.gravity", SCENE_FIELD(gravity), any(), "m/s2", "gravity"},

      {"geometry", kAlways, any(), "", "the tank and what stands in it", true},
      {"geometry.tank", SCENE_FIELD(tank), any(), "m", "the tank's inside, walls on every face but an open top", true},
      {"geometry.tank.open_top", SCENE_FIELD(open_top), any(), "",
       "no roof: water over the rim is removed and counted (run.json lost.over_rim)"},
      {"geometry.obstacles", SCENE_FIELD(obstacles), any(), "m", "solid boxes in the tank (walls all round)"},

      {"fluid", SCENE_FIELD(fluid), nonEmpty(), "m", "the water at rest at t = 0, as boxes filled on the lattice",
       true},

      {"resolution", kAlways, any(), "", "the particles", true},
      {"resolution.spacing", SCENE_FIELD(spacing), positive(), "m", "particle spacing l0 (the coarse level's)", true},

      {"time", kAlways, any(), "", "the time loop", true},
      {"time.end", SCENE_FIELD(end_time), positive(), "s", "simulated end time (--end-time overrides it)", true},
      {"time.courant", SCENE_FIELD(courant), positiveAtMost(1), "", "dt = min(max_dt, courant l0 / max |u|)"},
      {"time.max_dt", SCENE_FIELD(max_dt), positive(), "s", "largest time step"},

      {"probes", kAlways, any(), "", "probes.csv's columns, in this order"},
      {"probes.pressure", SCENE_FIELD(pressure_probes), any(), "m",
       "name: [x, y, z]; Shepard mean of the particle pressures within numerics.probe_radius (Pa, gauge)"},
      {"probes.height", SCENE_FIELD(height_probes), any(), "m",
       "name: [x, y]; water height of the column at (x, y) above the floor (m)"},

      {"output", kAlways, any(), "", "what a run writes besides probes.csv and run.json"},
      {"output.vtk_interval", SCENE_FIELD(vtk_interval), nonNegative(), "s",
       "simulated time between .vtu frames (the step lands on them); 0: none"},
      {"output.vtk_fields",
       SCENE_FLAGS(vtk_fields, "pressure", "velocity", "type", "free_surface", "number_density", "level"), any(), "",
       "point arrays of the .vtu frames (overmps-compare needs type, free_surface and level)"},
      {"output.vtk_types", SCENE_FLAGS(vtk_types, "fluid", "wall", "dummy"), nonEmpty(), "",
       "particle kinds in the .vtu frames"},
      {"output.vtk_precision", SCENE_CHOICE(vtk_precision, "float32", "float64"), any(), "",
       "positions, pressure, velocity and number density in the .vtu frames"},
      {"output.checkpoint_steps", SCENE_FIELD(checkpoint_steps), closed(0, 1e9), "steps",
       "checkpoint.bin every this many steps; 0: off"},
      {"output.checkpoint_wall_s", SCENE_FIELD(checkpoint_wall_s), nonNegative(), "s",
       "checkpoint.bin every this many seconds of wall time; 0: off"},
      {"output.diagnostics_interval", SCENE_FIELD(diagnostics_interval), nonNegative(), "s",
       "simulated time between rows of run.json diagnostics (energies, fluid extent, speed); 0: none"},

      {"numerics", kAlways, any(), "", "what the paper leaves open (docs/numerics.md)"},
      {"numerics.re_number_density", SCENE_FIELD(numerics.re_number_density), closed(1, 8), "spacings",
       "kernel radius for n, free surface, gradient, divergence"},
      {"numerics.re_laplacian", SCENE_FIELD(numerics.re_laplacian), closed(1, 8), "spacings",
       "kernel radius for the Laplacian (PPE, viscosity)"},
      {"numerics.gamma", SCENE_FIELD(numerics.gamma), closed(0, 1), "",
       "weight of the number-density term in the mixed PPE source, eq. (9)"},
      {"numerics.surface_threshold", SCENE_FIELD(numerics.surface_threshold), positive(), "",
       "free surface where |F| > this times |F|0, eq. (11)"},
      {"numerics.surface_density_ratio", SCENE_FIELD(numerics.surface_density_ratio), nonNegative(), "",
       "free surface also where n < this times n0"},
      {"numerics.ppe_tolerance", SCENE_FIELD(numerics.ppe_tolerance), positive(), "",
       "relative residual at which CG stops"},
      {"numerics.ppe_max_iterations", SCENE_FIELD(numerics.ppe_max_iterations), closed(1, 1e6), "",
       "CG iterations at most per solve"},
      {"numerics.ppe_coarse_cell", SCENE_FIELD(numerics.ppe_coarse_cell), zeroOrAtLeast(1), "spacings",
       "edge of the cells that aggregate the PPE unknowns for the coarse correction; 0: Jacobi alone"},
      {"numerics.ppe_coarse_size", SCENE_FIELD(numerics.ppe_coarse_size), closed(1, 1e6), "",
       "rows of the coarse system to aim at (cells grow on large problems)"},
      {"numerics.compressibility", SCENE_FIELD(numerics.compressibility), nonNegative(), "1/Pa",
       "quasi-compressibility in the PPE (Ikeda et al. 2001)"},
      {"numerics.collision_distance", SCENE_FIELD(numerics.collision_distance), nonNegative(), "spacings",
       "pairs closer than this collide"},
      {"numerics.restitution", SCENE_FIELD(numerics.restitution), nonNegative(), "",
       "restitution of the collision model (Lee et al. 2011)"},
      {"numerics.wall_layers", SCENE_FIELD(numerics.wall_layers), closed(2, 8), "",
       "particle layers of a wall: one wall layer, the rest dummies"},
      {"numerics.obstacle_walls", SCENE_CHOICE(numerics.obstacle_walls, "lattice", "faces"), any(), "",
       "an obstacle's wall particles: the tank's lattice points in it; a lattice of its own, a layer under each face"},
      {"numerics.clamp_negative_pressure", SCENE_FIELD(numerics.clamp_negative_pressure), any(), "",
       "negative PPE pressures set to 0"},
      {"numerics.max_speed", SCENE_FIELD(numerics.max_speed), positive(), "m/s",
       "a fluid particle faster than this: the run diverged (exit 3)"},
      {"numerics.max_lost_fraction", SCENE_FIELD(numerics.max_lost_fraction), closed(0, 1), "",
       "more than this fraction of the fluid through walls: the run diverged (exit 3)"},
      {"numerics.probe_radius", SCENE_FIELD(numerics.probe_radius), closed(0.5, 8), "spacings",
       "radius of a pressure probe's Shepard mean"},
      {"numerics.height_gauge_width", SCENE_FIELD(numerics.height_gauge_width), closed(1, 8), "spacings",
       "half-width of a height gauge's cloud-in-cell footprint"},
      {"numerics.sort_interval", SCENE_FIELD(numerics.sort_interval), closed(0, 1e6), "steps",
       "steps between reorderings of the particles by cell; 0: never"},
      {"numerics.gradient", SCENE_CHOICE(numerics.gradient, "minimum", "conservative", "difference"), any(), "",
       "pressure gradient: p_j - p_min (Koshizuka & Oka 1996); p_j + p_i, eq. (5); p_j - p_i, eq. (4)"},
      {"numerics.gradient_correction", SCENE_FIELD(numerics.gradient_correction), any(), "",
       "the gradient times the corrective matrix (Khayyer & Gotoh 2011): exact for linear fields"},
      {"numerics.gradient_correction_fallback_floor", SCENE_FIELD(numerics.gradient_correction_fallback_floor), any(),
       "", "where the corrective matrix is not used, the uncorrected gradient keeps its density floor; false: d/n0"},
      {"numerics.gradient_correction_threshold", SCENE_FIELD(numerics.gradient_correction_threshold), open(0, 1), "",
       "the corrective matrix only where its smallest eigenvalue exceeds this times the lattice's"},
      {"numerics.source", SCENE_CHOICE(numerics.source, "mixed", "high_order", "high_order_ecs"), any(), "",
       "PPE source: eq. (9); Dn/Dt from the kernel (Khayyer & Gotoh 2009); with error compensation (2011)"},
      {"numerics.pressure_wave_speed", SCENE_FIELD(numerics.pressure_wave_speed), nonNegative(), "m/s",
       "time-scale correction: the source acts over max(dt, l0 / this); 0: off"},
      {"numerics.ds_distance", SCENE_FIELD(numerics.ds_distance), closed(0, 1), "spacings",
       "dynamic stabilisation of pairs closer than this (Tsuruta et al. 2013); 0: off"},
      {"numerics.shifting", SCENE_CHOICE(numerics.shifting, "none", "fickian", "optimised"), any(), "",
       "particle shifting: off; Lind et al. 2012 (not at the surface); tangential at it (Khayyer et al. 2017)"},
      {"numerics.shifting_coefficient", SCENE_FIELD(numerics.shifting_coefficient), nonNegative(), "",
       "A of the shifting's D = A l0 |u| dt (Skillen et al. 2013)"},
      {"numerics.wall_pressure", SCENE_CHOICE(numerics.wall_pressure, "ppe", "pushing", "neumann", "extrapolated"),
       any(), "",
       "walls: solve the PPE; the same, never pulling; mirror the fluid's pressure (Neumann); the fluid's pressure at "
       "the mirror image"},
      {"numerics.wall_distance", SCENE_FIELD(numerics.wall_distance), closed(0, 0.5), "spacings",
       "fluid centres kept this far from the walls' faces, velocity into them removed; 0: off"},
      {"numerics.space_potential_scale", SCENE_FIELD(numerics.space_potential_scale), positive(), "",
       "the space potential's virtual p = 0 neighbour, times the weight that is exact on a flat lattice"},
      {"numerics.gradient_reference_ramp", SCENE_FIELD(numerics.gradient_reference_ramp), closed(0, 1), "",
       "space potential: the minimum gradient's reference falls from p_min to 0 as n goes from n0 to (1 - this) n0; "
       "0: at n0"},
      {"numerics.gradient_density_floor", SCENE_FIELD(numerics.gradient_density_floor), positiveAtMost(1), "",
       "the uncorrected gradient over max(this n0, min(n_i, n0)) instead of n0: a particle short of neighbours "
       "gets their mean; 1: n0"},
      {"numerics.dummies_in_ppe", SCENE_FIELD(numerics.dummies_in_ppe), any(), "",
       "dummy neighbours enter the PPE rows at p_i + rho g.(r_d - r_i) instead of being left out"},
      {"numerics.artificial_viscosity", SCENE_FIELD(numerics.artificial_viscosity), nonNegative(), "",
       "alpha of an added viscosity alpha l0 sqrt(|g| l0); 0: off"},
      {"numerics.artificial_viscosity_at_walls", SCENE_FIELD(numerics.artificial_viscosity_at_walls), any(), "",
       "the artificial viscosity also between fluid and wall particles (a wall friction)"},
      {"numerics.artificial_viscosity_wall_slip", SCENE_FIELD(numerics.artificial_viscosity_wall_slip), any(), "",
       "its wall terms damp only the velocity along the wall's normal (free slip, Adami et al. 2012)"},
      {"numerics.artificial_viscosity_form",
       SCENE_CHOICE(numerics.artificial_viscosity_form, "laplacian", "residual", "approach", "closing"), any(), "",
       "the artificial viscosity's operator: the Laplacian; the Laplacian of the residual of a linear fit of u; "
       "approaching pairs only, along their line (Monaghan 1992); the Laplacian's terms of approaching pairs only"},
      {"numerics.artificial_viscosity_laplacian", SCENE_FIELD(numerics.artificial_viscosity_laplacian), nonNegative(),
       "",
       "alpha of a Laplacian artificial viscosity beside the form's own, with the walls as "
       "artificial_viscosity_at_walls and _wall_slip say; 0: none"},
      {"numerics.free_surface", SCENE_CHOICE(numerics.free_surface, "dirichlet", "space_potential"), any(), "",
       "p = 0 on flagged surface particles; every particle in the PPE, a virtual p = 0 neighbour for missing weight"},

      {"overlap", kOverlap, any(), "", "a finer region (section 3 of the paper); absent: uniform"},
      {"overlap.spacing", SCENE_FIELD(overlap->spacing), positive(), "m", "fine particle spacing", true},
      {"overlap.region", SCENE_FIELD(overlap->region), any(), "m",
       "the fine region (or overlap.around), grown outward to the fine lattice", false, "around"},
      {"overlap.around", SCENE_FIELD(overlap->around), any(), "",
       "probe names: the region is their bounding box (a height probe's column up to the highest water) "
       "grown by margin and to the fine lattice, clipped to the tank; instead of region"},
      {"overlap.margin", SCENE_FIELD(overlap->margin), nonNegative(), "coarse spacings",
       "how far the region built by overlap.around reaches past its probes"},
      {"overlap.band_layers", SCENE_FIELD(overlap->band_layers), closed(1, 10), "cells",
       "depth of the imaginary cells along the region's faces inside the tank"},
      {"overlap.chi0", SCENE_FIELD(overlap->chi0), open(0, 1), "",
       "an imaginary cell is covered by coarse fluid when V_cover / V_cell > chi0"},
      {"overlap.gradient", SCENE_CHOICE(overlap->gradient, "difference", "conservative"), any(), "",
       "gradient in imaginary cells: p_j - p_cell, eq. (17); p_j + p_cell, eq. (18)"},
      {"overlap.birth_clearance", SCENE_FIELD(overlap->birth_clearance), nonNegative(), "fine spacings",
       "no fine particle is born this close to another"},
      {"overlap.birth_placement", SCENE_CHOICE(overlap->birth_placement, "centre", "clear"), any(), "",
       "a birth at its cell's centre only; at the point of a 3x3x3 grid over the cell (l_f / 4 apart) nearest "
       "the centre with no fine particle within birth_clearance"},
      {"overlap.virtual_neighbour", SCENE_CHOICE(overlap->virtual_neighbour, "cell", "centroid"), any(), "",
       "eq. (16)'s virtual neighbour at the cell centre (the paper); at the centroid of the missing kernel"},
      {"overlap.hydrostatic_sampling", SCENE_FIELD(overlap->hydrostatic_sampling), any(), "",
       "coarse pressures sampled at a point are moved there by rho g.d first"},
      {"overlap.band", SCENE_CHOICE(overlap->band, "buffer", "paper"), any(), "",
       "covered band particles take the coarse pressure (Dirichlet) and velocity; are solved by (16)-(18)"},
      {"overlap.exchange", SCENE_CHOICE(overlap->exchange, "flux", "cells"), any(), "",
       "births and removals balance the coarse flux through each face; a birth in every empty covered inflow cell"},
      {"overlap.crossing", SCENE_CHOICE(overlap->crossing, "centre", "cube"), any(), "",
       "a coarse particle's water is booked when its centre crosses a face; as its cube crosses it"},
      {"overlap.exchange_cells", SCENE_CHOICE(overlap->exchange_cells, "band", "inflow"), any(), "",
       "where a face's owed water is born and taken back (exchange flux): in its band where the coarse level "
       "has any cover, removals anywhere in it; holes only where covered, removals in covered inflow cells"},
      {"overlap.fill", SCENE_CHOICE(overlap->fill, "scene", "coarse"), any(), "",
       "the fine water at t = 0: the scene's fluid boxes on the fine lattice (as a uniform fine run); the cells "
       "of the coarse particles that fill them (the coarse water, to the particle)"},
      {"overlap.max_dt", SCENE_FIELD(overlap->max_dt), nonNegative(), "s",
       "the fine level's step cap; 0: time.max_dt scaled by the spacing ratio"},
      {"overlap.band_pressure_shift", SCENE_FIELD(overlap->band_pressure_shift), closed(-1, 1), "m",
       "the band's coarse pressure raised by rho |g| times this depth where wet"},
  };
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

}  // namespace

#undef SCENE_FIELD
#undef SCENE_CHOICE
#undef SCENE_FLAGS

std::string Range::violation(double v, const std::string& text) const {
  using K = Kind;
  switch (kind) {
    case K::Any:
    case K::NonEmpty:
      return "";
    case K::Positive:
      return v > 0 ? "" : "must be positive, got " + text;
    case K::NonNegative:
      return v >= 0 ? "" : "must not be negative, got " + text;
    case K::Closed:
      return v >= lo && v <= hi ? "" : "must be in [" + num(lo) + ", " + num(hi) + "], got " + text;
    case K::Open:
      return v > lo && v < hi ? "" : "must lie in (" + num(lo) + ", " + num(hi) + "), got " + text;
    case K::PositiveAtMost:
      if (!(v > 0)) return "must be positive, got " + text;
      return v <= hi ? "" : "must not exceed " + num(hi) + ", got " + text;
    case K::ZeroOrAtLeast:
      return v == 0 || v >= lo ? "" : "must be 0 or at least " + num(lo) + ", got " + text;
  }
  return "";
}

std::string Range::describe() const {
  using K = Kind;
  switch (kind) {
    case K::Any:
      return "";
    case K::NonEmpty:
      return "not empty";
    case K::Positive:
      return "> 0";
    case K::NonNegative:
      return ">= 0";
    case K::Closed:
      return "[" + num(lo) + ", " + num(hi) + "]";
    case K::Open:
      return "(" + num(lo) + ", " + num(hi) + ")";
    case K::PositiveAtMost:
      return "(0, " + num(hi) + "]";
    case K::ZeroOrAtLeast:
      return "0 or >= " + num(lo);
  }
  return "";
}

std::string SceneKey::typeName() const {
  struct {
    std::string operator()(const Section&) const { return "section"; }
    std::string operator()(Field<double>) const { return "number"; }
    std::string operator()(Field<int>) const { return "integer"; }
    std::string operator()(Field<bool>) const { return "boolean"; }
    std::string operator()(Field<std::string>) const { return "string"; }
    std::string operator()(const Choice& c) const {
      std::string s = "one of";
      for (const auto& w : c.choices) s += " " + w;
      return s;
    }
    std::string operator()(const ChoiceSet& c) const {
      std::string s = "list of";
      for (const auto& w : c.choices) s += " " + w;
      return s;
    }
    std::string operator()(Field<Vec3>) const { return "[x, y, z]"; }
    std::string operator()(Field<Box>) const { return "box {min: [x, y, z], max: [x, y, z]}"; }
    std::string operator()(Field<std::vector<Box>>) const { return "list of boxes"; }
    std::string operator()(Field<std::vector<std::string>>) const { return "list of names"; }
    std::string operator()(Field<std::vector<PressureProbe>>) const { return "name: [x, y, z], ..."; }
    std::string operator()(Field<std::vector<HeightProbe>>) const { return "name: [x, y], ..."; }
  } v;
  return std::visit(v, value);
}

const std::vector<SceneKey>& sceneKeys() {
  static const std::vector<SceneKey> table = makeTable();
  return table;
}

const SceneKey* findSceneKey(const std::string& path) {
  for (const auto& k : sceneKeys())
    if (k.path == path) return &k;
  return nullptr;
}

const Scene& defaultScene() {
  static const Scene s = [] {
    Scene d;
    d.overlap.emplace();
    return d;
  }();
  return s;
}

}  // namespace overmps
