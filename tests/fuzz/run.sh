#!/usr/bin/env bash
# Builds the fuzz targets (clang 14, build-fuzz/) and runs each for SECONDS (default 10) on its
# corpus, seeded from configs/. Any crash, leak, timeout or out-of-memory fails (exit non-zero) and
# leaves the input in build-fuzz/findings/. Leaks are libFuzzer's per-input check (an input that
# leaves memory behind); the check at exit is off, since the plugin libraries loaded before fuzzing
# (LLVMFuzzerInitialize) keep what their static constructors allocated. Usage: tests/fuzz/run.sh [SECONDS] [TARGET...]
# The pipeline, scenario and --set targets validate against the main build's plugins (build/plugins):
# run tools/test (or a build) first.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
SECONDS_EACH="${1:-10}"
shift || true
TARGETS=("$@")
[[ ${#TARGETS[@]} -gt 0 ]] || TARGETS=(fuzz_pipeline fuzz_scenario fuzz_map fuzz_replay fuzz_set fuzz_plugin_file)
BUILD="${HANAV_FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
source "$ROOT/tools/deps.sh"
hanav_install_deps "${HANAV_FUZZ_PACKAGES[@]}"
if [[ ! -f "$BUILD/CMakeCache.txt" ]]; then
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DHANAV_FUZZ=ON -DHANAV_BUILD_TESTS=OFF -DHANAV_FUZZ_PLUGIN_DIR="$ROOT/build/plugins" >&2
fi
cmake --build "$BUILD" -j "$(nproc)" --target hanav_fuzz_targets >&2

# Seed corpora: what the shipped configuration files are (small ones; libFuzzer mutates from there).
# One folder per run of this script (two may run at once, on different targets).
SEEDS="$BUILD/seeds.$$"
trap 'rm -rf "$SEEDS"' EXIT
rm -rf "$SEEDS"
mkdir -p "$SEEDS"/{fuzz_pipeline,fuzz_scenario,fuzz_map,fuzz_replay,fuzz_set,fuzz_plugin_file}
cp "$ROOT"/configs/pipelines/*.yaml "$SEEDS/fuzz_pipeline/"
cp "$ROOT"/configs/scenarios/*.yaml "$SEEDS/fuzz_scenario/"
for f in "$ROOT"/configs/scenarios/data/eth_ucy/*.txt; do head -n 200 "$f" > "$SEEDS/fuzz_replay/$(basename "$f")"; done
printf 'image: map.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n\n---PGM---\nP2\n4 3\n255\n0 255 128 0\n255 255 0 0\n10 20 30 40\n' \
  > "$SEEDS/fuzz_map/ascii"
printf 'image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.2\nmode: scale\n\n---PGM---\nP5\n# c\n2 2\n255\n\x00\xff\x80\x10' \
  > "$SEEDS/fuzz_map/binary"
printf 'nodes.local_planner.params.max_iterations=3\nrate_hz=20\n' > "$SEEDS/fuzz_set/numbers"
printf 'nodes.modes.params.dual_band_distance=2.0\nnodes.local_planner.terms.0.weight=-1\n' > "$SEEDS/fuzz_set/terms"
printf 'nodes.x.kind=sink\nnodes.x.plugin=run_log\n' > "$SEEDS/fuzz_set/new_node"
cp "$BUILD"/tests/fuzz/fuzz_plugin_file "$SEEDS/fuzz_plugin_file/self" 2>/dev/null || true
find "$ROOT/build/test_plugins" -name '*.so' -size -200k -exec cp {} "$SEEDS/fuzz_plugin_file/" \; 2>/dev/null || true

mkdir -p "$BUILD/findings"
status=0
for t in "${TARGETS[@]}"; do
  corpus="$BUILD/corpus/$t"
  mkdir -p "$corpus"
  max_len=8192
  [[ $t == fuzz_plugin_file ]] && max_len=262144
  echo "== $t: $SECONDS_EACH s ==" >&2
  # Scratch files and relative paths of the scenario target resolve from the source tree.
  if ! (cd "$ROOT" && ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 LSAN_OPTIONS=leak_check_at_exit=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
        "$BUILD/tests/fuzz/$t" "$corpus" "$SEEDS/$t" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
        -max_len="$max_len" -artifact_prefix="$BUILD/findings/$t-" -print_final_stats=1 2> "$BUILD/$t.log"); then
    echo "FAILED: $t (see $BUILD/$t.log and $BUILD/findings/)" >&2
    tail -n 40 "$BUILD/$t.log" >&2
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb" "$BUILD/$t.log" | sed "s/^/  $t /" >&2 || true
done
exit $status
