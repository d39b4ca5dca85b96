#!/usr/bin/env bash
# A run killed with SIGKILL at random moments never leaves a truncated file, and the run
# finished by restarts equals the run never killed, byte for byte.
# hydrostatic.yaml to t = 0.2 s (100 steps, about 4 s) writing a VTK frame every step and a
# checkpoint every 4 steps, 1 thread. Eight times: start (or --restart) it, SIGKILL it 1 to 10
# steps past the last kill and a random part of a step (0-30 ms) later, then check
#  - every frame particles.pvd lists exists, is not a temporary file and ends with </VTKFile>
#    (at the end, when python3-vtk is installed, VTK's reader also opens every frame), and
#    no vtk/particles_*.vtu on disk is cut short;
#  - probes.csv: every row complete (as many fields as the header, the file ends with \n);
#  - the restart from checkpoint.bin is accepted (exit 0 or killed again, never 2).
# Finally a last --restart runs to the end: probes.csv and every frame equal the straight run's,
# and no temporary file is left. About 35 s on the loaded 2-core machine.
# Usage: kill_midwrite.sh OVERMPS_BIN CASES_DIR
set -uo pipefail
bin=${1:?usage: kill_midwrite.sh OVERMPS_BIN CASES_DIR}
cases=${2:?usage: kill_midwrite.sh OVERMPS_BIN CASES_DIR}
. "$(dirname "$0")/../support/testlib.sh"
scratch overmps-kill
scene=$cases/hydrostatic.yaml
opts=(--end-time 0.2 --threads 1 --set output.vtk_interval=0.002 --set output.checkpoint_steps=4)
havevtk=0
/usr/bin/python3 -c 'import vtk' 2>/dev/null && havevtk=1

"$bin" run "$scene" --out "$tmp/A" "${opts[@]}" >"$tmp/A.log" 2>&1 ||
  { cat "$tmp/A.log"; echo "FAIL  the straight run exited $?"; exit 1; }
frames=$(ls "$tmp"/A/vtk/*.vtu | wc -l)
[ "$frames" -eq 101 ] && ok "straight run: $frames frames" || bad "straight run: $frames frames, want 101"

# Files among the arguments that do not end with </VTKFile> (one tail for all: a fork per
# file would cost more than the run on a loaded machine).
cut_files() {
  [ $# -eq 0 ] && return
  [ "$(tail -qc 11 "$@" | grep -o '</VTKFile>' | wc -l)" -eq $# ] && return
  local f
  for f in "$@"; do { [ -f "$f" ] && tail -c 11 "$f" | grep -q '</VTKFile>'; } || echo "$f"; done
}

check_files() {  # DIR ROUND
  local d=$1 r=$2 f listed=() cut
  if [ -f "$d/particles.pvd" ]; then
    [ -z "$(cut_files "$d/particles.pvd")" ] || bad "kill $r: particles.pvd truncated"
    for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$d/particles.pvd"); do
      case "$(basename "$f")" in .*) bad "kill $r: the series lists a temporary file $f";; esac
      listed+=("$d/$f")
    done
    cut=$(cut_files "${listed[@]}")
    [ -z "$cut" ] && ok "kill $r: the ${#listed[@]} frames the series lists are whole" ||
      bad "kill $r: listed frames missing or truncated: $cut"
    if [ $havevtk -eq 1 ] && [ "$r" = final ]; then
      /usr/bin/python3 - "$d/particles.pvd" <<'PY' || bad "kill $r: VTK's reader failed on a listed frame"
import sys, os, xml.etree.ElementTree as ET, vtk
pvd = sys.argv[1]
for ds in ET.parse(pvd).getroot().findall('.//DataSet'):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(os.path.join(os.path.dirname(pvd), ds.get('file')))
    r.Update()
    if r.GetOutput().GetNumberOfPoints() == 0 or r.GetOutput().GetPointData().GetArray('pressure') is None:
        print('unreadable', ds.get('file')); sys.exit(1)
PY
    fi
  fi
  # Also those it does not list yet: a frame file is complete or absent, never cut.
  local onDisk=("$d"/vtk/particles_*.vtu)
  [ -f "${onDisk[0]}" ] || onDisk=()
  cut=$(cut_files "${onDisk[@]}")
  [ -z "$cut" ] || bad "kill $r: truncated frame files on disk: $cut"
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
rows=0
for r in 1 2 3 4 5 6 7 8; do
  if [ $started -eq 0 ] || [ ! -f "$d/checkpoint.bin" ]; then
    "$bin" run "$scene" --out "$d" --force "${opts[@]}" >>"$tmp/K.log" 2>&1 &
  else
    "$bin" run --restart "$d" >>"$tmp/K.log" 2>&1 &
  fi
  pid=$!
  started=1
  # 1 to 10 rows past where the last round was killed, then a random part of a step.
  target=$((rows + 1 + RANDOM % 10))
  while kill -0 $pid 2>/dev/null && [ "$(cat "$d/probes.csv" 2>/dev/null | wc -l)" -le $target ]; do sleep 0.01; done
  sleep "0.0$((RANDOM % 4))"
  kill -KILL $pid 2>/dev/null
  { wait $pid; } 2>/dev/null; rc=$?
  [ $rc -eq 0 ] && { ok "round $r: the run ended before the kill"; break; }
  [ $rc -eq 137 ] || bad "round $r: exit $rc before the kill (see below)"
  check_files "$d" $r
  rows=$(cat "$d/probes.csv" 2>/dev/null | wc -l)
done
"$bin" run --restart "$d" >>"$tmp/K.log" 2>&1; rc=$?
[ $rc -eq 0 ] && ok "the last --restart ran to the end" ||
  { bad "the last --restart exited $rc"; tail -5 "$tmp/K.log"; }
check_files "$d" final
cmp -s "$tmp/A/probes.csv" "$d/probes.csv" && ok "probes.csv equals the straight run's" ||
  bad "probes.csv differs from the straight run's"
# One checksum list for all frames of each run instead of a cmp per frame.
(cd "$tmp/A" && md5sum vtk/*.vtu) >"$tmp/A.md5"
(cd "$d" && md5sum vtk/*.vtu) >"$tmp/K.md5"
cmp -s "$tmp/A.md5" "$tmp/K.md5" && ok "all $frames frames equal the straight run's" ||
  bad "frames differ from the straight run's:" \
      "$(diff "$tmp/A.md5" "$tmp/K.md5" | grep -c '^>') of $(wc -l <"$tmp/K.md5")"
left=$(find "$d" -name '*.tmp' | wc -l)
[ "$left" -eq 0 ] && ok "no temporary file left" || bad "$left temporary files left: $(find "$d" -name '*.tmp')"
[ $fail -eq 0 ] && echo "kill_midwrite: all passed" || { echo "kill_midwrite: FAILED"; tail -20 "$tmp/K.log"; }
exit $fail
