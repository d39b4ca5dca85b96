# Still water 0.4 m deep with a fine region (0.025 m) in the middle of the tank, its top face
# under the water: the region stays full, its pressure hydrostatic.
name: hydrostatic-overlap
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [0.6, 0.3, 0.6], open_top: true}
fluid:
  - {min: [0.0, 0.0, 0.0], max: [0.6, 0.3, 0.4]}
resolution: {spacing: 0.05}
time: {end: 1.0, courant: 0.2, max_dt: 2.0e-3}
probes:
  pressure:
    floor: [0.3, 0.15, 0.05]
  height:
    level: [0.3, 0.15]
output: {vtk_interval: 0.1}
overlap:
  spacing: 0.025
  region: {min: [0.15, 0.0, 0.0], max: [0.45, 0.3, 0.3]}
