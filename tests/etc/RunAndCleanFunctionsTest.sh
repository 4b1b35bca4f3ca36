#!/usr/bin/env bash
# etc/RunFunctions and etc/CleanFunctions behave as in OpenFOAM (issue 2, item 6):
# runApplication writes log.<app>, refuses a second run unless asked, returns the exit status;
# cleanCase removes every time folder but 0, the logs, postProcessing/ and the .pvd files.
. "$(dirname "${BASH_SOURCE[0]}")/checkFunctions.sh" "$1"  # project, work, check, failures

mkdir -p "$work/bin" "$work/case"
cat > "$work/bin/fakeApp" <<'APP'
#!/usr/bin/env bash
echo "fakeApp ran with: $*"
exit "${FAKE_STATUS:-0}"
APP
chmod +x "$work/bin/fakeApp"
cd "$work/case" || exit 1
. "$project/etc/RunFunctions"
PATH="$work/bin:$PATH"

check "bin/ of the project is on PATH" bash -c "case \":\$PATH:\" in *\":$project/bin:\"*) exit 0;; *) exit 1;; esac"
runApplication fakeApp -x 1 >/dev/null
check "runApplication returns the exit status 0" test $? -eq 0
check "runApplication writes log.fakeApp" grep -q 'fakeApp ran with: -x 1' log.fakeApp
out=$(runApplication fakeApp 2>&1); status=$?
check "a second run is refused" test $status -ne 0
check "the refusal says why" bash -c "echo \"$out\" | grep -q 'already run'"
check "the log is kept" grep -q 'with: -x 1' log.fakeApp
runApplication -overwrite fakeApp -y >/dev/null
check "-overwrite runs again and replaces the log" grep -q 'with: -y' log.fakeApp
runApplication -append fakeApp -z >/dev/null
check "-append adds to the log" bash -c "grep -q 'with: -y' log.fakeApp && grep -q 'with: -z' log.fakeApp"
FAKE_STATUS=7 runApplication -suffix failing fakeApp >/dev/null 2>&1; status=$?
check "runApplication returns a failing status (7)" test $status -eq 7
check "-suffix names the log log.fakeApp.failing" test -f log.fakeApp.failing
runApplication noSuchApplication >/dev/null 2>&1; status=$?
check "a missing application fails" test $status -ne 0
check "isTest sees -test" isTest a -test b
check "isTest without -test is false" bash -c ". '$project/etc/RunFunctions'; ! isTest a b"

cat > controlDict <<'DICT'
/* a header comment */
application     wetFlowSolver;   // the solver
endTime 0.5;
DICT
check "foamDictionaryValue reads a value past comments" test "$(foamDictionaryValue controlDict application)" = wetFlowSolver

setDictionaryValue controlDict endTime 0.01
check "setDictionaryValue replaces a value" test "$(foamDictionaryValue controlDict endTime)" = 0.01
setDictionaryValue controlDict deltaT 1e-7
check "setDictionaryValue adds a missing entry" test "$(foamDictionaryValue controlDict deltaT)" = 1e-7
check "setDictionaryValue keeps the other entries" test "$(foamDictionaryValue controlDict application)" = wetFlowSolver

# cleanCase
. "$project/etc/CleanFunctions"
mkdir -p 0 0.01 0.5 1e-05 10 constant system postProcessing/energy .0.02.tmp.123 notATime
touch 0/particles.vtp 0.01/particles.vtp particles.pvd contacts.pvd log.wetFlowSolver constant/gravity system/controlDict
cleanCase
check "cleanCase keeps 0" test -f 0/particles.vtp
check "cleanCase removes the other time folders" bash -c '! ls -d 0.01 0.5 1e-05 10 2>/dev/null | grep -q .'
check "cleanCase removes the logs" bash -c '! ls log.* 2>/dev/null | grep -q .'
check "cleanCase removes postProcessing/" test ! -e postProcessing
check "cleanCase removes the .pvd files" bash -c 'test ! -e particles.pvd && test ! -e contacts.pvd'
check "cleanCase removes leftovers of interrupted writes" test ! -e .0.02.tmp.123
check "cleanCase keeps constant/, system/ and other folders" bash -c 'test -f constant/gravity && test -f system/controlDict && test -d notATime'

# copySample: a flow case from a settled sample, its own gravity written only when an angle is given.
mkdir -p "$work/sample/0" "$work/sample/system" "$work/sample/constant" "$work/tilted/system" "$work/tilted/constant"
echo grains > "$work/sample/0/particles.vtp"
echo control > "$work/sample/system/controlDict"
for f in granularProperties capillaryProperties domain gravity; do echo "sample $f" > "$work/sample/constant/$f"; done
echo stale > "$work/tilted/system/stale"
echo "own gravity" > "$work/tilted/constant/gravity"
copySample "$work/sample" "$work/tilted"
check "copySample copies 0/ and system/" bash -c "cmp -s '$work/sample/0/particles.vtp' '$work/tilted/0/particles.vtp' && cmp -s '$work/sample/system/controlDict' '$work/tilted/system/controlDict'"
check "copySample replaces the case's system/" test ! -e "$work/tilted/system/stale"
check "copySample copies the material and the domain" bash -c "for f in granularProperties capillaryProperties domain; do cmp -s '$work/sample/constant/'\$f '$work/tilted/constant/'\$f || exit 1; done"
check "copySample without an angle keeps the case's gravity" grep -qx "own gravity" "$work/tilted/constant/gravity"
copySample "$work/sample" "$work/new" 27
check "copySample ANGLE writes gravity at ANGLE" test "$(foamDictionaryValue "$work/new/constant/gravity" inclination)" = 27
copySample "$work/nowhere" "$work/x" 2>/dev/null
check "copySample fails on a sample without 0/" test $? -ne 0

echo "$failures failure(s)"
exit $((failures > 0))
