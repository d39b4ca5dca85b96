# overturn.yaml with a fine region (0.025 m) at the far wall: the front enters the region
# through its truncated face at x = 1.0, hits the wall inside it, runs up and overturns; fine
# particles are born at the inflow and removed where the water leaves (the top face at
# z = 0.7 and, on the way back, x = 1.0).
name: overlap-overturn
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [3.22, 0.2, 1.0], open_top: true}
fluid:
  - {min: [1.992, 0.0, 0.0], max: [3.22, 0.2, 0.8]}
resolution: {spacing: 0.05}
time: {end: 1.5, courant: 0.2, max_dt: 1.0e-3}
probes:
  pressure:
    wall_low: [0.0, 0.1, 0.05]
    wall_high: [0.0, 0.1, 0.3]
    band: [0.96, 0.1, 0.05]
  height:
    H_far: [0.15, 0.1]
    H_mid: [1.5, 0.1]
output: {vtk_interval: 0}
overlap:
  spacing: 0.025
  region: {min: [0.0, 0.0, 0.0], max: [1.0, 0.2, 0.7]}
