# hydrostatic-overlap.yaml with two more probes in the imaginary cells along the truncated
# faces of the region (x = 0.15 and z = 0.3; band 3 cells of 0.025 m): the fine pressure there
# is the coupling's.
name: overlap-still
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [0.6, 0.3, 0.6], open_top: true}
fluid:
  - {min: [0.0, 0.0, 0.0], max: [0.6, 0.3, 0.4]}
resolution: {spacing: 0.05}
time: {end: 2.0, courant: 0.2, max_dt: 2.0e-3}
probes:
  pressure:
    floor: [0.3, 0.15, 0.05]
    band_side: [0.19, 0.15, 0.1]
    band_top: [0.3, 0.15, 0.26]
  height:
    level: [0.3, 0.15]
output: {vtk_interval: 0}
overlap:
  spacing: 0.025
  region: {min: [0.15, 0.0, 0.0], max: [0.45, 0.3, 0.3]}
