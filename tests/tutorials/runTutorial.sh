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
    echo "FAIL: tutorials/$name/Allrun -test failed"; tail -n 20 log.* 2>/dev/null; exit 1
fi
status=0
for log in log.*; do
    [ -f "$log" ] || { echo "FAIL: no log written"; status=1; continue; }
    if grep -qE ': (error|fatal):' "$log"; then echo "FAIL: $log reports an error"; status=1; fi
done
if [ -f particles.pvd ]; then
    for folder in $(grep -oE 'file="[^"]+/particles.vtp"' particles.pvd | sed -E 's/file="([^/]+)\/particles.vtp"/\1/'); do
        [ -s "$folder/particles.vtp" ] || { echo "FAIL: particles.pvd lists $folder, which has no particles.vtp"; status=1; }
    done
else
    echo "FAIL: no particles.pvd"; status=1
fi
./Allclean
[ ! -e particles.pvd ] && [ ! -d postProcessing ] || { echo "FAIL: Allclean left output behind"; status=1; }
[ $status -eq 0 ] && echo "ok - tutorials/$name/Allrun -test"
exit $status
