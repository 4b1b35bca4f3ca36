#!/usr/bin/env bash
# etc/benchmark/flowConvergence on a small flowing case (issue 6): bad options are refused
# before anything is written, an existing OUT is never overwritten, each factor's run goes on
# from the case's latest time folder for the same physical time at its own dt, the table has a
# row per factor whose means lie within the runs' series (KE* as energy.dat's mean over the span),
# and the decision compares the coarsest run with the finest for each observable.
. "$(dirname "${BASH_SOURCE[0]}")/checkFunctions.sh" "$1"  # project, work, check, failures
. "$project/etc/RunFunctions"
tool="$project/etc/benchmark/flowConvergence"
export PATH="$project/bin:$PATH"

# A small flowing case, as the wetInclinedPlane tutorial's -test prepares it, run for 0.0012 s at 25 degrees.
smallSample "$work/sample"
copySample "$work/sample" "$work/flow" 25
setDictionaryValue "$work/flow/system/controlDict" endTime 0.0012
setDictionaryValue "$work/flow/system/controlDict" writeInterval 0.0012
(cd "$work/flow" && wetFlowSolver > log.wetFlowSolver 2>&1) || { echo "FAIL - the flow did not run"; tail -n 20 "$work/flow/log.wetFlowSolver"; exit 1; }

out="$work/out"
"$tool" -o "$out" > "$work/none.log" 2>&1
check "no -c is refused (exit 2)" test $? -eq 2
"$tool" -c "$work/nowhere" -o "$out" > "$work/nowhere.log" 2>&1
check "a case without system/controlDict is refused (exit 1)" test $? -eq 1
check "its message names the file" grep -q "nowhere/system/controlDict" "$work/nowhere.log"
"$tool" -c "$work/flow" -o "$out" -f "1 half" > "$work/bad.log" 2>&1
check "a factor that is not a whole number is refused (exit 1)" test $? -eq 1
check "its message names it" grep -q "'half'" "$work/bad.log"
"$tool" -c "$work/flow" -o "$out" -B 1 > /dev/null 2>&1
check "one block is refused (exit 1)" test $? -eq 1
check "nothing is written for refused options" test ! -e "$out"
mkdir "$out" && touch "$out/mine"
"$tool" -c "$work/flow" -o "$out" > /dev/null 2>&1
check "an existing OUT is refused (exit 1)" test $? -eq 1
check "and left as it was" test "$(ls "$out")" = mine
rm -rf "$out"

"$tool" -c "$work/flow" -o "$out" -t 0.0006 -f "1 2" -w 4 -B 3 > "$work/run.log" 2>&1
check "two factors run (exit 0)" test $? -eq 0 || cat "$work/run.log"
check "the table has a row per factor" test "$(grep -vc '^#' "$out/flowConvergence.dat")" -eq 2
cp "$out/flowConvergence.dat" "$work/table.before"
"$tool" -c "$work/flow" -o "$out" -a -f "1 2" -w 4 -B 3 > /dev/null 2>&1
check "-a analyses the runs again: the same table" cmp -s "$out/flowConvergence.dat" "$work/table.before"
"$tool" -c "$work/flow" -o "$out" -a -f "1 2" -r 2 > "$work/missing.log" 2>&1
check "-a refuses realizations that were not run (exit 1)" test $? -eq 1
check "its message names the run" grep -q "dt0_1_r2" "$work/missing.log"
for f in 1 2; do
    d="$out/dt0_$f"
    dt=$(foamDictionaryValue "$d/system/controlDict" deltaT)
    check "dt0/$f runs at dt0/$f ($dt s)" awk -v a="$dt" -v f="$f" 'BEGIN {exit !(a * f > 1.1999e-7 && a * f < 1.2001e-7)}'
    end=$(awk '!/^#/ {t = $1} END {print t}' "$d/postProcessing/energy/energy.dat")
    check "dt0/$f ran from 0.0012 to 0.0018 s (energy.dat ends at $end)" awk -v t="$end" 'BEGIN {exit !(t > 0.00179 && t < 0.00181)}'
    check "dt0/$f wrote 4 time folders after the start" test "$(cd "$d" && ls -d 0.001[3-8]* | wc -l)" -eq 4
    # KE*: the table's mean of the block means against the plain mean of energy.dat over the span.
    read -r tableMean tableErr < <(awk -v f="$f" '!/^#/ && $1 == f {print $8, $9}' "$out/flowConvergence.dat")
    plain=$(awk '!/^#/ && $1 > 0.0012 + 1e-12 && $1 <= 0.0018 + 1e-12 {s += $3; n++} END {printf "%.9g", s / n}' "$d/postProcessing/energy/energy.dat")
    check "dt0/$f: KE* $tableMean +- $tableErr is energy.dat's mean $plain to its error" \
        awk -v m="$tableMean" -v e="$tableErr" -v p="$plain" 'BEGIN {d = m - p; exit !(e > 0 && (d < 0 ? -d : d) <= e)}'
    vs=$(awk -v f="$f" '!/^#/ && $1 == f {print $4}' "$out/flowConvergence.dat")
    range=$(awk 'NR > 1 && !/^#/ && $1 > 0.0012 + 1e-12 {if (lo == "" || $8 < lo) lo = $8; if (hi == "" || $8 > hi) hi = $8} END {print lo, hi}' \
        "$d/postProcessing/layerProfile/timeSeries/boundary.dat")
    check "dt0/$f: v_s $vs within its frames' range ($range)" awk -v v="$vs" -v r="$range" 'BEGIN {split(r, x, " "); exit !(v >= x[1] && v <= x[2])}'
done
check "the decision has a line per observable" test "$(grep -cE 'converged' "$out/decision.txt")" -eq 5
check "it compares dt0/1 with dt0/2" grep -q "dt0/1 against dt0/2" "$out/decision.txt"
if command -v gnuplot > /dev/null; then check "the plot is drawn" test -s "$out/flowConvergence.png"; fi
"$tool" -c "$work/flow" -o "$out" > /dev/null 2>&1
check "a second call with the same OUT is refused" test $? -eq 1

# Two realizations per factor: the second with `-perturb 2`, the errors no smaller than one run's.
out2="$work/out2"
"$tool" -c "$work/flow" -o "$out2" -t 0.0006 -f "1 2" -r 2 -w 4 -B 3 > "$work/run2.log" 2>&1
check "two realizations of two factors run (exit 0)" test $? -eq 0 || cat "$work/run2.log"
check "the second realization starts perturbed (-perturb 2)" grep -q "^Realization 2: the start velocities perturbed" "$out2/dt0_2_r2/log.wetFlowSolver"
check "the first does not" bash -c "! grep -q '^Realization' '$out2/dt0_2/log.wetFlowSolver'"
for r in dt0_2 dt0_2_r2; do check "$r runs on one thread" grep -qE "^threads 1;" "$out2/$r/system/controlDict"; done
check "the first realizations are the single runs' (same bits)" \
    cmp -s "$out/dt0_2/postProcessing/energy/energy.dat" "$out2/dt0_2/postProcessing/energy/energy.dat"
check "the realizations differ in their last bits" \
    bash -c "! cmp -s '$out2/dt0_2/0.0018/particles.vtp' '$out2/dt0_2_r2/0.0018/particles.vtp'"
# The table's errors have 3 significant digits: the comparison allows their rounding (two equal
# block errors give exactly one's over sqrt(2), which rounds either way: 0.00149 against
# 0.00211 / sqrt(2) = 0.001492 in the portable build).
for c in 5 9; do
    one=$(awk -v c="$c" '!/^#/ && $1 == 2 {print $c}' "$out/flowConvergence.dat")
    two=$(awk -v c="$c" '!/^#/ && $1 == 2 {print $c}' "$out2/flowConvergence.dat")
    check "column $c: the error over two realizations ($two) is at least the block error of one over sqrt(2) ($one)" \
        awk -v a="$one" -v b="$two" 'BEGIN {exit !(b >= a / sqrt(2) * 0.99)}'
done

[ "$failures" -eq 0 ] || { echo "$failures check(s) failed"; exit 1; }
echo "all checks passed"
