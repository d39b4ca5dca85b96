# Fault: a particle kind that does not exist in output.vtk_types.
# expect: {scene}:19: key 'output.vtk_types[1]'
# expect: 'water' is none of: fluid, wall, dummy
name: bad-input-base
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [1.0, 0.4, 0.6], open_top: true}
  obstacles:
    - {min: [0.6, 0.1, 0.0], max: [0.7, 0.3, 0.2]}
fluid:
  - {min: [0.0, 0.0, 0.0], max: [0.4, 0.4, 0.3]}
resolution: {spacing: 0.05}
time: {end: 0.05, courant: 0.2, max_dt: 1.0e-3}
probes:
  pressure:
    P1: [0.6, 0.2, 0.05]
  height:
    H1: [0.2, 0.2]
output: {vtk_interval: 0.05, vtk_types: [fluid, water]}
overlap:
  spacing: 0.025
  region: {min: [0.45, 0.0, 0.0], max: [0.85, 0.4, 0.4]}
