#!/usr/bin/env bash
# tools/run-figures history on a made-up measurement, MPS run and interFoam case whose answers are
# known: the measured H2 is 0.341 m throughout, the run's 0.0341 m above it (NMAE 0.100 in every
# window) and 3.5 s long (the 3-4 s window and 0-4 s left out); the run's energy rows give the
# kinetic energy and what was lost; the interFoam case has two cells of 0.001 m3, one full of
# water moving at 2 m/s at 0.5 s (2 J), the other, centred 5.05 m up, emptied (49.5 J of
# potential released).
# Usage: run_figures_history_test.sh SOURCE_DIR
set -uo pipefail
src=${1:?usage: run_figures_history_test.sh SOURCE_DIR}
. "$src/tests/support/testlib.sh"
scratch overmps-run-figures-history
python3 - "$tmp" <<'PY'
import json, os, sys
tmp = sys.argv[1]
with open(os.path.join(tmp, 'exp.dat'), 'w') as f:
    f.write('Time (s) P1 P2 P3 P4 P5 P6 P7 P8 H1 H2 H3 H4\n')
    for k in range(4001):
        f.write(f'{k * 1e-3:.4f} ' + '0 ' * 8 + '0.1 0.341 0.2 0.3\n')
run = os.path.join(tmp, 'run')
os.makedirs(run)
with open(os.path.join(run, 'probes.csv'), 'w') as f:
    f.write('time,H1,H2\n')
    for k in range(3501):
        f.write(f'{k * 1e-3:.4f},0.25,0.3751\n')
cols = ['time', 'kinetic', 'potential', 'viscous', 'collisions', 'pressure', 'regularisation']
rows = [[0.0, 0, 1000, 0, 0, 0, 0], [0.5, 300, 600, -60, 0, -30, 0], [1.0, 400, 400, -150, 0, -50, 0],
        [1.5, 200, 350, -300, 0, -100, 0]]
json.dump({'diagnostics': {'columns': cols, 'rows': rows}}, open(os.path.join(run, 'run.json'), 'w'))
case = os.path.join(tmp, 'foam')
def field(t, name, kind, values):
    d = os.path.join(case, t)
    os.makedirs(d, exist_ok=True)
    body = '\n'.join(values)
    open(os.path.join(d, name), 'w').write(
        'FoamFile\n{\n    format      ascii;\n    class       vol%sField;\n}\n\n' % kind +
        f'internalField   nonuniform List<{kind.lower()}>\n{len(values)}\n(\n{body}\n)\n;\n')
field('0', 'alpha.water', 'Scalar', ['1', '1'])
field('0.5', 'alpha.water', 'Scalar', ['1', '0'])
field('0.5', 'U', 'Vector', ['(2 0 0)', '(0 0 0)'])
field('0.5', 'V', 'Scalar', ['0.001', '0.001'])
field('0.5', 'C', 'Vector', ['(0.05 0.05 0.05)', '(0.05 0.05 5.05)'])
for probe in ('H1', 'H2'):
    g = os.path.join(case, 'postProcessing', 'height' + probe, '0')
    os.makedirs(g)
    with open(os.path.join(g, 'alpha.water'), 'w') as f:
        f.write('# Probe 0 (0.992 0.5 0.1)\n# Probe 1 (0.992 0.5 0.3)\n# Time\n')
        for k in range(4001):
            f.write(f'{k * 1e-3:.4f} 1 {0.705 if probe == "H2" else 0.5}\n')
PY
"$src/tools/run-figures" history "$tmp/run" "$tmp/foam" --exp "$tmp/exp.dat" >"$tmp/out.md" 2>&1 ||
    { bad "run-figures history: exit $?"; cat "$tmp/out.md"; }
row() { grep -F "| $1 | " "$tmp/out.md" || true; }
check() { grep -F -- "$3" <<<"$(row "$1")" >/dev/null && ok "$2" || bad "$2: '$3' not in: $(row "$1")"; }
check run "H2 0.1 of the measured largest height off in every window the run covers" \
    "| 0.100 / 0.100 / 0.100 / - | - |"
check run "H1 and H2 at 1.7 s" "| 0.250 / 0.375 |"
check run "the kinetic energy at 0.5 / 1.0 / 1.5 s" "| 300 / 400 / 200 |"
check run "the energy lost: potential released less kinetic" "| 100 / 200 / 450 |"
check run "what the viscosity and the pressure step took by 1 s" "| 150 / 50 |"
# interFoam: the gauge 0.2 m of probe spacing times (1 + 0.705) = 0.341 m, on the measurement
check foam "the interFoam gauge summed over its column" "| 0.000 / 0.000 / 0.000 / 0.000 | 0.000 |"
check foam "the interFoam water's kinetic energy" "| 2 / - / - |"
check foam "the interFoam energy lost: 49.5 J of potential released less the 2 J kinetic" "| 47 / - / - |"
exit $fail
