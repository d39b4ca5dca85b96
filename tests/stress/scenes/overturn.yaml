# A column that hits the far wall and overturns: the MARIN tank without the box, a slab
# 0.2 m wide (4 particles across at 0.05 m; side walls, so close to a 2-D flow) to keep the CI
# time down. The front reaches the far wall (x = 0) at about 0.5 s, runs up it and falls back
# over the oncoming water.
name: overturn
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [3.22, 0.2, 1.0], open_top: true}
fluid:
  - {min: [1.992, 0.0, 0.0], max: [3.22, 0.2, 0.8]}
resolution: {spacing: 0.05}
time: {end: 2.0, courant: 0.2, max_dt: 1.0e-3}
probes:
  pressure:
    wall_low: [0.0, 0.1, 0.05]
    wall_high: [0.0, 0.1, 0.3]
  height:
    H_far: [0.15, 0.1]
    H_mid: [1.5, 0.1]
output: {vtk_interval: 0}
