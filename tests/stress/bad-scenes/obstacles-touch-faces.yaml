# Fault: two boxes meet, and each would get a lattice of its own.
# expect: {scene}:10: key 'geometry.obstacles[1]'
# expect: touches or overlaps obstacle 0
name: bad-input-base
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [1.0, 0.4, 0.6], open_top: true}
  obstacles:
    - {min: [0.6, 0.1, 0.0], max: [0.7, 0.3, 0.2]}
    - {min: [0.7, 0.1, 0.0], max: [0.8, 0.3, 0.1]}
fluid:
  - {min: [0.0, 0.0, 0.0], max: [0.4, 0.4, 0.3]}
resolution: {spacing: 0.05}
numerics: {obstacle_walls: faces}
time: {end: 0.05, courant: 0.2, max_dt: 1.0e-3}
probes:
  pressure:
    P1: [0.6, 0.2, 0.05]
  height:
    H1: [0.2, 0.2]
output: {vtk_interval: 0.05}
overlap:
  spacing: 0.025
  region: {min: [0.45, 0.0, 0.0], max: [0.85, 0.4, 0.4]}
