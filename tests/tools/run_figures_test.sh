#!/usr/bin/env bash
# tools/run-figures pair on two made-up runs whose differences are known: the run's pressure
# pulse is the reference's 10 % higher and 5 ms later, its height 0.01 m above the reference's
# 0.2 m everywhere (5 % of the largest height), its fine-volume drift 3 % once 200 fine
# particles exist (the 40 % row before that is left out), its wall time 0.25 of the reference's;
# a third probe, Q, stays dry in the reference and reads 50 Pa in the run.
# Usage: run_figures_test.sh SOURCE_DIR
set -uo pipefail
src=${1:?usage: run_figures_test.sh SOURCE_DIR}
. "$src/tests/support/testlib.sh"
scratch overmps-run-figures
python3 - "$tmp" <<'PY'
import json, os, sys
tmp = sys.argv[1]
def write(name, scale, shift, dh, wall, history, q=0.0):
    d = os.path.join(tmp, name)
    os.makedirs(d)
    with open(os.path.join(d, 'probes.csv'), 'w') as f:
        f.write('time,P,H,Q\n')
        for k in range(0, 20001):
            t = k * 1e-5
            x = t - 0.05 - shift  # a triangle 0.4 ms at the base, peak 10 kPa at 0.05 s
            p = scale * 1e4 * max(0.0, 1 - abs(x) / 2e-4)
            f.write(f'{t:.5f},{p:.6f},{0.2 + dh:.6f},{q:.1f}\n')
    probes = {'pressure': {'P': [0, 0, 0], 'Q': [0, 0, 0]}, 'height': {'H': [0, 0]}}
    j = {'wall_time_s': wall, 'scene': {'probes': probes}}
    if history:
        j['overlap'] = {'history_columns': ['time', 'fine_fluid', 'births', 'removals', 'volume_drift'],
                        'history': history}
    json.dump(j, open(os.path.join(d, 'run.json'), 'w'))
write('ref', 1.0, 0.0, 0.0, 100.0, None)
write('run', 1.1, 0.005, 0.01, 25.0,
      [[0.01, 50, 50, 0, 0.4], [0.02, 300, 300, 0, -0.03], [0.03, 400, 410, 10, 0.01]], q=50.0)
PY
"$src/tools/run-figures" pair "$tmp/ref" "$tmp/run" >"$tmp/out.md" 2>&1 ||
    { bad "run-figures pair: exit $?"; cat "$tmp/out.md"; }
line=$(grep -F '| run | ' "$tmp/out.md" | grep -v 'peak' || true)
check() { grep -F -- "$2" <<<"$line" >/dev/null && ok "$1" || bad "$1: '$2' not in: $line"; }
check "the 1 ms peak 10 % over the reference's" "(+10.0%)"
check "the onset 5 ms after the reference's" "(+5.0 ms)"
# each impulse from its own first sample over 1 kPa: the reference's triangle (2 Pa s) less the
# 0.0225 Pa s before x = -0.17 ms, the run's (2.2 Pa s) less 0.011 before x = -0.18 ms
check "the impulse over 50 ms from each one's onset" "| 2 (+10.7%) |"
check "the height 5 % of the largest height off" "| 5.00% |"
check "the drift counted from 200 fine particles" "| 3.0% |"
check "the wall time against the reference's" "(0.25)"
check "a probe dry in the reference has no ratio" "50 (reference dry)"
# --box 10: the reference's whole triangle (2 Pa s) in 10 ms, 200 Pa
"$src/tools/run-figures" pair "$tmp/ref" "$tmp/run" --box 10 >"$tmp/box.md" 2>&1 ||
    bad "run-figures pair --box: exit $?"
grep -F '| ref | 200 (+0.0%) |' "$tmp/box.md" >/dev/null && ok "the peak over a 10 ms box" ||
    bad "the peak over a 10 ms box: $(grep -F '| ref | ' "$tmp/box.md")"
exit $fail
