# Shared helpers for end-to-end tests (sourced, not run). Each test gets the
# environment from ctest: INDIGOLOGD (the daemon), BUILD_DIR, SOURCE_DIR.
set -euo pipefail
: "${SOURCE_DIR:=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)}"
: "${BUILD_DIR:=$SOURCE_DIR/build}"
: "${INDIGOLOGD:=$BUILD_DIR/indigologd}"
cd "$SOURCE_DIR"

E2E_TMP=$(mktemp -d "${TMPDIR:-/tmp}/indigologd-e2e.XXXXXX")
trap 'rm -rf "$E2E_TMP"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }
pass() { echo "PASS: $*"; }

# The terms of the trace's records of one kind, space separated, in order.
trace_terms() {  # KIND FILE
  sed -n "s/.*\"kind\":\"$1\",\"term\":\"\([^\"]*\)\".*/\1/p" "$2" | paste -sd' ' -
}

expect_eq() {  # WHAT EXPECTED ACTUAL
  [ "$2" = "$3" ] || fail "$1: expected [$2], got [$3]"
}
