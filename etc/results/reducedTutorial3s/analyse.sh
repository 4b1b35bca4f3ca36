#!/usr/bin/env bash
# The analysis half of tutorials/wetInclinedPlane/Allrun's runAngle, on the runs extended to 3.0 s.
cd /tmp/red30 || exit 1
export DEM_PROJECT_DIR=/work/main
. /work/main/etc/RunFunctions
analyse() {
    cd "$1" || return 1
    rm -rf postProcessing/layerProfile postProcessing/forcePdf postProcessing/steadyState log.layerProfile.* log.forcePdf* log.steadyState
    for k in "criterion trend" "trendWindows 6" "trendTolerance 0.1" "trendSignificance 2"; do
        setDictionaryValue system/steadyStateDict ${k% *} ${k#* }
    done
    runApplication -suffix timeSeries layerProfile -timeSeries -plot || return 1
    runApplication steadyState -plot || return 1
    local from
    from=$(foamDictionaryValue postProcessing/steadyState/report averageFrom)
    runApplication -suffix average layerProfile -time "$from:" -average -plot || return 1
    runApplication -suffix average forcePdf -time "$from:" -average -plot || return 1
    runApplication forcePdf -time "$from:" || return 1
}
pids=""
for a in alpha23 alpha25 alpha27; do (export OMP_NUM_THREADS=1; analyse $a) & pids="$pids $!"; done
for p in $pids; do wait $p || echo "failed: $p"; done
rm -rf comparison log.compareWithPaper
runApplication /work/main/tutorials/wetInclinedPlane/compareWithPaper -o comparison alpha23 alpha25 alpha27 && cat comparison/paperComparison.txt
