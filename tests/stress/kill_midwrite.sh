#!/usr/bin/env bash
# A run killed with SIGKILL at random moments never leaves a truncated file, and the run
# finished by restarts equals the run never killed, byte for byte.
# hydrostatic.yaml to t = 0.2 s (100 steps, about 4 s) writing a VTK frame every step and a
# checkpoint every 4 steps, 1 thread. Up to eight times: start (or --restart) it, SIGKILL it
# after a random 0.1-0.8 s, then check
#  - every frame particles.pvd lists exists, is not a temporary file and ends with </VTKFile>
#    (at the end, when python3-vtk is installed, VTK's reader also opens every frame), and
#    no vtk/particles_*.vtu on disk is cut short;
#  - probes.csv: every row complete (as many fields as the header, the file ends with \n);
#  - the restart from checkpoint.bin is accepted (exit 0 or killed again, never 2).
# Finally a last --restart runs to the end: probes.csv and every frame equal the straight run's,
# and no temporary file is left. About 30 s on one loaded core.
# Usage: kill_midwrite.sh OVERMPS_BIN CASES_DIR
set -uo pipefail
bin=${1:?usage: kill_midwrite.sh OVERMPS_BIN CASES_DIR}
cases=${2:?usage: kill_midwrite.sh OVERMPS_BIN CASES_DIR}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/overmps-kill.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail=0
ok() { echo "ok    $*"; }
bad() { echo "FAIL  $*"; fail=1; }
scene=$cases/hydrostatic.yaml
opts=(--end-time 0.2 --threads 1 --set output.vtk_interval=0.002 --set output.checkpoint_steps=4)
havevtk=0
/usr/bin/python3 -c 'import vtk' 2>/dev/null && havevtk=1

"$bin" run "$scene" --out "$tmp/A" "${opts[@]}" >"$tmp/A.log" 2>&1 ||
  { cat "$tmp/A.log"; echo "FAIL  the straight run exited $?"; exit 1; }
frames=$(ls "$tmp"/A/vtk/*.vtu | wc -l)
[ "$frames" -eq 101 ] && ok "straight run: $frames frames" || bad "straight run: $frames frames, want 101"

check_files() {  # DIR ROUND
  local d=$1 r=$2 f n=0 broken=0
  if [ -f "$d/particles.pvd" ]; then
    tail -c 12 "$d/particles.pvd" | grep -q '</VTKFile>' || bad "kill $r: particles.pvd truncated"
    for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$d/particles.pvd"); do
      n=$((n + 1))
      case "$(basename "$f")" in .*) bad "kill $r: the series lists a temporary file $f";; esac
      { [ -f "$d/$f" ] && tail -c 12 "$d/$f" | grep -q '</VTKFile>'; } || { broken=$((broken + 1)); bad "kill $r: $f missing or truncated"; }
    done
    if [ $havevtk -eq 1 ] && [ "$r" = final ]; then
      /usr/bin/python3 - "$d/particles.pvd" <<'PY' || bad "kill $r: VTK's reader failed on a listed frame"
import sys, os, xml.etree.ElementTree as ET, vtk
pvd = sys.argv[1]
for ds in ET.parse(pvd).getroot().findall('.//DataSet'):
    r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(os.path.join(os.path.dirname(pvd), ds.get('file'))); r.Update()
    if r.GetOutput().GetNumberOfPoints() == 0 or r.GetOutput().GetPointData().GetArray('pressure') is None:
        print('unreadable', ds.get('file')); sys.exit(1)
PY
    fi
    [ $broken -eq 0 ] && ok "kill $r: the $n frames the series lists are whole"
  fi
  # Also those it does not list yet: a frame file is complete or absent, never cut.
  for f in "$d"/vtk/particles_*.vtu; do
    [ -f "$f" ] || continue
    tail -c 12 "$f" | grep -q '</VTKFile>' || bad "kill $r: $(basename "$f") is truncated"
  done
  if [ -f "$d/probes.csv" ]; then
    local bad_rows
    bad_rows=$(awk -F, 'NR == 1 { n = NF } NF != n { k++ } END { print k + 0 }' "$d/probes.csv")
    [ "$(tail -c 1 "$d/probes.csv" | od -An -c | tr -d ' ')" = '\n' ] || bad_rows=$((bad_rows + 1))
    [ "$bad_rows" -eq 0 ] && ok "kill $r: probes.csv rows complete ($(($(wc -l <"$d/probes.csv") - 1)))" ||
      bad "kill $r: $bad_rows incomplete rows in probes.csv"
  fi
}

d=$tmp/K
started=0
for r in 1 2 3 4 5 6 7 8; do
  if [ $started -eq 0 ] || [ ! -f "$d/checkpoint.bin" ]; then
    "$bin" run "$scene" --out "$d" --force "${opts[@]}" >>"$tmp/K.log" 2>&1 &
  else
    "$bin" run --restart "$d" >>"$tmp/K.log" 2>&1 &
  fi
  pid=$!
  started=1
  sleep "$(awk -v s=$RANDOM 'BEGIN { printf "%.2f", 0.1 + 0.7 * s / 32767 }')"
  kill -KILL $pid 2>/dev/null
  { wait $pid; } 2>/dev/null; rc=$?
  [ $rc -eq 0 ] && { ok "round $r: the run ended before the kill"; break; }
  [ $rc -eq 137 ] || bad "round $r: exit $rc before the kill (see below)"
  check_files "$d" $r
done
"$bin" run --restart "$d" >>"$tmp/K.log" 2>&1; rc=$?
[ $rc -eq 0 ] && ok "the last --restart ran to the end" || { bad "the last --restart exited $rc"; tail -5 "$tmp/K.log"; }
check_files "$d" final
cmp -s "$tmp/A/probes.csv" "$d/probes.csv" && ok "probes.csv equals the straight run's" || bad "probes.csv differs from the straight run's"
differ=0
for f in "$tmp"/A/vtk/*.vtu; do cmp -s "$f" "$d/vtk/$(basename "$f")" || differ=$((differ + 1)); done
[ $differ -eq 0 ] && [ "$(ls "$d"/vtk/*.vtu | wc -l)" -eq "$frames" ] && ok "all $frames frames equal the straight run's" ||
  bad "$differ frames differ from the straight run's"
left=$(find "$d" -name '*.tmp' | wc -l)
[ "$left" -eq 0 ] && ok "no temporary file left" || bad "$left temporary files left: $(find "$d" -name '*.tmp')"
[ $fail -eq 0 ] && echo "kill_midwrite: all passed" || { echo "kill_midwrite: FAILED"; tail -20 "$tmp/K.log"; }
exit $fail
