# Acceptance criteria of the CI comparison (tests/ci, ctest label ci-compare):
#   MPS kleefsman-uni-coarse (0.04 m, --threads 1, VTK every 0.02 s) to 0.6 s and
#   interFoam at 0.04 m (np 1) to 0.6 s, overmps-compare against the experiment.
# Metric definitions: compare/README.md. All windows end at 0.6 s (the runs' end).
#
# THE THRESHOLDS WERE SET FROM ONE MEASUREMENT: 2026-12-12, binaries of build-ci/ built
# from the working tree at commit fed843d (plus the solver developer's uncommitted mps/
# changes of that moment: overlap work in progress), 1 thread, deterministic.
# At that time the MPS P1 had a spike of 6.2x the measured peak and the still-water
# stability was being worked on, so the P1 peak-magnitude bounds are deliberately loose;
# the impact-window error and the timings carry the check.
# Re-run at commit 774734a (new defaults: radius 2.5, minimum gradient), same day: all 16
# pass, 126 s wall; P1 peak ratio 3.48, onset +0.0479 s, peak time +0.0430 s, window MAE
# 0.531; H2 NMAE vs exp 0.0766, vs VOF 0.0735, arrival +0.0483 s; surface mean 0.0173 m,
# p95 0.0453 m, depth 0.0208 m; fluid volume -0.12 %. The bounds were left as set.
# RE-MEASURE AND RESET THEM WHEN THE NUMERICS CHANGE (run the test with KEEP_CI_TEST=1
# and read <tmp>/report/metrics.json). Each line: measured value -> bound (margin).
# Without OpenFOAM, tests/ci/ci_compare.sh drops the vof / vs_vof / surface lines.

# --- run status: the script fails on a non-zero exit (3 = diverged); a run that stopped
#     early also ends before 0.6 s. Fluid volume: measured -9.5e-5 -> within +-1 %.
runs.*.end_time: {min: 0.5999}
runs.*.fluid_volume.rel_change: {min: -0.01, max: 0.01}
vof.end_time: {min: 0.5999}

# --- P1 (box front face, z = 0.021) against the experiment (onset 0.3934 s, peak
#     11 239 Pa at 0.4150 s)
# onset (1 kPa): measured +0.0457 s (MPS 0.4391 s) -> [-0.02, +0.07] (+-0.025 s around it, not before exp - 20 ms)
runs.*.P1.vs_exp.onset_time_error: {min: -0.02, max: 0.07}
# peak time: measured +0.0340 s (MPS 0.4490 s) -> [-0.02, +0.06] (+0.026 s)
runs.*.P1.vs_exp.peak_time_error: {min: -0.02, max: 0.06}
# peak magnitude, LOOSE: measured ratio 6.19 (69 519 Pa; peak_rel_error 5.19, the spike)
#   -> ratio in [0.3, 8.0]: catches a lost impact or a much larger spike only
runs.*.P1.vs_exp.peak_ratio: {min: 0.3, max: 8.0}
# impact window [onset_exp - 0.02, + 0.1] s at 1 kHz, mean |p - p_exp| / 11 239:
#   measured 0.596 -> max 0.85 (+43 %); (window RMS, spike-dominated: 0.929, not bounded)
runs.*.P1.vs_exp.window_mae: {max: 0.85}

# --- H2 (x = 0.992) over 0-0.6 s at 1 kHz
# NMAE vs experiment: measured 0.0764 -> max 0.11 (+44 %; an MPS H2 of 0 gives about 0.2)
runs.*.H2.vs_exp.nmae: {max: 0.11}
# arrival (+0.01 m): measured +0.0440 s (MPS 0.4024 s, exp 0.3584 s) -> [-0.02, +0.07]
runs.*.H2.vs_exp.arrival_time_error: {min: -0.02, max: 0.07}
# NMAE vs VOF: measured 0.1278 -> max 0.18 (+41 %)
runs.*.H2.vs_vof.nmae: {max: 0.18}

# --- free surface at 0.56 s against the VOF alpha = 0.5 isosurface (1369 MPS surface points)
# mean distance: measured 0.0218 m -> max 0.032 m (+47 %, under one spacing 0.04 m)
runs.*.surface.0.56.whole.mean: {max: 0.032}
# 95th percentile: measured 0.0409 m -> max 0.06 m (+47 %)
runs.*.surface.0.56.whole.p95: {max: 0.06}
# depth maps (81 x 25 cells), mean |h_MPS - h_VOF|: measured 0.0189 m -> max 0.028 m (+48 %)
runs.*.surface.0.56.depth.mean_abs_diff: {max: 0.028}

# --- the VOF reference itself (catches a broken foam case; interFoam at 0.04 m)
# H2 NMAE vs experiment: measured 0.0537 -> max 0.08 (+49 %)
vof.H2.vs_exp.nmae: {max: 0.08}
# P1 peak: measured 8 676 Pa, peak_rel_error 0.228 -> max 0.40
vof.P1.vs_exp.peak_rel_error: {max: 0.40}
# P1 onset: measured +0.0109 s -> [-0.02, +0.04]
vof.P1.vs_exp.onset_time_error: {min: -0.02, max: 0.04}
