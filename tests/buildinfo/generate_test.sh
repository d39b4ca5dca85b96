#!/usr/bin/env bash
# buildinfo/generate.cmake: the commit baked into --version and run.json. In this repository's
# work tree it is git's HEAD (with -dirty when tracked files differ); in a source tree without
# .git, or in a folder inside some other repository, it is "unknown"; -DOVERMPS_COMMIT wins.
# Usage: generate_test.sh SOURCE_DIR
set -u
src=$1; gen=$src/buildinfo/generate.cmake; tpl=$src/buildinfo/BuildInfo.cpp.in
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
fail=0
commit_of() {  # commit_of SOURCE_DIR [OVERRIDE]: the commit() the generator writes
  cmake -DSOURCE_DIR="$1" -DOUT="$d/out.cpp" -DTEMPLATE="$tpl" -DVERSION=9.9.9 -DBUILD_TYPE=Test \
        "-DCOMPILER=cc 1" "-DCOMMIT_OVERRIDE=${2:-}" -P "$gen" >/dev/null 2>&1 ||
    { echo "generate.cmake failed"; return; }
  sed -n 's/.*commit() { return "\(.*\)"; }.*/\1/p' "$d/out.cpp"
}
expect() {  # expect LABEL GOT WANT_REGEX
  if [[ "$2" =~ ^$3$ ]]; then echo "ok    $1: $2"; else echo "FAIL  $1: got '$2', want $3"; fail=1; fi
}
mkdir -p "$d/plain"
expect "a tree without .git" "$(commit_of "$d/plain")" unknown
expect "a folder inside a repository" "$(commit_of "$src/mps")" unknown
expect "-DOVERMPS_COMMIT" "$(commit_of "$d/plain" 0123abcd)" 0123abcd
if git -C "$src" rev-parse --show-toplevel >/dev/null 2>&1 &&
   [ "$(cd "$(git -C "$src" rev-parse --show-toplevel)" && pwd -P)" = "$(cd "$src" && pwd -P)" ]; then
  head=$(git -C "$src" rev-parse --short=12 HEAD)
  expect "this work tree" "$(commit_of "$src")" "$head(-dirty)?"
  # A repository of its own with one commit, then a changed tracked file: -dirty.
  git init -q "$d/repo" && echo a >"$d/repo/f" && git -C "$d/repo" add f &&
    git -C "$d/repo" -c user.name=t -c user.email=t@t commit -q -m one
  h=$(git -C "$d/repo" rev-parse --short=12 HEAD)
  expect "a clean repository" "$(commit_of "$d/repo")" "$h"
  echo b >"$d/repo/f"
  expect "a changed tracked file" "$(commit_of "$d/repo")" "$h-dirty"
  grep -q 'version() { return "9.9.9"; }' "$d/out.cpp" && echo "ok    version written" ||
    { echo "FAIL  version"; fail=1; }
else
  echo "skip  $src is not a git work tree: the git cases are not checked"
fi
exit $fail
