# The classical dam break of Martin & Moyce (1952) in a slab: a column a wide and 2a tall
# (n^2 = 2, the geometry of Koshizuka & Oka 1996, a = 0.146 m) collapses along a dry floor 10 a long; the
# surge front x(t) in run.json "diagnostics" (x_max, the leading edge) against the measured
# values (docs/validation.md), Z = x_front / a against T = t sqrt(2 g / a).
# The slab is 4 spacings across (walls on both sides), so the flow is nearly 2-D; the artificial
# viscosity damps only motion into the walls (with its wall friction the side walls take a third
# of the released energy by t = 0.2 s and the front falls behind the measurement, docs/validation.md).
name: martin-moyce
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [1.46, 0.0292, 0.5], open_top: true}
fluid:
  - {min: [0.0, 0.0, 0.0], max: [0.146, 0.0292, 0.292]}
resolution: {spacing: 0.0073}
time: {end: 0.5, courant: 0.2, max_dt: 2.0e-4}
numerics: {artificial_viscosity_wall_slip: true}
probes:
  height:
    column: [0.0037, 0.0146]
output: {vtk_interval: 0.02, diagnostics_interval: 0.005}
