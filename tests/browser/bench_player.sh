#!/usr/bin/env bash
# Issue #13's player targets, measured (a benchmark, not a test): a 60 s episode's player page
# (crowd_hall, 30 humans, cohan: human bands every cycle) opened in headless Chromium.
#   tests/browser/bench_player.sh [HANAV_BINARY] [REPEATS]
# Load: performance.now() when the first frame is drawn (from navigation start: reading and parsing
# the page, decoding the run's columns, the first draw). Frame rate: the page's #bench mode draws
# every frame once and times each draw; the player's clock asks for 30 frames per second, so a
# mean draw time under 33 ms keeps up. Prints a Markdown table.
set -euo pipefail
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
hanav=${1:-$src/build/framework/hanav}
repeats=${2:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$hanav" run "$src/configs/scenarios/crowd_hall.yaml" --pipeline "$src/configs/pipelines/cohan.yaml" --set crowd.count=30 \
  --set run.timeout=60 --out "$work/run" > /dev/null 2>&1 || true
test -s "$work/run/player.html"
echo "| run | page | load (ms) | of which before the script | decode | first draw | draw mean (ms) | p95 | max | frames/s bound |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for i in $(seq "$repeats"); do
  chromium --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir="$work/profile" \
    --disable-background-networking --disable-component-update --host-resolver-rules="MAP * ~NOTFOUND" \
    --window-size=1400,1100 --dump-dom "file://$work/run/player.html#bench" 2> /dev/null > "$work/dom.html"
  python3 - "$work/dom.html" "$i" "$(stat -c %s "$work/run/player.html")" <<'PY'
import html, json, re, sys
s = json.loads(html.unescape(re.search(r'<pre id="hanav-state">([^<]*)</pre>', open(sys.argv[1]).read()).group(1)))
p, b = s["load_parts_ms"], s["bench"]
print(f"| {sys.argv[2]} | {int(sys.argv[3]) / 1e6:.2f} MB, {s['frames']} frames | {s['load_ms']:.0f} | {p['html']:.0f} | "
      f"{p['parse'] + p['prepare']:.0f} | {p['first_draw']:.0f} | {b['mean_ms']:.2f} | {b['p95_ms']:.1f} | {b['max_ms']:.0f} | "
      f"{b['fps_bound']:.0f} |")
PY
done
