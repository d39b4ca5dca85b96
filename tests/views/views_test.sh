#!/usr/bin/env bash
# tools/paraview-views: bad input and a missing display are refused with their exit codes; under
# Xvfb it renders the MPS fluid by pressure and a VOF surface into PNGs of the asked size, and
# overmps-compare embeds them in report.md and report.html. The rendering part is skipped (77)
# without xvfb-run or VTK's Python rendering modules (Debian: xvfb, xauth, python3-vtk9).
# Usage: views_test.sh OVERMPS OVERMPS_COMPARE SOURCE_DIR
set -u
mps=$1 cmp=$2 src=$3; views=$src/tools/paraview-views; py=/usr/bin/python3
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
fail=0; ok() { echo "ok    $*"; }; bad() { echo "FAIL  $*"; fail=1; }
mkdir -p "$d/empty"
"$py" "$views" --mps "$d/empty" --out "$d/v0" >"$d/log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q 'particles.pvd not found' "$d/log" && ok "no particles.pvd: exit 2" ||
  bad "no particles.pvd: exit $rc: $(cat "$d/log")"
"$mps" run "$src/mps/cases/hydrostatic.yaml" --out "$d/run" --end-time 0.02 --threads 1 \
    --set output.vtk_interval=0.01 >"$d/run.log" 2>&1 || { bad "overmps run: $(tail -2 "$d/run.log")"; exit 1; }
env -u DISPLAY "$py" "$views" --mps "$d/run" --out "$d/v0" >"$d/log" 2>&1; rc=$?
[ $rc -eq 3 ] && grep -q 'xvfb-run' "$d/log" && ok "no display: exit 3, says xvfb-run" ||
  bad "no display: exit $rc: $(cat "$d/log")"
if ! command -v xvfb-run >/dev/null || ! "$py" -c 'import vtkmodules.vtkRenderingOpenGL2' 2>/dev/null; then
  echo "skip  rendering: no xvfb-run or no python3-vtk9 (Debian: xvfb, xauth, python3-vtk9)"
  [ $fail -eq 0 ] && exit 77 || exit 1
fi
# A VOF case with one free surface: the plane z = 0.3 across the tank at t = 0.02.
mkdir -p "$d/vof/postProcessing/freeSurface/0.02"
"$py" - "$d/vof/postProcessing/freeSurface/0.02/freeSurface.vtp" <<'PY'
import sys
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
p = vtkPlaneSource(); p.SetOrigin(0, 0, 0.3); p.SetPoint1(0.6, 0, 0.3); p.SetPoint2(0, 0.3, 0.3); p.SetResolution(10, 5)
w = vtkXMLPolyDataWriter(); w.SetFileName(sys.argv[1]); w.SetInputConnection(p.GetOutputPort()); w.Write()
PY
xvfb-run -a -s "-screen 0 1400x800x24" "$py" "$views" --mps "$d/run" --vof "$d/vof" --out "$d/rep/views" \
    --times 0.01,0.02 --size 640x400 --pmax 4000 >"$d/log" 2>&1; rc=$?
[ $rc -eq 0 ] && ok "rendered under Xvfb" || { bad "paraview-views exit $rc: $(tail -5 "$d/log")"; exit 1; }
"$py" - "$d/rep/views" <<'PY' && ok "PNGs of 640x400, coloured, MPS and VOF differ; views.json lists them" ||
  bad "the pictures: see above"
import json, os, sys
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy
d = sys.argv[1]; v = json.load(open(os.path.join(d, "views.json")))["views"]
assert [x["time"] for x in v] == [0.01, 0.02], v
assert "vof_png" not in v[0] or v[0]["vof_time"] == 0.02
assert v[1]["vof_png"] == "vof-0.02.png" and v[1]["mps_time"] == 0.02, v[1]
def pixels(name):
    r = vtkPNGReader(); r.SetFileName(os.path.join(d, name)); r.Update()
    assert r.GetOutput().GetDimensions()[:2] == (640, 400), (name, r.GetOutput().GetDimensions())
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3]
m, f = pixels("mps-0.02.png"), pixels("vof-0.02.png")
colours = len({tuple(p) for p in m[::7]})
assert colours > 20, f"MPS picture has {colours} colours"
# The pressure scale: some particles are well above 0 Pa (not blue): red > blue somewhere.
assert ((m[:, 0].astype(int) - m[:, 2].astype(int)) > 100).sum() > 50, "no warm colour in the MPS picture"
assert (m != f).any(axis=1).sum() > 1000, "MPS and VOF pictures are the same"
PY
"$cmp" --mps "$d/run" --vof "$d/vof" --no-plots --out "$d/rep" >"$d/cmp.log" 2>&1 ||
  bad "overmps-compare: $(tail -3 "$d/cmp.log")"
grep -q '^## ParaView views' "$d/rep/report.md" && grep -q '](views/mps-0.02.png)' "$d/rep/report.md" &&
  ok "report.md embeds the views" || bad "report.md has no views"
n=$(grep -o 'data:image/png;base64' "$d/rep/report.html" | wc -l)
[ "$n" -eq 4 ] && ok "report.html inlines the 4 pictures" || bad "report.html inlines $n pictures, want 4"
exit $fail
