#!/usr/bin/env bash
# tools/fine-water on a made-up overlapping run whose answer is known: coarse water 0.2 m deep
# over the whole region, fine water over all of it but the last 0.1 m before its far face, a
# coarse particle whose cube lies beyond the near face and a wall particle that must be left
# out, the fine water packed in the near face's first slab, and the books of one face over two
# intervals.
# Usage: fine_water_test.sh SOURCE_DIR
set -uo pipefail
src=${1:?usage: fine_water_test.sh SOURCE_DIR}
. "$src/tests/support/testlib.sh"
scratch overmps-fine-water
/usr/bin/python3 - "$tmp" "$src" <<'PY' || { echo "FAIL  writing the runs"; exit 1; }
import json, os, sys
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
sys.path.insert(0, os.path.join(sys.argv[2], "tests", "support"))
from frames import write_run
tmp = sys.argv[1]

def grid(particles):
    pts, kind, level = vtkPoints(), vtkUnsignedCharArray(), vtkUnsignedCharArray()
    n, surface = vtkFloatArray(), vtkUnsignedCharArray()
    kind.SetName("type"); level.SetName("level"); n.SetName("number_density"); surface.SetName("free_surface")
    for x, y, z, k, l in particles:
        pts.InsertNextPoint(x, y, z); kind.InsertNextValue(k); level.InsertNextValue(l)
        # The fine water packed in the near face's first slab; the top layer's surface flag (and
        # its low number density) leaves it out of the mean.
        top = z > 0.15
        n.InsertNextValue(5.0 if top else 26.0 if (l == 1 and x < 0.55) else 20.0)
        surface.InsertNextValue(1 if top else 0)
    g = vtkUnstructuredGrid(); g.SetPoints(pts)
    for arr in (kind, level, n, surface):
        g.GetPointData().AddArray(arr)
    return g

lc, lf = 0.1, 0.05
coarse = [(0.55 + i * lc, 0.05 + j * lc, 0.05 + k * lc, 0, 0) for i in range(5) for j in range(10) for k in range(2)]
coarse += [(0.45, 0.05 + j * lc, 0.05, 0, 0) for j in range(10)]  # cubes beyond x = 0.5: not counted
fine = [(0.525 + i * lf, 0.025 + j * lf, 0.025 + k * lf, 0, 1) for i in range(8) for j in range(20) for k in range(4)]
wall = [(0.7, 0.5, 0.1, 1, 1)]
scene = {"resolution": {"spacing": lc},
         "geometry": {"tank": {"min": [0, 0, 0], "max": [2, 1, 1]}},
         "overlap": {"spacing": lf, "band_layers": 3, "crossing": "cube",
                     "region": {"min": [0.5, 0.0, 0.0], "max": [1.0, 1.0, 0.5]}}}
run = os.path.join(tmp, "ovl")
write_run(run, 0.2, grid(coarse + fine + wall), scene)
books = {"history_columns": ["time", "fine_fluid", "births", "removals", "volume_drift"],
         "history": [[0.1, 640, 0, 0, -0.1], [0.2, 640, 0, 0, -0.2]],
         "side_columns": ["time", "coarse_in", "coarse_out", "fine_in", "fine_out", "owed"],
         "sides": [{"name": "x = 0.5 (min)", "rows": [[0.1, 0.02, 0.01, 0.03, 0.0, 0.002],
                                                      [0.2, 0.0, 0.01, 0.0, 0.02, 0.004]]}]}
with open(os.path.join(run, "run.json"), "w") as f:
    json.dump({"scene": scene, "overlap": books}, f)
# The uniform fine run: the fine water everywhere, 0.1 m3.
uni = [(0.525 + i * lf, 0.025 + j * lf, 0.025 + k * lf, 0, 0) for i in range(10) for j in range(20) for k in range(4)]
write_run(os.path.join(tmp, "uni"), 0.2, grid(uni), {"resolution": {"spacing": lf}})
write_run(os.path.join(tmp, "uni-late"), 0.3, grid(uni), {"resolution": {"spacing": lf}})
PY
out=$("$src/tools/fine-water" "$tmp/ovl" --slabs 2 --reference "$tmp/uni" 2>&1) || bad "fine-water: exit $?: $out"
grep -F '| 0.500 - 0.550 | 0.01000 | 0.01000 | +0.0% | 0.01000 | +0.0% | 26.00 | 20.00 |' <<<"$out" >/dev/null &&
    ok "the near face's first slab: half of each coarse cube, the fine particles whole, packed" ||
    bad "first slab: $out"
grep -F '| 0.900 - 0.950 | 0.01000 | 0.00000 | -100.0% | 0.01000 | -100.0% |' <<<"$out" >/dev/null &&
    ok "the far face's band without fine water read as -100 %" || bad "far band: $out"
grep -F '| 0.650 - 0.750 | 0.02000 | 0.02000 | +0.0% | 0.02000 | +0.0% | 20.00 | 20.00 |' <<<"$out" >/dev/null &&
    ok "an inner slab: the wall particle left out" || bad "inner slab: $out"
grep -F '| all | 0.10000 | 0.08000 | -20.00% | 0.10000 | -20.00% |' <<<"$out" >/dev/null &&
    ok "the totals: the cubes beyond the near face left out" || bad "totals: $out"
grep -F 'run.json volume drift at 0.200 s: -20.00%' <<<"$out" >/dev/null && ok "the drift at the frame's time" ||
    bad "drift: $out"
grep -F '| x = 0.5 (min) | +0.00000 | +0.01000 | +0.00400 |' <<<"$out" >/dev/null &&
    ok "the books over both intervals and the owed water at the frame" || bad "books: $out"
out=$("$src/tools/fine-water" "$tmp/ovl" --from 0.1 2>&1)
grep -F '| x = 0.5 (min) | -0.01000 | -0.02000 | +0.00400 |' <<<"$out" >/dev/null &&
    ok "--from: the second interval only" || bad "--from: $out"
"$src/tools/fine-water" "$tmp/ovl" --reference "$tmp/uni-late" >/dev/null 2>&1 &&
    bad "a reference without a frame at the run's time accepted" || ok "a reference without the frame's time refused"
"$src/tools/fine-water" "$tmp/uni" >/dev/null 2>&1 && bad "a uniform run read as overlapping" ||
    ok "a run without an overlap refused"
exit $fail
