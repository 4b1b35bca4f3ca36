#!/usr/bin/env bash
# Run tutorials/<name>/Allrun -test [OPTIONS] in a fresh copy and check what it leaves: every log
# without an error, the time folders listed in particles.pvd, Allrun -analyse where it has one (the
# same comparison table again), the Allclean that empties the case again.
#   runTutorial.sh PROJECT NAME [Allrun options, e.g. -parallel 2]
set -u
project="$1"
name="$2"
shift 2
options=("$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export DEM_PROJECT_DIR="$project"
cp -r "$project/tutorials/$name" "$work/$name"
cd "$work/$name" || exit 1
if ! ./Allrun -test "${options[@]}"; then
    echo "FAIL: tutorials/$name/Allrun -test ${options[*]} failed"; find . -name 'log.*' -type f -exec tail -n 20 {} + 2>/dev/null; exit 1
fi
status=0
# A tutorial may hold several cases (wetInclinedPlane: sample/, alpha23/ ...): every log and every
# particles.pvd below it counts, each .pvd's time folders beside it.
logs=$(find . -name 'log.*' -type f | sort)
[ -n "$logs" ] || { echo "FAIL: no log written"; status=1; }
for log in $logs; do
    if grep -qE ': (error|fatal):' "$log"; then echo "FAIL: $log reports an error"; status=1; fi
done
pvds=$(find . -name particles.pvd -type f | sort)
[ -n "$pvds" ] || { echo "FAIL: no particles.pvd"; status=1; }
for pvd in $pvds; do
    dir=$(dirname "$pvd")
    for folder in $(grep -oE 'file="[^"]+/particles.vtp"' "$pvd" | sed -E 's/file="([^/]+)\/particles.vtp"/\1/'); do
        [ -s "$dir/$folder/particles.vtp" ] || { echo "FAIL: $pvd lists $folder, which has no particles.vtp"; status=1; }
    done
done
# A tutorial whose Allrun takes -analyse redoes its analysis on the runs it left: the same table
# (not after -sensitivity, which runs a study instead of the angles).
if grep -q '^#   ./Allrun -analyse' Allrun && [[ " ${options[*]} " != *" -sensitivity "* ]]; then
    table=$(find . -path '*comparison/paperComparison.dat' | head -n 1)
    [ -n "$table" ] && cp "$table" "$work/table.before"
    if ! ./Allrun -analyse > "$work/analyse.log" 2>&1; then
        echo "FAIL: tutorials/$name/Allrun -analyse failed"; tail -n 20 "$work/analyse.log"; status=1
    elif [ -z "$table" ] || ! cmp -s "$table" "$work/table.before"; then
        echo "FAIL: tutorials/$name/Allrun -analyse did not give the same $table again"; status=1
    fi
    if ./Allrun -analyse -test > /dev/null 2>&1; then echo "FAIL: Allrun -analyse -test was accepted"; status=1; fi
fi
./Allclean
[ -z "$(find . -name particles.pvd -o -name postProcessing)" ] || { echo "FAIL: Allclean left output behind"; status=1; }
[ $status -eq 0 ] && echo "ok - tutorials/$name/Allrun -test ${options[*]}"
exit $status
