# A dam break that runs up the far wall, in a slab 0.08 m wide: the second scene of the
# overlap's checks (issue 13), with a region at the wall the water climbs instead of around an
# obstacle. Proportions of Lobovsky et al. 2014's tank (1.61 m long, a column 0.6 m long and
# 0.3 m high); no measurement is compared here, only the overlap against the uniform fine run.
# Frame: the column at x = 0, the wall it runs up at x = 1.61, z up from the floor.
# Overlapping (coarse 0.02 m, fine 0.01 m around the wall probes):
#   overmps run mps/cases/runup-wall.yaml --out DIR --set overlap.spacing=0.01 \
#       --set "overlap.around=[PW1,PW2,HW]"
# Uniform fine, the reference at the fine level's step:
#   overmps run mps/cases/runup-wall.yaml --out DIR --set resolution.spacing=0.01 \
#       --set time.max_dt=2.5e-4
# Side walls: the artificial viscosity damps only motion into them, as in kleefsman-slab.yaml.
name: runup-wall
physics: {density: 1000.0, viscosity: 1.01e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [1.61, 0.08, 0.8], open_top: true}
fluid:
  - {min: [0.0, 0.0, 0.0], max: [0.6, 0.08, 0.3]}
resolution: {spacing: 0.02}
time: {end: 1.0, courant: 0.2, max_dt: 5.0e-4}
numerics: {artificial_viscosity_wall_slip: true}
probes:
  pressure:
    PW1: [1.61, 0.04, 0.03]
    PW2: [1.61, 0.04, 0.08]
  height:
    HW: [1.55, 0.04]
    HM: [1.0, 0.04]
output: {vtk_interval: 0, diagnostics_interval: 0.01}
