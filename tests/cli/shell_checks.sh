# Sourced by the shell tests of tests/cli (bash): the checks' bookkeeping, the tools a test
# needs, and its temporary folder.
#   fail MESSAGE, ok MESSAGE    one check failed (counted in $failures) or passed
#   require_command NAME HOW    exits 1 unless NAME is on the PATH; HOW says how to install it
#   make_temp_dir NAME          $tmp: a fresh folder named after NAME, removed on exit
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
ok() { echo "ok: $*"; }

require_command() {
  command -v "$1" >/dev/null 2>&1 || { echo "FAIL: $1 is not installed ($2)" >&2; exit 1; }
}

make_temp_dir() {
  tmp="$(mktemp -d "${TMPDIR:-/tmp}/$1.XXXXXX")"
  trap 'rm -rf "$tmp"' EXIT
}
