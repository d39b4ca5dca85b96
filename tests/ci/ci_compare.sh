#!/usr/bin/env bash
# CI comparison: MPS kleefsman-uni-coarse to 0.6 s (VTK every 0.02 s, so the 0.56 s
# surface frame exists) and interFoam at 0.04 m to 0.6 s, run concurrently (1 thread,
# 1 rank) in a temporary directory, then
#   overmps-compare --mps ... [--vof ...] [--exp DATA] --out <tmp>/report \
#       --criteria compare/criteria/ci.yaml
# The test fails when a run fails or overmps-compare exits non-zero (a criterion failed).
# Without OpenFOAM it compares MPS alone against the experiment, with the criteria
# that need no VOF (ci.yaml minus the vof/vs_vof/surface lines); without the experiment
# it drops the vs_exp lines; without both it is skipped (77).
# Usage: ci_compare.sh OVERMPS OVERMPS_COMPARE SOURCE_DIR
#   env: OVERMPS_EXP_DATA (default SOURCE_DIR/../shared/data/kleefsman/test_case_2_exp_data.dat)
#        KEEP_TEST_DIRS=1 keeps the temporary directory; CI_END_TIME (default 0.6)
set -uo pipefail
mps_bin=${1:?usage: ci_compare.sh OVERMPS OVERMPS_COMPARE SOURCE_DIR}
cmp_bin=${2:?usage: ci_compare.sh OVERMPS OVERMPS_COMPARE SOURCE_DIR}
src=${3:?usage: ci_compare.sh OVERMPS OVERMPS_COMPARE SOURCE_DIR}
end=${CI_END_TIME:-0.6}
criteria="$src/compare/criteria/ci.yaml"
exp=${OVERMPS_EXP_DATA:-$src/../shared/data/kleefsman/test_case_2_exp_data.dat}
[ -f "$exp" ] || exp=""

have_foam=1
for tool in interFoam gmsh gmshToFoam foamDictionary checkMesh setFields; do
    command -v "$tool" >/dev/null 2>&1 || { have_foam=0; echo "note: $tool not installed: no VOF run"; break; }
done
if [ $have_foam = 0 ] && [ -z "$exp" ]; then
    echo "SKIP: neither OpenFOAM nor the experiment data ($src/../shared/data/kleefsman/...) is available"
    exit 77
fi
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"

. "$src/tests/support/testlib.sh"
scratch ci-compare
vof_pid=""; mps_pid=""
cleanup() {  # the runs are process groups of their own (setsid): stop them whole
    [ -n "$vof_pid" ] && kill -- "-$vof_pid" 2>/dev/null
    [ -n "$mps_pid" ] && kill -- "-$mps_pid" 2>/dev/null
    remove_scratch
}
trap cleanup EXIT
trap 'echo "interrupted"; exit 143' TERM INT
t0=$(date +%s)

if [ $have_foam = 1 ]; then
    setsid "$src/foamCases/damBreakObstacle/Allrun" --dx 0.04 --end-time "$end" --np 1 --out "$tmp/vof" \
        >"$tmp/vof-allrun.log" 2>&1 &
    vof_pid=$!
fi
setsid "$mps_bin" run "$src/mps/cases/kleefsman-uni-coarse.yaml" --out "$tmp/mps" --end-time "$end" --threads 1 \
    --set output.vtk_interval=0.02 >"$tmp/mps.log" 2>&1 &
mps_pid=$!
mps_rc=0
wait "$mps_pid" || mps_rc=$?
mps_pid=""
echo "MPS kleefsman-uni-coarse to $end s: exit $mps_rc after $(( $(date +%s) - t0 )) s"
vof_rc=0
if [ -n "$vof_pid" ]; then
    wait "$vof_pid" || vof_rc=$?
    vof_pid=""
    echo "VOF dx 0.04 to $end s: exit $vof_rc after $(( $(date +%s) - t0 )) s"
fi

fail=0
if [ $mps_rc -ne 0 ] && [ $mps_rc -ne 3 ]; then
    echo "FAIL  overmps exited $mps_rc"; tail -n 30 "$tmp/mps.log"; exit 1
fi
[ $mps_rc -eq 3 ] && { echo "FAIL  the MPS run diverged (exit 3); compared anyway"; tail -n 5 "$tmp/mps.log"; fail=1; }
if [ $vof_rc -ne 0 ]; then
    echo "FAIL  the VOF Allrun exited $vof_rc"; tail -n 30 "$tmp/vof-allrun.log"; exit 1
fi

args=(--mps "$tmp/mps" --out "$tmp/report")
crit="$tmp/ci.yaml"
cp "$criteria" "$crit"
if [ $have_foam = 1 ]; then
    args+=(--vof "$tmp/vof")
else
    # MPS alone against the experiment: drop the criteria that need the VOF run
    grep -Ev '^[[:space:]]*(vof\.|[^#]*\.vs_vof\.|[^#]*\.surface\.)' "$criteria" >"$crit"
fi
if [ -n "$exp" ]; then
    args+=(--exp "$exp")
else
    # VOF only: drop the criteria against the experiment
    echo "note: no experiment data: comparing against VOF only"
    grep -Ev '^[[:space:]]*[^#]*\.vs_exp\.' "$crit" >"$crit.tmp" && mv "$crit.tmp" "$crit"
fi
args+=(--criteria "$crit")
echo "overmps-compare ${args[*]}"
"$cmp_bin" "${args[@]}" >"$tmp/compare.log" 2>&1
crc=$?
cat "$tmp/compare.log"
[ -f "$tmp/report/report.md" ] &&
    awk '/^## Criteria/ { on = 1 } on && /^## Pressure/ { exit } on' "$tmp/report/report.md"
if [ $crc -ne 0 ]; then echo "FAIL  overmps-compare exited $crc"; fail=1; fi
echo "ci compare: $(( $(date +%s) - t0 )) s wall; $([ $fail -eq 0 ] && echo passed || echo FAILED)"
exit $fail
