#!/usr/bin/env bash
# The episode player in a real browser (issue #13): headless Chromium opens pages that `hanav run
# --out` and `hanav view` wrote, plays them, and the page's own state (window.hanavPlayer, mirrored
# in <pre id="hanav-state">) and a screenshot are checked by tests/browser/page_check.py.
#   player_browser_test.sh HANAV_BINARY SOURCE_DIR
# Chromium is kept off the network: every host name resolves to nothing, background services off.
set -euo pipefail
hanav=$1
src=$2
check="python3 $src/tests/browser/page_check.py"
command -v chromium > /dev/null || { echo "chromium is not installed: run tools/deps.sh (the test command installs it)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
W=1400
H=1100
chrome() {
  chromium --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir="$work/profile" \
    --disable-background-networking --disable-component-update --disable-sync --disable-default-apps \
    --no-pings --disable-domain-reliability --host-resolver-rules="MAP * ~NOTFOUND" \
    --window-size=$W,$H "$@" 2> /dev/null
}
step() { echo "--- $*"; }

step "a run folder has its player page"
"$hanav" run "$src/configs/scenarios/narrow_corridor_insisting.yaml" --pipeline "$src/configs/pipelines/cohan.yaml" \
  --out "$work/run" > /dev/null 2> "$work/run.log"
test -s "$work/run/player.html"

step "it plays to the last frame without a script error"
chrome --virtual-time-budget=120000 --dump-dom "file://$work/run/player.html#play=16" > "$work/played.html"
$check state "$work/played.html" "s['ready']" "s['errors'] == []" "s['notes'] == []" "s['frames'] > 500" \
  "s['ended']" "s['frame'] == s['frames'] - 1" "not s['playing']" "s['drawn'] > 30" "s['t'] > 40"

step "a frame in the back-off shows the robot, the human and the plans"
chrome --virtual-time-budget=5000 --dump-dom "file://$work/run/player.html#t=14" > "$work/t14.html"
$check state "$work/t14.html" "abs(s['t'] - 14) < 0.06" "s['humans_shown'] == 1" "s['bands_drawn'] >= 1" "s['errors'] == []"
robot_box=$($check box "$work/t14.html" robot_px 4)
human_box=$($check box "$work/t14.html" human_px 4)
chrome --virtual-time-budget=5000 --screenshot="$work/t14.png" "file://$work/run/player.html#t=14" > /dev/null
# The robot's outline (#3949ab) around the robot's pose, the human's (#e65100) around his: drawn
# where the state says they are (the legend and the start square are elsewhere).
$check png "$work/t14.png" $W $H "$robot_box" 57,73,171:40
$check png "$work/t14.png" $W $H "$human_box" 230,81,0:25

step "figures export as PNG and PDF at their own size (tools/export_figure)"
"$hanav" run "$src/configs/scenarios/narrow_corridor_insisting.yaml" --pipeline "$src/configs/pipelines/cohan.yaml" \
  --out "$work/run" --snapshots 8,14,20 > /dev/null 2>> "$work/run.log"
grep -q '>14.0 s</text>' "$work/run/snapshots.svg"
"$src/tools/export_figure" "$work/run/timeseries.svg" png "$work/ts.png" 2 > /dev/null
read -r tw th < <(sed -n 's/.*<svg[^>]* width="\([0-9]*\)" height="\([0-9]*\)".*/\1 \2/p' "$work/run/timeseries.svg" | head -1)
# The forward-speed curve in its DualBand green (#2ca02c) is in the picture, below the legend row.
$check png "$work/ts.png" $((2 * tw)) $((2 * th)) "0,120,$((2 * tw)),$((2 * th))" 44,160,44:200
"$src/tools/export_figure" "$work/run/snapshots.svg" pdf "$work/snap.pdf" > /dev/null
head -c 5 "$work/snap.pdf" | grep -q '%PDF-'
read -r sw sh < <(sed -n 's/.*<svg[^>]* width="\([0-9]*\)" height="\([0-9]*\)".*/\1 \2/p' "$work/run/snapshots.svg" | head -1)
python3 - "$work/snap.pdf" "$sw" "$sh" <<'PY'
import re, sys
box = [float(v) for v in re.search(rb"MediaBox\s*\[([^\]]*)\]", open(sys.argv[1], "rb").read()).group(1).split()]
want = (float(sys.argv[2]) * 0.75, float(sys.argv[3]) * 0.75)
if abs(box[2] - want[0]) > 1.5 or abs(box[3] - want[1]) > 1.5:
    sys.exit(f"PDF page {box[2:]} pt, expected {want} (the figure's size)")
PY

step "hanav view writes the page elsewhere; a folder that is not a run is refused"
"$hanav" view "$work/run" --out "$work/elsewhere.html" > /dev/null
cmp -s "$work/elsewhere.html" "$work/run/player.html"
mkdir "$work/not_a_run"
if "$hanav" view "$work/not_a_run" 2> "$work/err.txt"; then echo "hanav view accepted an empty folder" >&2; exit 1; fi
grep -q "not a run folder" "$work/err.txt"

step "a truncated steps.csv is named and the rest still plays"
cp -r "$work/run" "$work/truncated"
head -c 40000 "$work/run/steps.csv" > "$work/truncated/steps.csv"
rm "$work/truncated/humans.csv" "$work/truncated/plans.csv"
"$hanav" view "$work/truncated" > /dev/null
chrome --virtual-time-budget=120000 --dump-dom "file://$work/truncated/player.html#play=16" > "$work/truncated.html"
$check state "$work/truncated.html" "s['errors'] == []" "s['ended']" "0 < s['frames'] < 910" \
  "any('steps.csv' in n and 'truncated' in n for n in s['notes'])" \
  "any('humans.csv is missing' in n for n in s['notes'])" "any('plans.csv is missing' in n for n in s['notes'])"

step "a run that ended at t = 0 (one step, or none) still opens"
for rows in 1 0; do
  cp -r "$work/run" "$work/t0_$rows"
  head -n $((rows + 1)) "$work/run/steps.csv" > "$work/t0_$rows/steps.csv"
  "$hanav" view "$work/t0_$rows" > /dev/null 2>&1
  chrome --virtual-time-budget=5000 --dump-dom "file://$work/t0_$rows/player.html#play" > "$work/t0_$rows.html"
  $check state "$work/t0_$rows.html" "s['ready']" "s['errors'] == []" "s['frames'] == $rows" "s['ended']" "not s['playing']"
done

step "a crowd of 200 humans plays"
"$hanav" run "$src/configs/scenarios/crowd_hall.yaml" --set crowd.count=200 --set 'world.geometry.bounds=[[0,0],[40,24]]' \
  --set 'crowd.region=[[1,1],[39,23]]' --set run.timeout=8 --out "$work/crowd" > /dev/null 2> "$work/crowd.log" || true
test -s "$work/crowd/player.html"
chrome --virtual-time-budget=120000 --dump-dom "file://$work/crowd/player.html#play=4" > "$work/crowd.html"
$check state "$work/crowd.html" "s['errors'] == []" "s['ended']" "s['humans_shown'] >= 150"
echo "player_browser_test: all checks passed"
