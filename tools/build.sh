#!/usr/bin/env bash
# Configures and builds hanav into build/ (or $HANAV_BUILD_DIR) if needed. Sourced by demo/test.
set -euo pipefail
HANAV_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
HANAV_BUILD_DIR="${HANAV_BUILD_DIR:-$HANAV_ROOT/build}"

hanav_build() {
  local extra=("$@")
  if [[ ! -f "$HANAV_BUILD_DIR/CMakeCache.txt" ]]; then
    cmake -S "$HANAV_ROOT" -B "$HANAV_BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${extra[@]}" >&2
  elif [[ ${#extra[@]} -gt 0 ]]; then
    cmake "$HANAV_BUILD_DIR" "${extra[@]}" >&2
  fi
  cmake --build "$HANAV_BUILD_DIR" -j "$(nproc)" >&2
}
