# Shared set-up of the shell tests in tests/etc: `. checkFunctions.sh PROJECT` sets project,
# a scratch folder work (removed on exit), failures = 0 and check "what" command... (prints ok or
# FAIL and counts the failures).
set -u
project="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
check() {
    local what="$1"; shift
    if "$@"; then echo "ok   - $what"; else echo "FAIL - $what"; failures=$((failures + 1)); fi
}
