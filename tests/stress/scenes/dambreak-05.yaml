# The MARIN dam break (kleefsman-uni-coarse.yaml) at 0.05 m, for the sweeps of the Courant
# number and the time-step cap to the P1 impact (about 0.45 s).
name: dambreak-05
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [3.22, 1.0, 1.0], open_top: true}
  obstacles:
    - {min: [0.6635, 0.295, 0.0], max: [0.8245, 0.698, 0.161]}
fluid:
  - {min: [1.992, 0.0, 0.0], max: [3.22, 1.0, 0.55]}
resolution: {spacing: 0.05}
time: {end: 0.5, courant: 0.2, max_dt: 1.0e-3}
probes:
  pressure:
    P1: [0.8245, 0.471, 0.021]
    P3: [0.8245, 0.471, 0.101]
    P5: [0.8035, 0.471, 0.161]
    P7: [0.7235, 0.471, 0.161]
  height:
    H1: [0.496, 0.5]
    H2: [0.992, 0.5]
    H3: [1.488, 0.5]
    H4: [2.638, 0.5]
output: {vtk_interval: 0}
