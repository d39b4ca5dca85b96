#!/usr/bin/env bash
# cmake --install into a temporary prefix: the tools, the scenes, the VOF case, the criteria,
# the ParaView script and the docs land under it (and nowhere else), and the installed tools
# run on the installed scenes. Usage: install_test.sh BUILD_DIR
set -u
build=$1
prefix=$(mktemp -d); trap 'rm -rf "$prefix"' EXIT
fail=0; ok() { echo "ok    $*"; }; bad() { echo "FAIL  $*"; fail=1; }
cmake --install "$build" --prefix "$prefix" >"$prefix.log" 2>&1 ||
  { cat "$prefix.log"; rm -f "$prefix.log"; echo "FAIL  cmake --install"; exit 1; }
rm -f "$prefix.log"
outside=$(grep -v "^$prefix/" "$build/install_manifest.txt" || true)
[ -z "$outside" ] && ok "every installed file is under the prefix ($(wc -l <"$build/install_manifest.txt") files)" ||
  bad "installed outside the prefix: $outside"
for x in bin/overmps bin/overmps-compare share/overmps/foamCases/damBreakObstacle/Allrun \
         share/overmps/tools/paraview-views; do
  [ -x "$prefix/$x" ] && ok "$x (executable)" || bad "no executable $x"
done
for f in share/overmps/cases/hydrostatic.yaml share/overmps/cases/kleefsman-uni-coarse.yaml \
         share/overmps/cases/kleefsman-opt.yaml share/overmps/foamCases/damBreakObstacle/system/controlDict \
         share/overmps/foamCases/damBreakObstacle/tank.geo share/overmps/criteria/ci.yaml \
         share/doc/overmps/README.md share/doc/overmps/LICENSE share/doc/overmps/scene-keys.md; do
  [ -f "$prefix/$f" ] && ok "$f" || bad "no $f"
done
[ ! -e "$prefix/share/overmps/foamCases/damBreakObstacle/.gitignore" ] && ok "no .gitignore installed" ||
  bad ".gitignore installed"
"$prefix/bin/overmps" --version | grep -q '^overmps [0-9]' && ok "installed overmps --version" ||
  bad "installed overmps --version"
"$prefix/bin/overmps-compare" --version | grep -q '^overmps-compare [0-9]' &&
  ok "installed overmps-compare --version" || bad "overmps-compare --version"
"$prefix/bin/overmps" check "$prefix/share/overmps/cases/kleefsman-opt.yaml" >/dev/null &&
  ok "installed check on an installed scene" ||
  bad "overmps check of the installed kleefsman-opt.yaml"
"$prefix/bin/overmps" run "$prefix/share/overmps/cases/hydrostatic.yaml" --out "$prefix/run" --end-time 0.004 \
    --threads 1 >"$prefix/run.log" 2>&1 &&
  [ -s "$prefix/run/probes.csv" ] && ok "installed run of an installed scene" ||
  bad "installed run: $(tail -2 "$prefix/run.log")"
exit $fail
