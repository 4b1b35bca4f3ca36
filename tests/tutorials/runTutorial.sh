#!/usr/bin/env bash
# Run tutorials/<name>/Allrun -test in a fresh copy and check what it leaves: every log without an
# error, the time folders listed in particles.pvd, the Allclean that empties the case again.
set -u
project="$1"
name="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export DEM_PROJECT_DIR="$project"
cp -r "$project/tutorials/$name" "$work/$name"
cd "$work/$name" || exit 1
if ! ./Allrun -test; then
    echo "FAIL: tutorials/$name/Allrun -test failed"; find . -name 'log.*' -type f -exec tail -n 20 {} + 2>/dev/null; exit 1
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
./Allclean
[ -z "$(find . -name particles.pvd -o -name postProcessing)" ] || { echo "FAIL: Allclean left output behind"; status=1; }
[ $status -eq 0 ] && echo "ok - tutorials/$name/Allrun -test"
exit $status
