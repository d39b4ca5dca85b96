#!/usr/bin/env bash
# Usage: run_vs_error_test.sh BENCH_SCRIPT BIN_DIR
# 1. --dry-run of both sets: every MPS scene variant loads, the plan has the runs of issue 6;
# 2. bad arguments exit 2 and name the problem;
# 3. --tabulate on a fake results file: the ratios, the target verdicts, the table.
set -u
script=$1; bin=$2
. "$(dirname "$0")/../support/testlib.sh"
scratch run-vs-error
d=$tmp
expect() {  # expect FILE STRING: FILE contains STRING
    grep -qF -- "$2" "$1" || bad "$(basename "$1") lacks: $2"
}

# 1. the plans
"$script" --dry-run --bin "$bin" >"$d/full.txt" 2>&1 || bad "full --dry-run exits $?: $(tail -3 "$d/full.txt")"
for r in uni-0.05 uni-0.04 uni-0.03 uni-0.02 ovl-0.04+0.02-small ovl-0.04+0.02-large ovl-0.04+0.02-around \
    vof-0.04 vof-0.03 vof-0.02; do
    expect "$d/full.txt" ". $r: "
done
expect "$d/full.txt" "10 runs to 1 s, one at a time"
expect "$d/full.txt" "--set 'overlap.around=[P1, H2]' --set overlap.margin=6"
expect "$d/full.txt" "--dx 0.02 --end-time 1 --np"
"$script" --quick --dry-run --bin "$bin" >"$d/quick.txt" 2>&1 || bad "quick --dry-run exits $?"
expect "$d/quick.txt" "4 runs to 0.6 s"
expect "$d/quick.txt" "--set overlap.spacing=0.025"
"$script" --dry-run --bin "$bin" --only vof-0.03,uni-0.03 --end-time 0.3 >"$d/only.txt" 2>&1 || bad "--only exits $?"
expect "$d/only.txt" "2 runs to 0.3 s"
grep -q '^1\. vof-0.03' "$d/only.txt" || bad "--only does not keep the order given"
# --set: a study's key after the row's own; overlap.* keys only where there is an overlap
"$script" --dry-run --bin "$bin" --only uni-0.02,ovl-0.04+0.02-foot --set overlap.birth_clearance=0.8 \
    --set numerics.artificial_viscosity=0.1 >"$d/set.txt" 2>&1 || bad "--set exits $?: $(tail -3 "$d/set.txt")"
expect "$d/set.txt" "time.max_dt=0.0005 --set numerics.artificial_viscosity=0.1 --out"
expect "$d/set.txt" "0.6]}' --set overlap.birth_clearance=0.8 --set numerics.artificial_viscosity=0.1 --out"
[ "$(grep -c 'birth_clearance' "$d/set.txt")" -eq 1 ] || bad "an overlap key went to the uniform run"
"$script" --dry-run --bin "$bin" --quick --set overlap.birth_clearance=-1 >"$d/badset.txt" 2>&1 \
    && bad "a --set the scene refuses passes the dry run"
expect "$d/badset.txt" "key 'overlap.birth_clearance': must not be negative"

# 2. bad arguments
for args in "--only uni-0.07" "--end-time 0" "--end-time abc" "--threads 0" "--bogus" "--set novalue"; do
    "$script" --dry-run --bin "$bin" $args >"$d/bad.txt" 2>&1; rc=$?
    [ $rc -eq 2 ] || bad "'$args' exits $rc, want 2"
done
"$script" --dry-run --bin "$bin" --only uni-0.07 >"$d/bad.txt" 2>&1
expect "$d/bad.txt" "unknown run uni-0.07"
"$script" --dry-run --bin "$d/nowhere" --quick >"$d/nobin.txt" 2>&1 && bad "a missing overmps passes the dry run"

# 3. ratios and table from a fake results file
cat >"$d/fake.json" <<'JSON'
{"date": "2000-01-01", "host": "fake", "cores": 2, "cpu": "x", "git": "0", "command": "fake",
 "end_time": 1.0, "threads": 2, "exp": "exp.dat", "runs": [
 {"name": "uni-0.02", "kind": "uni", "h": 0.02, "fine": null, "region": null, "status": "ok",
  "solver_wall_s": 400.0, "wall_s": 410.0, "cpu_s": 800, "count": 176562, "steps": 1000,
  "elem_steps_per_s": 450000.0, "ppe": {"mean": 80.0, "max": 120}, "peak_tree_rss_kb": 512000,
  "load_before": [1, 1, 1], "load_after": [2, 2, 2], "load_during": {"mean": 2, "max": 2},
  "errors": {"p1_peak": 20000.0, "p1_peak_rel_error": 0.78, "p1_peak_signed_error": 0.78,
             "p1_peak_time": 0.44, "p1_peak_time_error": 0.025, "p1_impulse_error": -0.4, "h2_nmae": 0.10}},
 {"name": "ovl-0.04+0.02-small", "kind": "ovl", "h": 0.04, "fine": 0.02, "region": "small",
  "status": "ok", "solver_wall_s": 100.0, "wall_s": 105.0, "cpu_s": 200, "count": 60000, "count_fine_max": 25000,
  "steps": 1000, "substeps_fine": 2100,
  "errors": {"p1_peak": 20500.0, "p1_peak_rel_error": 0.82, "h2_nmae": 0.12}},
 {"name": "ovl-0.04+0.02-large", "kind": "ovl", "h": 0.04, "fine": 0.02, "region": "large",
  "status": "diverged", "solver_wall_s": 50.0, "errors": {"p1_peak": 90000.0}},
 {"name": "vof-0.02", "kind": "vof", "h": 0.02, "fine": null, "region": null, "status": "ok",
  "solver_wall_s": 800.0, "wall_s": 900.0, "cpu_s": 1600, "count": 480000, "steps": 1000,
  "errors": {"p1_peak": 9000.0, "p1_peak_rel_error": 0.20, "h2_nmae": 0.05}},
 {"name": "vof-0.04", "kind": "vof", "h": 0.04, "fine": null, "region": null, "status": "ok",
  "solver_wall_s": 200.0, "wall_s": 220.0, "errors": {"p1_peak_rel_error": 0.25, "h2_nmae": 0.06}}
]}
JSON
"$script" --tabulate "$d/fake.json" >"$d/tab.txt" 2>&1 || bad "--tabulate exits $?: $(tail -3 "$d/tab.txt")"
want="ovl-0.04+0.02-small / uni-0.02: wall 0.25 (CPU 0.25), P1 peak +2.5 %  "
expect "$d/tab.txt" "${want}[target: wall <= 0.35, |P1 diff| <= 3 %: met]"
expect "$d/tab.txt" "ovl-0.04+0.02-large / uni-0.02: n/a (ovl-0.04+0.02-large diverged, uni-0.02 ok)"
want="MPS / VOF at 0.02 m: uni-0.02 / vof-0.02: solver wall 0.50 (whole process 0.46, CPU 0.50); "
want+="P1 peak error 78.0 % vs 20.0 %; H2 NMAE 10.0 % vs 5.0 %  "
expect "$d/tab.txt" "${want}[target: faster, P1 error no worse: missed]"
expect "$d/tab.txt" "uniform 0.02: 450 k particle-steps/s on 2 threads  [target >= 400 k: met]"
grep -q "at 0.04 m" "$d/tab.txt" && bad "a VOF run without its uniform MPS twin got a ratio"
[ -f "$d/fake.md" ] || bad "no fake.md"
want="| uni-0.02 | 176 562 | 1000 | 400.0 | 410.0 | 800.0 | 500 | 450 k | 80.0 (120) | 20000 (0.440) | "
expect "$d/fake.md" "${want}+78.0 % | -40.0 % | +25 | 10.0 % | 1.0 → 2.0 (2.0) | ok |"
expect "$d/fake.md" "| ovl-0.04+0.02-small | 60 000 (fine ≤ 25 000) | 1000 (+2100 fine) |"
# the plots are overmps-compare's (compare-all; its Pareto front: tests/compare, Plotter.*):
# a results file without compare-all says there is none, and the bench draws none of its own
expect "$d/fake.md" "(no plot: the runs were not compared together)"
[ -e "$d/fake-pareto.png" ] && bad "the bench drew a plot of its own"
[ $fail -eq 0 ] && echo "bench.runVsErrorScript: all checks passed"
exit $fail
