#!/usr/bin/env bash
# Builds the scene-loader fuzzer (scene_fuzzer.cpp) with clang++ -fsanitize=fuzzer,address,
# undefined straight from the loader's sources, and runs it for a bounded time over a seed
# corpus: the shipped scenes, the bad-input base, the bad scenes and fuzz/seeds (scenes with
# --set overrides after a NUL byte). Fails on any finding (the reproducer is left as
# OUT_DIR/crash-*); exits 77 (ctest: skipped) when clang++ or libFuzzer is missing.
# Usage: run_fuzzer.sh SOURCE_DIR OUT_DIR SECONDS EIGEN_INCLUDE_DIRS YAML_CPP_LIBRARY
# (OVERMPS_FUZZ_CXX: the compiler, default clang++)
set -euo pipefail
src=$1 out=$2 secs=$3 eigen=$4 yamllib=$5
cxx=${OVERMPS_FUZZ_CXX:-clang++}
command -v "$cxx" >/dev/null || { echo "skipped: no $cxx on PATH (install clang and libclang-rt-dev)"; exit 77; }
mkdir -p "$out"
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' >"$out/probe.cpp"
"$cxx" -fsanitize=fuzzer "$out/probe.cpp" -o "$out/probe" 2>"$out/probe.log" ||
  { echo "skipped: $cxx cannot link -fsanitize=fuzzer (libFuzzer missing: install libclang-rt-dev)"; exit 77; }

cd "$src"
bin=$out/scene_fuzzer
dirs=(mps/src/scene mps/src/core mps/src/geometry mps/src/level mps/src/operators tests/stress/fuzz)
if [ ! -x "$bin" ] || [ -n "$(find "${dirs[@]}" -newer "$bin" -print -quit)" ]; then
  incs=(-Imps/src)
  IFS=';' read -ra e <<<"$eigen"
  for d in "${e[@]}"; do incs+=(-isystem "$d"); done
  echo "building $bin"
  flags=(-std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined "${incs[@]}")
  srcs=(mps/src/scene/*.cpp mps/src/core/*.cpp mps/src/geometry/ParticleGenerator.cpp
        mps/src/level/Particles.cpp mps/src/output/Checkpoint.cpp mps/src/output/AtomicFile.cpp
        mps/src/operators/LevelConstants.cpp
        tests/stress/fuzz/scene_fuzzer.cpp)
  # One compiler per source, all at once: the build is most of this test's time.
  mkdir -p "$out/obj"
  objs=() pids=()
  for f in "${srcs[@]}"; do
    o=$out/obj/$(echo "$f" | tr / _).o
    objs+=("$o")
    "$cxx" "${flags[@]}" -c "$f" -o "$o" & pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p"; done
  "$cxx" "${flags[@]}" "${objs[@]}" "$yamllib" -o "$bin"
fi
# Seeds are copied so that what the fuzzer adds stays in the build tree.
mkdir -p "$out/corpus" "$out/seeds"
cp mps/cases/*.yaml tests/stress/*.yaml tests/stress/bad-scenes/*.yaml tests/stress/fuzz/seeds/* "$out/seeds/"
echo "fuzzing for $secs s (log: $out/fuzz.log)"
rc=0
# libFuzzer's own exit code for a finding is 77, which ctest would take for "skipped".
"$bin" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=8192 -error_exitcode=1 -timeout_exitcode=1 \
  -dict=tests/stress/fuzz/scene.dict -artifact_prefix="$out/" -print_final_stats=1 \
  "$out/corpus" "$out/seeds" >"$out/fuzz.log" 2>&1 || rc=$?
tail -40 "$out/fuzz.log"
[ "$rc" -eq 77 ] && rc=1
exit "$rc"
