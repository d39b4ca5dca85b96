# The MARIN dam break (kleefsman-uni-coarse.yaml) cut to a slab 0.08 m wide through the box,
# which spans it: the front and its timings at H3, H2 and the P1 onset, at a tenth of the 3-D
# cost, so that they can be followed to spacings the 3-D tank cannot afford (docs/validation.md,
# "The front against the spacing"). At 0.04 m it gives the 3-D run's onset and H2 within 1 ms
# (H3 7 ms early). Below 0.04 m make it 8 spacings wide (within 5 ms of 3-D): 4 spacings wide
# (0.08 m here) its onset and H2 run 9 and 7 ms ahead of the 3-D run's at 0.02 m and 0.5 ms, 12
# and 11 at its own step (docs/validation.md, "The slab's width").
# Side walls: the artificial viscosity damps only motion into them (its wall friction would
# brake the slab as a whole); the physical viscosity keeps its no-slip walls.
name: kleefsman-slab
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [3.22, 0.08, 1.0], open_top: true}
  obstacles:
    - {min: [0.6635, 0.0, 0.0], max: [0.8245, 0.08, 0.161]}
fluid:
  - {min: [1.992, 0.0, 0.0], max: [3.22, 0.08, 0.55]}
resolution: {spacing: 0.02}
time: {end: 0.5, courant: 0.2, max_dt: 1.0e-3}
numerics: {artificial_viscosity_wall_slip: true}
probes:
  pressure:
    P1: [0.8245, 0.04, 0.021]
  height:
    H2: [0.992, 0.04]
    H3: [1.488, 0.04]
    H4: [2.638, 0.04]
output: {vtk_interval: 0, diagnostics_interval: 0.01}
