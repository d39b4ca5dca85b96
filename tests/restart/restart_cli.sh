#!/usr/bin/env bash
# overmps run --restart DIR: a run continued from its checkpoint equals the run never stopped,
# byte for byte in probes.csv, particles.pvd and every VTK frame (1 thread, so the same
# thread count on both sides). hydrostatic-overlap.yaml to t = 0.12 s (60 steps, births and
# removals of fine particles), VTK every 0.03 s:
#  1. A straight to 0.12 s;  B --end-time 0.06 (an output time), then --restart --end-time 0.12;
#  2. SIGTERM after a random number of steps: exit 143, run.json "interrupted", then --restart;
#  3. SIGINT the same way: exit 130;
#  4. refused restarts exit 2 naming the file and change nothing: a corrupt checkpoint, an
#     --end-time before the checkpoint, --set with --restart, a directory with no checkpoint;
#  5. output.checkpoint_wall_s: a run killed after 40 steps restarts past step 0 when it
#     checkpoints every 0.05 s of wall time, from step 0 with both keys 0.
# About 30 s on the loaded 2-core machine. Usage: restart_cli.sh OVERMPS_BIN CASES_DIR
set -uo pipefail
bin=${1:?usage: restart_cli.sh OVERMPS_BIN CASES_DIR}
cases=${2:?usage: restart_cli.sh OVERMPS_BIN CASES_DIR}
. "$(dirname "$0")/../support/testlib.sh"
scratch overmps-restart
scene=$cases/hydrostatic-overlap.yaml
opts=(--threads 1 --set output.vtk_interval=0.03)

# The outputs of DIR equal those of A byte for byte.
same_as_A() {
  local dir=$1 what=$2 f
  cmp -s "$tmp/A/probes.csv" "$dir/probes.csv" && ok "$what: probes.csv equals the straight run's" ||
    bad "$what: probes.csv differs from the straight run's" \
        "($(wc -l <"$dir/probes.csv") against $(wc -l <"$tmp/A/probes.csv") lines)"
  cmp -s "$tmp/A/particles.pvd" "$dir/particles.pvd" && ok "$what: particles.pvd equal" ||
    bad "$what: particles.pvd differs"
  local n=0 differ=0
  for f in "$tmp"/A/vtk/*.vtu; do
    n=$((n + 1))
    cmp -s "$f" "$dir/vtk/$(basename "$f")" || differ=$((differ + 1))
  done
  [ "$(ls "$dir"/vtk/*.vtu | wc -l)" -eq "$n" ] && [ $differ -eq 0 ] && ok "$what: all $n VTK frames equal" ||
    bad "$what: $differ of $n VTK frames differ, or the frame count does"
}
status() { sed -n 's/^ *"status": *"\([a-z]*\)".*/\1/p' "$1/run.json" | head -1; }

"$bin" run "$scene" --out "$tmp/A" --end-time 0.12 "${opts[@]}" >"$tmp/A.log" 2>&1 ||
  { cat "$tmp/A.log"; echo "FAIL  the straight run exited $?"; exit 1; }
rows=$(($(wc -l <"$tmp/A/probes.csv") - 1))
[ "$rows" -eq 61 ] && ok "straight run: $rows probe rows (t = 0 and 60 steps)" || bad "straight run: $rows probe rows"

# 1. stop at an end time, continue to a later one
"$bin" run "$scene" --out "$tmp/B" --end-time 0.06 "${opts[@]}" >"$tmp/B.log" 2>&1 || bad "run to 0.06 exited $?"
"$bin" run --restart "$tmp/B" --end-time 0.12 >>"$tmp/B.log" 2>&1; rc=$?
[ $rc -eq 0 ] && ok "--restart --end-time 0.12 exits 0" || { bad "--restart exits $rc"; tail -3 "$tmp/B.log"; }
same_as_A "$tmp/B" "end time 0.06 + restart"
[ "$(status "$tmp/B")" = ok ] && ok "run.json status ok after the restart" || bad "run.json status $(status "$tmp/B")"

# 2, 3. a signal after a random number of steps (3 to 40 of 60), then a restart with the end time of the run
for sig in TERM INT; do
  d=$tmp/$sig
  want=$((RANDOM % 38 + 3))
  "$bin" run "$scene" --out "$d" --end-time 0.12 "${opts[@]}" >"$d.log" 2>&1 &
  pid=$!
  while kill -0 $pid 2>/dev/null && [ "$(cat "$d/probes.csv" 2>/dev/null | wc -l)" -lt $((want + 2)) ]; do
    sleep 0.02
  done
  kill -s $sig $pid 2>/dev/null
  wait $pid; rc=$?
  code=$([ $sig = TERM ] && echo 143 || echo 130)
  [ $rc -eq $code ] && ok "SIG$sig after $want+ steps: exit $rc" || bad "SIG$sig: exit $rc, want $code"
  [ "$(status "$d")" = interrupted ] && ok "SIG$sig: run.json status interrupted" ||
    bad "SIG$sig: run.json status '$(status "$d")'"
  grep -q -- "--restart" "$d.log" && ok "SIG$sig: the log says how to continue" ||
    bad "SIG$sig: no restart hint in the log"
  "$bin" run --restart "$d" >>"$d.log" 2>&1 || { bad "SIG$sig: --restart exited $?"; tail -3 "$d.log"; }
  same_as_A "$d" "SIG$sig + restart"
done

# 4. refused restarts: exit 2, the file named, nothing changed
refused() {  # WHAT NEEDLE ARGS...
  local what=$1 needle=$2; shift 2
  local before; before=$(cd "$tmp/B" && cat probes.csv run.json particles.pvd | md5sum)
  "$bin" run "$@" >"$tmp/refused.log" 2>&1; local rc=$?
  [ $rc -eq 2 ] && ok "$what: exit 2" || bad "$what: exit $rc, want 2"
  grep -q -- "$needle" "$tmp/refused.log" && ok "$what: message names $needle" ||
    bad "$what: message: $(head -1 "$tmp/refused.log")"
  [ "$(cd "$tmp/B" && cat probes.csv run.json particles.pvd | md5sum)" = "$before" ] && ok "$what: nothing changed" ||
    bad "$what: the run directory changed"
}
cp "$tmp/B/checkpoint.bin" "$tmp/good.bin"
printf '\x55' | dd of="$tmp/B/checkpoint.bin" bs=1 seek=1000 conv=notrunc status=none
refused "corrupt checkpoint" "checkpoint.bin" --restart "$tmp/B"
cp "$tmp/good.bin" "$tmp/B/checkpoint.bin"
refused "--end-time before the checkpoint" "--end-time" --restart "$tmp/B" --end-time 0.05
refused "--set with --restart" "excludes" --restart "$tmp/B" --set time.courant=0.3
mkdir -p "$tmp/empty"
refused "no checkpoint" "checkpoint" --restart "$tmp/empty"
[ -z "$(ls -A "$tmp/empty")" ] && ok "no checkpoint: wrote nothing" || bad "no checkpoint: wrote into the directory"

# 5. the checkpoint keys: killed (SIGKILL) after 40 of 60 steps, a run checkpointing every
#    0.05 s of wall time restarts past t = 0, one with both keys 0 from t = 0 (its first checkpoint).
for keys in "checkpoint_wall_s=0.05 checkpoint_steps=0" "checkpoint_wall_s=0 checkpoint_steps=0"; do
  d=$tmp/keys
  rm -rf "$d"
  set -- $keys
  "$bin" run "$cases/hydrostatic.yaml" --out "$d" --end-time 0.12 --threads 1 --set "output.$1" --set "output.$2" \
      >"$d.log" 2>&1 &
  pid=$!
  while kill -0 $pid 2>/dev/null && [ "$(cat "$d/probes.csv" 2>/dev/null | wc -l)" -lt 42 ]; do sleep 0.02; done
  kill -KILL $pid 2>/dev/null
  { wait $pid; } 2>/dev/null
  "$bin" run --restart "$d" >"$d.log" 2>&1 || bad "$keys: --restart exited $?"
  step=$(sed -n 's/.*restart of .* (step \([0-9]*\)).*/\1/p' "$d.log")
  if [ "$1" = checkpoint_wall_s=0.05 ]; then
    [ "${step:-0}" -gt 0 ] && ok "$keys: restarted from step $step" ||
      bad "$keys: restarted from step '${step}', want > 0"
  else
    [ "$step" = 0 ] && ok "$keys: restarted from step 0" || bad "$keys: restarted from step '${step}', want 0"
  fi
done

[ $fail -eq 0 ] && echo "restart_cli: all passed" || echo "restart_cli: FAILED"
exit $fail
