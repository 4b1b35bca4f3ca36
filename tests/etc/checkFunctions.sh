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

# A small settled sample in DIR, as the wetInclinedPlane tutorial's -test prepares it: 200 grains
# packed and glued (needs etc/RunFunctions). Exits the test when it cannot be made.
smallSample() {
    local dir="$1"
    cp -r "$project/tutorials/wetInclinedPlane/sample" "$dir"
    setDictionaryValue "$dir/system/packGeneratorDict" nGrains 200
    setDictionaryValue "$dir/system/packGeneratorDict" boxShape "(1 1 2)"
    setDictionaryValue "$dir/system/packGeneratorDict" stressTolerance 0.2
    setDictionaryValue "$dir/system/baseGlueDict" kineticEnergyThreshold 1e-3
    setDictionaryValue "$dir/system/baseGlueDict" minSettlingTime 1e-3
    (cd "$dir" && "$project/bin/packGenerator" > log.packGenerator 2>&1 && "$project/bin/baseGlue" > log.baseGlue 2>&1) \
        || { echo "FAIL - the sample could not be prepared"; tail -n 20 "$dir"/log.*; exit 1; }
}
