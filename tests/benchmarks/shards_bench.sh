#!/usr/bin/env bash
# Issue #14's targets, measured (docs/scaling.md "Measured"): 1,000 runs of open_space with
# teb_baseline, unsharded and as 4 shards one after another, then merged twice: into a new folder
# (hard links) and in place (the shards in one shared folder). Prints the wall times and whether
# the merged summaries equal the unsharded one in every simulated number.
#   tests/benchmarks/shards_bench.sh [HANAV_BINARY] [WORK_DIR]      (about 3 minutes on 2 cores, 1 GB of disk)
set -euo pipefail
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
hanav=${1:-$src/build/framework/hanav}
[[ "$hanav" == */* ]] && hanav=$(realpath "$hanav")  # a path is made absolute (the script changes directory); a bare name is found on PATH
work=${2:-$(mktemp -d)}
mkdir -p "$work"
cd "$work"
rm -rf full s1 s2 s3 s4 merged shared
args=("$src/configs/scenarios/open_space.yaml" --pipeline "$src/configs/pipelines/teb_baseline.yaml" --repetitions 1000)
t() {
  local label=$1 t0=$EPOCHREALTIME
  shift
  "$@" > /dev/null 2>&1
  awk -v a="$t0" -v b="$EPOCHREALTIME" -v l="$label" 'BEGIN { printf "| %s | %.2f s |\n", l, b - a }'
}
echo "| step | wall |"
echo "|---|---:|"
t "unsharded, 1000 runs" "$hanav" eval "${args[@]}" --out full
for k in 1 2 3 4; do t "shard $k/4" "$hanav" eval "${args[@]}" --shard $k/4 --out s$k; done
t "merge of 4 shards into a new folder (hard links)" "$hanav" eval --merge s1 s2 s3 s4 --out merged
mkdir shared
for k in 1 2 3 4; do cp -al s$k/. shared/; done
t "merge in place (one shared folder)" "$hanav" eval --merge shared --out shared
python3 - <<'PY'
import json
def simulated(p):
    return [{k: v for k, v in r.items() if not k.startswith("cycle_ms")} for r in json.load(open(p))]
full = simulated("full/summary.json")
print("merged summaries equal the unsharded one (simulated metrics):",
      simulated("merged/summary.json") == full and simulated("shared/summary.json") == full)
PY
