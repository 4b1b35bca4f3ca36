#!/usr/bin/env bash
# etc/plot/renderFrame (issue 27): the pictures of a time folder (velocity.png, compressive.png,
# tensile.png under postProcessing/render/<time>/), and runRender's soft failure where rendering
# is impossible: "rendering skipped: <reason>", exit status 0, the Allrun goes on.
. "$(dirname "${BASH_SOURCE[0]}")/checkFunctions.sh" "$1"  # project, work, check, failures
. "$project/etc/RunFunctions"
render="$project/etc/plot/renderFrame"

smallSample "$work/case"
isPng() { [ -s "$1" ] && [ "$(head -c 4 "$1" | tail -c 3)" = PNG ] && [ "$(stat -c %s "$1")" -gt 10000 ]; }

"$render" -case "$work/case" -size 400x300 > "$work/out" 2> "$work/err"; status=$?
if [ $status -eq 2 ] && ! "$project/etc/installDependencies" -check > /dev/null; then
    echo "note - rendering skipped here, the dependencies are not all installed: $(cat "$work/err")"
else
    check "renderFrame draws the latest time folder (exit 0)" test $status -eq 0
    for picture in velocity compressive tensile; do
        check "postProcessing/render/0/$picture.png is a picture" isPng "$work/case/postProcessing/render/0/$picture.png"
    done
    check "it says what it wrote" grep -q 'velocity.png, compressive.png, tensile.png' "$work/out"
fi

# No display and no xvfb-run: PATH holds only the tools the script needs, and no python3 (the
# absolute /usr/bin/python3 stays: it is the display that is missing).
mkdir -p "$work/tools"
for tool in bash sh dirname sort tail head grep sed mktemp rm cut cat; do
    ln -sf "$(command -v "$tool")" "$work/tools/$tool"
done
rm -rf "$work/case/postProcessing/render"
env -u DISPLAY PATH="$work/tools" "$render" -case "$work/case" > "$work/out" 2> "$work/err"; status=$?
check "without a display and xvfb-run renderFrame exits 2" test $status -eq 2
check "and says 'rendering skipped: <reason>'" grep -q '^rendering skipped: ' "$work/err"
check "and writes no picture" test ! -e "$work/case/postProcessing/render"
(cd "$work/case" && env -u DISPLAY PATH="$work/tools" bash -c ". '$project/etc/RunFunctions'; runRender -latestTime") \
    > "$work/out" 2>&1; status=$?
check "runRender goes on there (exit 0)" test $status -eq 0
check "runRender says why" grep -q '^rendering skipped: ' "$work/out"

mkdir -p "$work/empty"
"$render" -case "$work/empty" > /dev/null 2>&1; status=$?
check "a case without a time folder is bad input (exit 1)" test $status -eq 1
"$render" -case "$work/case" -bogus > /dev/null 2>&1; status=$?
check "an unknown option is bad input (exit 1)" test $status -eq 1

exit $((failures > 0))
