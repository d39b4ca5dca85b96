# Sourced by the shell tests (written once here): a line per check, and a scratch directory.
#   ok TEXT / bad TEXT    print "ok    TEXT" / "FAIL  TEXT" (bad also sets fail=1)
#   scratch NAME          $tmp = a fresh directory, removed at exit unless KEEP_TEST_DIRS=1
#                         (a test with more to clean at exit calls remove_scratch itself)
fail=0
ok()  { echo "ok    $*"; }
bad() { echo "FAIL  $*"; fail=1; }
remove_scratch() {
    [ -n "${tmp:-}" ] || return 0
    if [ "${KEEP_TEST_DIRS:-0}" = 1 ]; then echo "kept $tmp"; else rm -rf "$tmp"; fi
}
scratch() {
    tmp=$(mktemp -d "${TMPDIR:-/tmp}/$1.XXXXXX")
    trap remove_scratch EXIT
}
