#!/usr/bin/env bash
# Installs the Debian packages hanav needs, when they are missing. As root it runs apt-get; as
# another user it prints the exact command to run and fails. Sourced by tools/demo and tools/test.
set -euo pipefail

HANAV_DEBIAN_PACKAGES=(
  cmake g++ make pkg-config
  libboost-dev libboost-filesystem-dev libeigen3-dev coinor-libipopt-dev libceres-dev
  libyaml-cpp-dev libfmt-dev cyclonedds-dev cyclonedds-tools libgtest-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev zlib1g-dev python3
  chromium  # the episode player's browser test (tests/browser/)
)
# The fuzz targets only (tests/fuzz/run.sh): clang with libFuzzer and the sanitizer runtimes.
HANAV_FUZZ_PACKAGES=(clang-14 libclang-rt-14-dev)

# The packages of "$@" (default: HANAV_DEBIAN_PACKAGES) that are not installed.
hanav_missing_packages() {
  local missing=()
  local wanted=("$@")
  [[ ${#wanted[@]} -gt 0 ]] || wanted=("${HANAV_DEBIAN_PACKAGES[@]}")
  for p in "${wanted[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  echo "${missing[@]:-}"
}

# Installs the missing packages of "$@" (default: HANAV_DEBIAN_PACKAGES).
hanav_install_deps() {
  local missing
  missing="$(hanav_missing_packages "$@")"
  [[ -z "$missing" ]] && return 0
  if [[ "$(id -u)" -eq 0 ]]; then
    echo "hanav: installing missing Debian packages: $missing" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >&2
    # shellcheck disable=SC2086
    apt-get install -y -qq --no-install-recommends $missing >&2
  else
    echo "hanav: missing Debian packages. Run:" >&2
    echo "  sudo apt-get install -y $missing" >&2
    return 1
  fi
}

if [[ "${BASH_SOURCE[0]}" == "$0" ]]; then
  hanav_install_deps
fi
