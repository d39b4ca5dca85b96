# Still water 0.4 m deep in a 0.6 x 0.3 x 0.6 m tank: the pressure at the floor probe (z = 0.05 m)
# should stay at rho g (0.4 - 0.05) = 3430 Pa and the water at rest.
name: hydrostatic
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
