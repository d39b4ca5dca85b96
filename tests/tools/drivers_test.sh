#!/usr/bin/env bash
# The two drivers on tools/runs.py, for real but short (OpenFOAM needed; 77 = skipped without):
# 1. ./Allrun --no-install --end-time 0.05 --out <tmp> with no experiment file: exit 0, MPS and
#    VOF ran, compared, the report says the experiment is missing; bad options exit 1.
# 2. bench/run-vs-error --only uni-0.05,vof-0.04 --end-time 0.02: both runs measured (GNU time)
#    and compared, all of them together in compare-all, the table written.
# About 1-2 min on 2 cores. Usage: drivers_test.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
src=${1:?usage: drivers_test.sh SOURCE_DIR BUILD_DIR}
export OVERMPS_BUILD_DIR=${2:?usage: drivers_test.sh SOURCE_DIR BUILD_DIR}
for tool in interFoam gmsh gmshToFoam foamDictionary; do
    command -v "$tool" >/dev/null 2>&1 || { echo "SKIP: $tool not installed"; exit 77; }
done
. "$src/tests/support/testlib.sh"
scratch overmps-drivers

# --- 1. ./Allrun ---
"$src/Allrun" --help >"$tmp/help.txt" 2>&1 && grep -q -- "--no-install" "$tmp/help.txt" && ok "Allrun --help" ||
    bad "Allrun --help: $(head -3 "$tmp/help.txt")"
for args in "--profile x" "--np 0" "--schedule y" "--bogus"; do
    "$src/Allrun" --no-install $args >"$tmp/bad.txt" 2>&1; rc=$?
    [ $rc -eq 1 ] && grep -q "^Allrun: " "$tmp/bad.txt" && ok "Allrun $args: exit 1, says why" ||
        bad "Allrun $args: exit $rc: $(tail -1 "$tmp/bad.txt")"
done
out="$tmp/allrun"
OVERMPS_EXP_DATA="$tmp/no-such-experiment.dat" "$src/Allrun" --no-install --end-time 0.05 --np 2 --out "$out" \
    >"$tmp/allrun.log" 2>&1; rc=$?
[ $rc -eq 0 ] && ok "Allrun --end-time 0.05 without the experiment: exit 0" ||
    { bad "Allrun exit $rc"; tail -30 "$tmp/allrun.log"; }
grep -q '"status": "ok"' "$out/mps/kleefsman-uni-coarse/run.json" 2>/dev/null &&
    ok "MPS run in mps/kleefsman-uni-coarse" ||
    bad "no finished MPS run in $out/mps/kleefsman-uni-coarse"
[ -f "$out/vof/postProcessing/probes/0/p" ] && [ -f "$out/vof/case.foam" ] && ok "VOF case in vof/" ||
    bad "no VOF output in $out/vof"
for f in log.vof-Allrun log.compare mps/kleefsman-uni-coarse/log.overmps metrics.json; do
    [ -s "$out/$f" ] || bad "no $f"
done
grep -q "experiment: \*\*not available\*\* (file not found: \`$tmp/no-such-experiment.dat\`)" "$out/report.md" &&
    ok "report.md: the experiment is missing, and where it was looked for" ||
    bad "report.md does not say the experiment is missing"
grep -q "^- VOF case: " "$out/report.md" && ok "report.md: compared with the VOF case" ||
    bad "report.md names no VOF case"
grep -q "^### P1" "$tmp/allrun.log" && ok "Allrun prints the P1 table" || bad "Allrun printed no P1 table"
# a second run moves the first aside
OVERMPS_EXP_DATA="$tmp/no-such-experiment.dat" "$src/Allrun" --no-install --end-time 0.01 --np 2 --schedule sequential \
    --out "$out" >"$tmp/allrun2.log" 2>&1 || bad "the second Allrun exited $?"
[ -f "$out.previous/report.md" ] && grep -q "sequential on 2 cores" "$tmp/allrun2.log" &&
    ok "the earlier results in allrun.previous; --schedule sequential" || bad "no $out.previous/report.md"

# --- 2. bench/run-vs-error ---
exp=${OVERMPS_EXP_DATA:-$src/../shared/data/kleefsman/test_case_2_exp_data.dat}
"$src/bench/run-vs-error" --only uni-0.05,vof-0.04 --end-time 0.02 --threads 2 --out "$tmp/bench" \
    >"$tmp/bench.log" 2>&1; rc=$?
[ $rc -eq 0 ] && ok "run-vs-error --only uni-0.05,vof-0.04 --end-time 0.02: exit 0" ||
    { bad "run-vs-error exit $rc"; tail -30 "$tmp/bench.log"; }
json=$(ls "$tmp"/bench/*.json 2>/dev/null | head -1)
if [ -n "$json" ]; then
    python3 - "$json" "$exp" <<'PY' && ok "results: both runs measured and compared, in compare-all" || bad "results"
import json, os, sys
r = json.load(open(sys.argv[1])); have_exp = os.path.isfile(sys.argv[2]); bad = []
for run in r["runs"]:
    for k in ("exit_code", "status", "wall_s", "cpu_s", "max_rss_kb", "solver_wall_s", "steps", "count", "load_before"):
        if run.get(k) is None: bad.append(f"{run['name']} lacks {k}")
    if run.get("status") != "ok": bad.append(f"{run['name']} is {run.get('status')}")
    if have_exp and run.get("errors", {}).get("p1_peak") is None: bad.append(f"{run['name']} has no P1 peak")
vof = [x for x in r["runs"] if x["kind"] == "vof"]
if vof and not vof[0].get("ppe", {}).get("mean"): bad.append("the VOF run has no p_rgh iterations (solverInfo)")
if not r.get("complete") or r.get("compare_all", {}).get("exit_code") != 0: bad.append("compare-all did not run")
elif not os.path.isfile(r["compare_all"]["report"]): bad.append("no compare-all report")
print("\n".join(bad)); sys.exit(1 if bad else 0)
PY
    [ -f "${json%.json}.md" ] && ok "the table ${json##*/}" || bad "no ${json%.json}.md"
else bad "no results .json in $tmp/bench"; fi

[ $fail -eq 0 ] && echo "drivers: all checks passed"
exit $fail
