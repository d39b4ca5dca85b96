# Acceptance criteria of the CI comparison (tests/ci, ctest label ci-compare):
#   MPS kleefsman-uni-coarse (0.04 m, --threads 1, VTK every 0.02 s) to 0.6 s and
#   interFoam at 0.04 m (np 1) to 0.6 s, overmps-compare against the experiment.
# Metric definitions: compare/README.md. All windows end at 0.6 s (the runs' end).
#
# RE-MEASURED 2026-12-24 for the numerics defaults of issue 12 (space-potential free surface
# at scale 1, artificial viscosity 0.2, wall guard 0.25, the gradient's reference ramp 0.1, its
# density floor 0.3 with the dummies in the PPE, and since 2026-12-24 the corrected gradient
# with the time-scale correction at 20 m/s; docs/validation.md "Numerics: the variants", "The
# corrected gradient as the default"):
#   overmps run mps/cases/kleefsman-uni-coarse.yaml --out M --end-time 0.6 --threads 1 \
#       --set output.vtk_interval=0.02
#   overmps-compare --mps M --vof V --exp test_case_2_exp_data.dat --out R --criteria this
# (V: interFoam at 0.04 m; the vof.* lines keep the values they were set from on 2026-12-12.)
# The run is deterministic on one thread. Each MPS bound sits around the new value, tighter
# than before where the value improved (values of 2026-12-22, evening, in brackets). On
# 2026-12-24 two upper bounds were RAISED because the value crossed them toward or past the
# measurement: the P1 peak ratios (1.05 -> 1.25, issue 12's 25 % at 0.04 m; the peak went from
# 15 % below the measurement to 12-13 % above it; the lower bound tightened 0.70 -> 0.95) and
# the impulse ratio (0.80 -> 0.95, the impulse from 32 % to 15 % short; lower 0.55 -> 0.70).
# On 2026-12-17 the H2 bound against the experiment over 0-0.6 s was loosened (0.11 -> 0.16),
# since tightened back to 0.10 (its value 0.076, the plain method's 0.076).
# RE-MEASURE AND RESET THEM WHEN THE NUMERICS CHANGE (run the test with KEEP_TEST_DIRS=1 and
# read <tmp>/report/metrics.json). Each line: measured value -> bound (margin). Without
# OpenFOAM, tests/ci/ci_compare.sh drops the vof / vs_vof / surface lines.

# --- run status: the script fails on a non-zero exit (3 = diverged); a run that stopped
#     early also ends before 0.6 s. Fluid volume: measured 0 (no loss) -> within +-1 %.
runs.*.end_time: {min: 0.5999}
runs.*.fluid_volume.rel_change: {min: -0.01, max: 0.01}
vof.end_time: {min: 0.5999}

# --- P1 (box front face, z = 0.021) against the experiment (onset 0.3934 s, peak
#     11 239 Pa at 0.4150 s)
# onset (1 kPa): measured +0.0662 s (MPS 0.4596 s) [+0.0641] -> [+0.04, +0.08]
runs.*.P1.vs_exp.onset_time_error: {min: 0.04, max: 0.08}
# peak time: measured +0.0630 s (MPS 0.4780 s) [+0.0720] -> [+0.045, +0.08]
runs.*.P1.vs_exp.peak_time_error: {min: 0.045, max: 0.08}
# peak magnitude: measured raw 12 553 Pa, ratio 1.117 to the measured raw peak (1 ms box mean
#   12 501 Pa, ratio 1.128 to the measured box peak) [0.850 / 0.860] -> ratios in [0.95, 1.25]
#   (the upper bound raised, see the header)
runs.*.P1.vs_exp.peak_ratio: {min: 0.95, max: 1.25}
runs.*.P1.vs_exp.peak_box_ratio: {min: 0.95, max: 1.25}
# raw peak over its 1 ms box mean: measured 1.004 [1.002] -> max 1.3 (issue 12: a spike shows here)
runs.*.P1.raw_over_box: {max: 1.3}
# impact window [onset_exp - 0.02, + 0.1] s at 1 kHz, mean |p - p_exp| / 11 239:
#   measured 0.489 [0.466] -> max 0.60 (+23 %); (window RMS 0.592, not bounded)
runs.*.P1.vs_exp.window_mae: {max: 0.60}
# impulse over the 50 ms from each signal's own onset (the impact's strength whatever its lag;
#   added 2026-12-22, late): measured 365 Pa s against the measurement's 427, ratio 0.853
#   [0.676] -> [0.70, 0.95] (a 1 ms peak within 15 % can hide an impact 40 % too weak: issue
#   12's note; the upper bound raised, see the header)
runs.*.P1.vs_exp.impulse_ratio: {min: 0.70, max: 0.95}

# --- H2 (x = 0.992) over 0-0.6 s at 1 kHz
# NMAE vs experiment: measured 0.0757 [0.1021] -> max 0.10 (+32 %; an MPS H2 of 0 gives about
#   0.2)
runs.*.H2.vs_exp.nmae: {max: 0.10}
# arrival (+0.01 m): measured +0.0588 s (exp 0.3584 s) [+0.0543] -> [+0.03, +0.075]
runs.*.H2.vs_exp.arrival_time_error: {min: 0.03, max: 0.075}
# NMAE vs VOF: measured 0.0775 [0.0824] -> max 0.10 (+29 %)
runs.*.H2.vs_vof.nmae: {max: 0.10}

# --- free surface at 0.56 s against the VOF alpha = 0.5 isosurface (1386 MPS surface points)
# mean distance: measured 0.0111 m [0.0107] -> max 0.015 m (+35 %)
runs.*.surface.0.56.whole.mean: {max: 0.015}
# 95th percentile: measured 0.0200 m [0.0296] -> max 0.027 m (+35 %)
runs.*.surface.0.56.whole.p95: {max: 0.027}
# depth maps (81 x 25 cells), mean |h_MPS - h_VOF|: measured 0.0175 m [0.0195] -> max 0.024 m (+37 %)
runs.*.surface.0.56.depth.mean_abs_diff: {max: 0.024}

# --- the VOF reference itself (catches a broken foam case; interFoam at 0.04 m)
# H2 NMAE vs experiment: measured 0.0537 -> max 0.08 (+49 %)
vof.H2.vs_exp.nmae: {max: 0.08}
# P1 peak: measured 8 676 Pa, peak_rel_error 0.228 -> max 0.40
vof.P1.vs_exp.peak_rel_error: {max: 0.40}
# P1 onset: measured +0.0109 s -> [-0.02, +0.04]
vof.P1.vs_exp.onset_time_error: {min: -0.02, max: 0.04}
# impulse ratio (added 2026-12-22, late): measured 0.726 (310 Pa s) -> [0.60, 0.85]
vof.P1.vs_exp.impulse_ratio: {min: 0.60, max: 0.85}
