#!/usr/bin/env bash
# etc/diagnostics/bridgeVariants on a small settled sample (issue 8): bad variants are refused
# before anything is written, each variant's keywords reach its capillaryProperties and its
# solver, the runs reach the end time, the summary has one row per variant, an existing OUT is
# never overwritten, and -r reports the runs again.
. "$(dirname "${BASH_SOURCE[0]}")/checkFunctions.sh" "$1"  # project, work, check, failures
. "$project/etc/RunFunctions"
tool="$project/etc/diagnostics/bridgeVariants"

# A small sample, as the wetInclinedPlane tutorial's -test prepares it.
smallSample "$work/sample"

out="$work/out"
"$tool" -s "$work/sample" -o "$out" paper bad:viscosity > "$work/bad.log" 2>&1
check "a variant without KEY=VALUE is refused (exit 2)" test $? -eq 2
check "its message names the variant" grep -q "'bad:viscosity'" "$work/bad.log"
check "nothing is written for a refused list" test ! -e "$out"
"$tool" -s "$work/sample" -o "$out" a b a > /dev/null 2>&1
check "a name given twice is refused (exit 2)" test $? -eq 2
"$tool" -s "$work/nowhere" -o "$out" a > /dev/null 2>&1
check "a sample without 0/ is refused (exit 1)" test $? -eq 1

"$tool" -s "$work/sample" -o "$out" -t 0.0006 -j 2 paper dry:model=none slow:viscosity=0,roughness=2e-5 > "$work/run.log" 2>&1
check "three variants run (exit 0)" test $? -eq 0
check "the summary has one row per variant" test "$(grep -vc '^#' "$out/summary.txt")" -eq 3
for v in paper dry slow; do
    end=$(awk '!/^#/ {t = $1} END {print t}' "$out/$v/postProcessing/energy/energy.dat")
    check "$v ran to 0.0006 s (energy.dat ends at $end)" awk -v t="$end" 'BEGIN {exit !(t > 0.00059 && t < 0.00061)}'
done
check "dry ran without bridges" grep -q "model none" "$out/dry/log.wetFlowSolver"
check "slow got viscosity 0" grep -qE "^viscosity 0;" "$out/slow/constant/capillaryProperties"
check "slow got roughness 2e-5" grep -qE "^roughness 2e-5;" "$out/slow/constant/capillaryProperties"
check "its solver read them" grep -q "viscous force off" "$out/slow/log.wetFlowSolver"
check "paper kept the sample's bridges" cmp -s "$out/paper/constant/capillaryProperties" "$work/sample/constant/capillaryProperties"
check "the plot's script is written" test -s "$out/keVsTime.gp"
if command -v gnuplot > /dev/null; then check "the plot is drawn" test -s "$out/keVsTime.png"; fi

cp "$out/summary.txt" "$work/summary.before"
"$tool" -s "$work/sample" -o "$out" paper > /dev/null 2>&1
check "an existing OUT is refused (exit 1)" test $? -eq 1
check "and left as it was" cmp -s "$out/summary.txt" "$work/summary.before"
"$tool" -r -o "$out" paper dry slow > "$work/report.log" 2>&1
check "-r reports the runs again (exit 0)" test $? -eq 0
check "-r gives the same summary" cmp -s "$out/summary.txt" "$work/summary.before"
"$tool" -r -o "$out" paper missing > /dev/null 2>&1
check "-r refuses a variant that was not run (exit 1)" test $? -eq 1

[ "$failures" -eq 0 ] || { echo "$failures check(s) failed"; exit 1; }
