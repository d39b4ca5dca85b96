# Acceptance criteria of the CI comparison (tests/ci, ctest label ci-compare):
#   MPS kleefsman-uni-coarse (0.04 m, --threads 1, VTK every 0.02 s) to 0.6 s and
#   interFoam at 0.04 m (np 1) to 0.6 s, overmps-compare against the experiment.
# Metric definitions: compare/README.md. All windows end at 0.6 s (the runs' end).
#
# RE-MEASURED 2026-12-22 (evening) for the numerics defaults of issue 12 (space-potential free
# surface with scale 2, artificial viscosity 0.2, wall guard 0.25, the gradient's reference ramp
# 0.1, and since that evening its density floor 0.3 with the dummies in the PPE;
# docs/validation.md "Numerics: the variants", "The density floor and the dummies as the
# defaults"):
#   overmps run mps/cases/kleefsman-uni-coarse.yaml --out M --end-time 0.6 --threads 1 \
#       --set output.vtk_interval=0.02
#   overmps-compare --mps M --vof V --exp test_case_2_exp_data.dat --out R --criteria this
# (V: interFoam at 0.04 m; the vof.* lines keep the values they were set from on 2026-12-12.)
# The run is deterministic on one thread. Each MPS bound sits around the new value, tighter
# than before where the value improved. On 2026-12-22 (evening) one bound was LOOSENED: the P1
# peak ratios' lower bound (0.90 -> 0.70), the peak having fallen from 13 % above the
# measurement to 15 % below it (its upper bound tightened 1.35 -> 1.05); every other MPS bound
# was kept or tightened (values before that evening in brackets).
# On 2026-12-17 the H2 bound against the experiment over 0-0.6 s was LOOSENED (0.11 -> 0.16):
# the defaults' front reaches H2 about 60 ms late, the plain method's 48 ms (its NMAE 0.076);
# that regression is reported in the closing notes of issue 12, not hidden.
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
# onset (1 kPa): measured +0.0641 s (MPS 0.4575 s) [+0.0618] -> [+0.04, +0.08]
runs.*.P1.vs_exp.onset_time_error: {min: 0.04, max: 0.08}
# peak time: measured +0.0720 s (MPS 0.4870 s) [+0.0780] -> [+0.05, +0.09]
runs.*.P1.vs_exp.peak_time_error: {min: 0.05, max: 0.09}
# peak magnitude: measured raw 9 551 Pa, ratio 0.850 to the measured raw peak (1 ms box mean,
#   ratio 0.860 to the measured box peak) [1.132 / 1.140] -> ratios in [0.70, 1.05] (the lower
#   bound loosened, see the header)
runs.*.P1.vs_exp.peak_ratio: {min: 0.70, max: 1.05}
runs.*.P1.vs_exp.peak_box_ratio: {min: 0.70, max: 1.05}
# raw peak over its 1 ms box mean: measured 1.002 [1.007] -> max 1.3 (issue 12: a spike shows here)
runs.*.P1.raw_over_box: {max: 1.3}
# impact window [onset_exp - 0.02, + 0.1] s at 1 kHz, mean |p - p_exp| / 11 239:
#   measured 0.466 [0.466] -> max 0.60 (+29 %); (window RMS 0.577, not bounded)
runs.*.P1.vs_exp.window_mae: {max: 0.60}
# impulse over the 50 ms from each signal's own onset (the impact's strength whatever its lag;
#   added 2026-12-22, late): measured 289 Pa s against the measurement's 427, ratio 0.676
#   -> [0.55, 0.80] (a 1 ms peak within 15 % can hide an impact 40 % too weak: issue 12's note)
runs.*.P1.vs_exp.impulse_ratio: {min: 0.55, max: 0.80}

# --- H2 (x = 0.992) over 0-0.6 s at 1 kHz
# NMAE vs experiment: measured 0.1021 [0.1290] -> max 0.13 (+27 %; an MPS H2 of 0 gives about
#   0.2; before issue 12's defaults 0.0764 and max 0.11, see the header)
runs.*.H2.vs_exp.nmae: {max: 0.13}
# arrival (+0.01 m): measured +0.0543 s (exp 0.3584 s) [+0.0594] -> [+0.03, +0.075]
runs.*.H2.vs_exp.arrival_time_error: {min: 0.03, max: 0.075}
# NMAE vs VOF: measured 0.0824 [0.1165] -> max 0.11 (+33 %)
runs.*.H2.vs_vof.nmae: {max: 0.11}

# --- free surface at 0.56 s against the VOF alpha = 0.5 isosurface (1175 MPS surface points)
# mean distance: measured 0.0107 m [0.0119] -> max 0.015 m (+40 %)
runs.*.surface.0.56.whole.mean: {max: 0.015}
# 95th percentile: measured 0.0296 m [0.0318] -> max 0.040 m (+35 %)
runs.*.surface.0.56.whole.p95: {max: 0.040}
# depth maps (81 x 25 cells), mean |h_MPS - h_VOF|: measured 0.0195 m [0.0207] -> max 0.026 m (+33 %)
runs.*.surface.0.56.depth.mean_abs_diff: {max: 0.026}

# --- the VOF reference itself (catches a broken foam case; interFoam at 0.04 m)
# H2 NMAE vs experiment: measured 0.0537 -> max 0.08 (+49 %)
vof.H2.vs_exp.nmae: {max: 0.08}
# P1 peak: measured 8 676 Pa, peak_rel_error 0.228 -> max 0.40
vof.P1.vs_exp.peak_rel_error: {max: 0.40}
# P1 onset: measured +0.0109 s -> [-0.02, +0.04]
vof.P1.vs_exp.onset_time_error: {min: -0.02, max: 0.04}
# impulse ratio (added 2026-12-22, late): measured 0.726 (310 Pa s) -> [0.60, 0.85]
vof.P1.vs_exp.impulse_ratio: {min: 0.60, max: 0.85}
