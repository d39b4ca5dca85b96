#!/usr/bin/env bash
# tools/run-figures ripple on a made-up gauge: it falls 0.2 m/s with a 5 mm sine of 10 ms period
# on it (RMS 3.5 mm, 200 sign changes a second) against a measurement that falls the same without
# it; the 50 ms means at 0.5 s are both 0.4 m.
# Usage: run_figures_ripple_test.sh SOURCE_DIR
set -uo pipefail
src=${1:?usage: run_figures_ripple_test.sh SOURCE_DIR}
. "$src/tests/support/testlib.sh"
scratch overmps-run-figures-ripple
python3 - "$tmp" <<'PY'
import math, os, sys
tmp = sys.argv[1]
d = os.path.join(tmp, 'rippled')
os.makedirs(d)
with open(os.path.join(d, 'probes.csv'), 'w') as f:
    f.write('time,H4\n')
    for k in range(0, 10001):
        t = k * 1e-4
        f.write(f'{t:.4f},{0.5 - 0.2 * t + 0.005 * math.sin(2 * math.pi * t / 0.01 + 0.3):.7f}\n')
with open(os.path.join(tmp, 'exp.dat'), 'w') as f:
    f.write('time P1 P2 P3 P4 P5 P6 P7 P8 H3 H2 H1 H4\n')
    for k in range(0, 1001):
        t = k * 1e-3
        f.write(f'{t:.3f} ' + '0 ' * 11 + f'{0.5 - 0.2 * t:.7f}\n')
PY
"$src/tools/run-figures" ripple "$tmp/rippled" --exp "$tmp/exp.dat" >"$tmp/ripple.md" 2>&1 ||
    { bad "run-figures ripple: exit $?"; cat "$tmp/ripple.md"; }
grep -E '^\| rippled \| 3\.5 \| 5\.0 \| 200 \| 0\.4000 \([+-]0\.0%\) \|$' "$tmp/ripple.md" >/dev/null &&
    ok "the ripple's RMS, largest and sign changes (a 10 ms period), the level's 50 ms mean" ||
    bad "ripple: $(cat "$tmp/ripple.md")"
grep -F '| measurement | 0.0 | 0.0 |' "$tmp/ripple.md" >/dev/null &&
    ok "a measurement without a ripple" || bad "ripple's measurement row: $(cat "$tmp/ripple.md")"
"$src/tools/run-figures" ripple "$tmp/rippled" --exp "$tmp/exp.dat" --probe H9 >/dev/null 2>&1 &&
    bad "ripple of a probe nobody has: exit 0" || ok "ripple refuses a probe the measurement lacks"
exit $fail
