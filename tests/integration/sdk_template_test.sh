#!/usr/bin/env bash
# Integration test of the plugin SDK as a third party sees it:
#
#   1. install hanav from BUILD_DIR into a temporary prefix (cmake --install);
#   2. configure and build plugins/templates/term_template as a separate CMake project against that
#      prefix only (find_package(hanav), hanav_add_plugin);
#   3. run the template's own unit tests (when GoogleTest was found);
#   4. check that the installed `hanav plugins --json` lists term `keep_right` from the template's
#      build folder with its parameter `offset_m`;
#   5. check that `hanav validate` accepts keep_right in a band_planner's `terms:`, and reports a
#      wrong `offset_m` with the file, line and column of the value (and names it for --set).
#
# Usage: sdk_template_test.sh BUILD_DIR SOURCE_DIR
# Exits 0 when every check passes; otherwise prints what failed and exits 1.
set -euo pipefail

fail() {
  echo "sdk_template_test: FAIL: $*" >&2
  exit 1
}
step() { echo "== $*"; }

[[ $# -eq 2 ]] || { echo "usage: $0 BUILD_DIR SOURCE_DIR" >&2; exit 2; }
build_dir=$(cd "$1" && pwd) || fail "build directory '$1' does not exist"
source_dir=$(cd "$2" && pwd) || fail "source directory '$2' does not exist"
template_dir="$source_dir/plugins/templates/term_template"
[[ -f "$build_dir/CMakeCache.txt" ]] || fail "$build_dir is not a CMake build directory (no CMakeCache.txt)"
[[ -f "$template_dir/CMakeLists.txt" ]] || fail "no template at $template_dir"
command -v python3 > /dev/null || fail "python3 is needed to read the JSON output"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/hanav_sdk_template.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
template_build="$tmp/build"

# Shows a log file and fails.
fail_with_log() {
  local log=$1
  shift
  echo "---- $log" >&2
  tail -n 60 "$log" >&2 || true
  fail "$*"
}

step "install hanav from $build_dir into a temporary prefix"
cmake --install "$build_dir" --prefix "$prefix" > "$tmp/install.log" 2>&1 ||
  fail_with_log "$tmp/install.log" "cmake --install failed (is the build complete?)"
hanav="$prefix/bin/hanav"
[[ -x "$hanav" ]] || fail "the install did not produce $hanav"
[[ -f "$prefix/lib/cmake/hanav/hanavConfig.cmake" ]] || fail "the install did not produce hanavConfig.cmake"
[[ -f "$prefix/include/hanav/sdk/jacobian.hpp" ]] || fail "the install did not produce the SDK headers"

step "configure the term template against the installed SDK only"
# The plugin ABI check compares compiler families and versions: build with hanav's compiler.
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build_dir/CMakeCache.txt")
cmake_args=(-S "$template_dir" -B "$template_build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=RelWithDebInfo)
[[ -n "$cxx" ]] && cmake_args+=(-DCMAKE_CXX_COMPILER="$cxx")
cmake "${cmake_args[@]}" > "$tmp/configure.log" 2>&1 ||
  fail_with_log "$tmp/configure.log" "configuring the template failed"
found_dir=$(sed -n 's/^hanav_DIR:PATH=//p' "$template_build/CMakeCache.txt")
[[ "$found_dir" == "$prefix/"* ]] ||
  fail "the template found hanav at '$found_dir', not in the temporary prefix $prefix"

step "build the template (-j2)"
cmake --build "$template_build" -j2 > "$tmp/build.log" 2>&1 || fail_with_log "$tmp/build.log" "building the template failed"
library="$template_build/libmy_terms.so"
[[ -f "$library" ]] || fail "the template build did not produce $library"
if grep -q "warning:" "$tmp/build.log"; then
  grep "warning:" "$tmp/build.log" >&2
  fail "the template builds with warnings"
fi
# Only the two hanav aliases should be exported (ARCHITECTURE.md §4); a missing one means the
# library cannot be loaded at all.
exports=$(nm -D --defined-only "$library" | awk '$2 != "A" {sub(/@.*/, "", $NF); print $NF}')
for alias in hanav_abi hanav_register; do
  grep -qx "$alias" <<< "$exports" || fail "$library does not export $alias"
done
[[ "$(wc -l <<< "$exports")" -eq 2 ]] || fail "$library exports more than the two hanav aliases: $(tr '\n' ' ' <<< "$exports")"

if [[ -x "$template_build/keep_right_term_test" ]]; then
  step "run the template's unit tests"
  ctest --test-dir "$template_build" --output-on-failure > "$tmp/ctest.log" 2>&1 ||
    fail_with_log "$tmp/ctest.log" "the template's unit tests failed"
  grep -E "tests passed" "$tmp/ctest.log" || true
else
  step "GoogleTest was not found: the template's unit tests were not built (skipped)"
fi

step "hanav plugins --json lists keep_right from the template's build folder"
"$hanav" --plugin-path "$template_build" plugins --json > "$tmp/plugins.json" 2> "$tmp/plugins.err" ||
  fail_with_log "$tmp/plugins.err" "hanav plugins exited non-zero (a library failed to load)"
python3 - "$tmp/plugins.json" "$template_build" << 'EOF' || fail "hanav plugins --json does not describe keep_right as expected"
import json, os, sys
plugins = json.load(open(sys.argv[1]))
build = os.path.realpath(sys.argv[2])
matches = [p for p in plugins if p["kind"] == "term" and p["name"] == "keep_right"]
if len(matches) != 1:
    sys.exit(f"expected one term 'keep_right', found {len(matches)} among "
             f"{[(p['kind'], p['name']) for p in plugins]}")
p = matches[0]
if os.path.dirname(os.path.realpath(p["library"])) != build:
    sys.exit(f"keep_right comes from {p['library']}, not from {build}")
params = {q["name"]: q for q in p["parameters"]}
if set(params) != {"offset_m"}:
    sys.exit(f"expected the parameter offset_m only, got {sorted(params)}")
q = params["offset_m"]
expected = {"type": "real", "unit": "m", "min": 0.0, "max": 5.0, "required": False}
wrong = {k: q.get(k) for k, v in expected.items() if q.get(k) != v}
if wrong or float(q["default"]) != 0.3:
    sys.exit(f"offset_m is described as {q}, expected {expected} and default 0.3")
print(f"   term keep_right {p['version']} from {p['library']}: offset_m real, default {q['default']} m, "
      f"[{q['min']}, {q['max']}]")
EOF
"$hanav" --plugin-path "$template_build" plugins > "$tmp/plugins.txt" 2> "$tmp/plugins.err" || true  # the listing is on stdout
grep -q "keep_right" "$tmp/plugins.txt" || fail_with_log "$tmp/plugins.txt" "the text listing of hanav plugins does not show keep_right"

# A pipeline with the term under a band_planner. The solver (lm) and the global planner (astar)
# may not be built yet: their absence is allowed and must be the only problem reported.
pipeline="$tmp/pipeline.yaml"
cat > "$pipeline" << 'EOF'
hanav_pipeline: 1
name: sdk_template_check
robot:
  model: {max_vel_x: 0.5, footprint_radius: 0.3}
nodes:
  local_costmap:
    kind: costmap
    params: {rolling_window: true, width: 6, height: 6, resolution: 0.1}
    layers: []
  global_planner: {plugin: astar, inputs: {costmap: local_costmap}}
  local_planner:
    kind: band_planner
    inputs: {costmap: local_costmap, path: global_planner}
    solver: {plugin: lm}
    terms:
      - plugin: keep_right
        weight: 5.0
        params:
          offset_m: 0.3
EOF

# Runs `hanav validate --json` on a file; stdout to $1, stderr to $1.err; prints the exit code.
validate() {
  local out=$1
  shift
  local rc=0
  "$hanav" --plugin-path "$template_build" validate --json "$@" > "$out" 2> "$out.err" || rc=$?
  echo "$rc"
}

step "hanav validate accepts keep_right in a band_planner's terms"
rc=$(validate "$tmp/valid.json" "$pipeline")
python3 - "$tmp/valid.json" "$tmp/plugins.json" "$rc" << 'EOF' || fail_with_log "$tmp/valid.json.err" "validate did not accept the keep_right term"
import json, sys
report = json.load(open(sys.argv[1]))[0]
registered = {(p["kind"], p["name"]) for p in json.load(open(sys.argv[2]))}
rc = int(sys.argv[3])
allowed = {}
if ("solver", "lm") not in registered:
    allowed["nodes.local_planner.solver.plugin"] = "solver"
if ("global_planner", "astar") not in registered:
    allowed["nodes.global_planner.plugin"] = "astar"
problems = report["problems"]
about_term = [p for p in problems if ".terms" in p["key"] or "keep_right" in p["message"]]
if about_term:
    sys.exit(f"validate reports problems with the keep_right term: {about_term}")
unexpected = [p for p in problems if p["key"] not in allowed or allowed[p["key"]] not in p["message"]]
if unexpected:
    sys.exit(f"unexpected problems: {unexpected}")
missing = [k for k in allowed if not any(p["key"] == k for p in problems)]
if missing:
    sys.exit(f"validate did not report the missing plugins at {missing}")
if (rc == 0) != (not allowed):
    sys.exit(f"validate exited {rc} with problems {problems}")
if allowed:
    print(f"   keep_right accepted; only the plugins not built yet are reported: "
          + "; ".join(f"{p['file']}:{p['line']}:{p['column']}: {p['message']}" for p in problems))
else:
    print("   keep_right accepted; the pipeline is valid")
EOF

step "hanav validate reports a wrong offset_m with file:line:col"
bad="$tmp/bad_offset.yaml"
sed 's/offset_m: 0.3/offset_m: wide/' "$pipeline" > "$bad"
line=$(grep -n "offset_m: wide" "$bad" | cut -d: -f1)
column=$(awk '/offset_m: wide/ {print index($0, "wide")}' "$bad")
rc=$(validate "$tmp/bad.json" "$bad")
[[ "$rc" == 1 ]] || fail_with_log "$tmp/bad.json.err" "validate exited $rc on a wrong offset_m type, expected 1"
python3 - "$tmp/bad.json" "$bad" "$line" "$column" << 'EOF' || fail_with_log "$tmp/bad.json.err" "the wrong offset_m is not reported at its location"
import json, sys
problems = json.load(open(sys.argv[1]))[0]["problems"]
path, line, column = sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
hits = [p for p in problems if p["key"] == "nodes.local_planner.terms.0.params.offset_m"]
if len(hits) != 1:
    sys.exit(f"expected one problem about offset_m, got {problems}")
p = hits[0]
if (p["file"], p["line"], p["column"]) != (path, line, column) or "offset_m" not in p["message"] \
        or "number" not in p["message"]:
    sys.exit(f"expected {path}:{line}:{column} naming offset_m and a number, got {p}")
EOF
grep -q "^$bad:$line:$column: error: .*offset_m" "$tmp/bad.json.err" ||
  fail_with_log "$tmp/bad.json.err" "the text report does not start with $bad:$line:$column"
grep "offset_m" "$tmp/bad.json.err" | sed 's/^/   /'

step "hanav validate --set reports an out-of-range offset_m"
rc=$(validate "$tmp/set.json" "$pipeline" --set nodes.local_planner.terms.0.params.offset_m=7.5)
[[ "$rc" == 1 ]] || fail_with_log "$tmp/set.json.err" "validate exited $rc on offset_m=7.5, expected 1"
python3 - "$tmp/set.json" << 'EOF' || fail_with_log "$tmp/set.json.err" "the out-of-range offset_m from --set is not reported"
import json, sys
problems = json.load(open(sys.argv[1]))[0]["problems"]
hits = [p for p in problems if p["key"] == "nodes.local_planner.terms.0.params.offset_m"
        and "out of range [0, 5]" in p["message"] and "offset_m" in p["message"]]
if len(hits) != 1:
    sys.exit(f"expected one out-of-range problem about offset_m, got {problems}")
EOF
grep "offset_m" "$tmp/set.json.err" | sed 's/^/   /'

echo "sdk_template_test: PASS"
