# Still water 0.4 m deep at 0.025 m (16 layers; hydrostatic.yaml has 8 at 0.05 m), in a tank
# half as long and wide as hydrostatic.yaml's so that 10 s of it fit the CI budget.
name: still-water-fine
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [0.3, 0.15, 0.6], open_top: true}
fluid:
  - {min: [0.0, 0.0, 0.0], max: [0.3, 0.15, 0.4]}
resolution: {spacing: 0.025}
time: {end: 10.0, courant: 0.2, max_dt: 1.0e-3}
probes:
  pressure:
    floor: [0.15, 0.075, 0.05]
  height:
    level: [0.15, 0.075]
output: {vtk_interval: 0}
