# MARIN 3-D dam break with a box (Kleefsman et al. 2005, SPHERIC Test 2), overlapping MPS: coarse 0.04 m in the whole tank, fine 0.02 m in the region.
# Geometry and probes: ../shared/reference/FACTS.md. Frame: x = 0 at the end wall away from the
# reservoir, y across the tank, z up from the floor.
name: kleefsman-opt
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [3.22, 1.0, 1.0], open_top: true}
  obstacles:
    - {min: [0.6635, 0.295, 0.0], max: [0.8245, 0.698, 0.161]}
fluid:
  - {min: [1.992, 0.0, 0.0], max: [3.22, 1.0, 0.55]}
resolution: {spacing: 0.04}
time: {end: 4.0, courant: 0.2, max_dt: 1.0e-3}
probes:
  pressure:
    P1: [0.8245, 0.471, 0.021]
    P2: [0.8245, 0.471, 0.061]
    P3: [0.8245, 0.471, 0.101]
    P4: [0.8245, 0.471, 0.141]
    P5: [0.8035, 0.471, 0.161]
    P6: [0.7635, 0.471, 0.161]
    P7: [0.7235, 0.471, 0.161]
    P8: [0.6835, 0.471, 0.161]
  height:
    H1: [0.496, 0.5]
    H2: [0.992, 0.5]
    H3: [1.488, 0.5]
    H4: [2.638, 0.5]
output: {vtk_interval: 0.02}
# The region holds the box (P1-P8) and the H2 gauge (x = 0.992), full width, up to 0.6 m:
# the example region of the issue; the paper gives no size, only that its peak fine particle
# count was about 5/8 of the uniform 0.02 m run's.
overlap:
  spacing: 0.02
  region: {min: [0.0, 0.0, 0.0], max: [1.3, 1.0, 0.6]}
