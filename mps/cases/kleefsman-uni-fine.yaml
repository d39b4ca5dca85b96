# MARIN 3-D dam break with a box (Kleefsman et al. 2005, SPHERIC Test 2), uniform MPS at 0.02 m.
# Geometry and probes: ../shared/reference/FACTS.md. Frame: x = 0 at the end wall away from the
# reservoir, y across the tank, z up from the floor.
name: kleefsman-uni-fine
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [3.22, 1.0, 1.0], open_top: true}
  obstacles:
    - {min: [0.6635, 0.295, 0.0], max: [0.8245, 0.698, 0.161]}
fluid:
  - {min: [1.992, 0.0, 0.0], max: [3.22, 1.0, 0.55]}
resolution: {spacing: 0.02}
# max_dt 0.5 ms: the coarse scene's 1 ms scaled with the spacing (README, "Stability limits"):
# at 1 ms, 1 % of the water went through the floor by 0.98 s and the run stopped.
time: {end: 4.0, courant: 0.2, max_dt: 5.0e-4}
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
