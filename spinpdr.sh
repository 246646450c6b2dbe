#!/usr/bin/env bash
# spinpdr.sh build | demo | test [ctest args...]
#
# Installs the Debian packages listed in share/apt-packages.txt that are missing (apt-get as
# root, sudo otherwise), configures a Release build in build/ with Ninja, builds with all
# cores, then runs the demo or the test suite. A second call with everything in place does no
# apt work and rebuilds only what changed.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
BUILD="${SPINPDR_BUILD_DIR:-$ROOT/build}"
PACKAGES="$ROOT/share/apt-packages.txt"
JOBS="$(nproc 2>/dev/null || echo 2)"

usage() {
  cat <<USAGE
usage: ./spinpdr.sh COMMAND [ARGS...]

  build          install missing packages, configure and build (build/bin/spinpdr)
  demo           build, then run config_ini/demo.ini on the committed rawlog (outputs in out/)
  test [ARGS]    build, then run the test suite (ctest --output-on-failure ARGS)
  help           this text

Environment: SPINPDR_BUILD_DIR (default build/), CI=true (warnings are errors).
USAGE
}

log() { printf 'spinpdr.sh: %s\n' "$*" >&2; }

# Packages of the list that this command needs: all but the "test" ones, unless testing.
wanted_packages() {
  local with_test="$1"
  awk -v t="$with_test" '!/^[[:space:]]*(#|$)/ { if ($2 != "test" || t == "1") print $1 }' \
    "$PACKAGES"
}

missing_packages() {
  local pkg status
  for pkg in "$@"; do
    status="$(dpkg-query -W -f='${db:Status-Abbrev}' "$pkg" 2>/dev/null || true)"
    [[ "$status" == ii* ]] || printf '%s\n' "$pkg"
  done
}

install_packages() {
  local -a want missing
  mapfile -t want < <(wanted_packages "$1")
  mapfile -t missing < <(missing_packages "${want[@]}")
  ((${#missing[@]} == 0)) && return 0
  log "installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  local -a as_root=()
  if [[ "$(id -u)" != 0 ]]; then
    command -v sudo >/dev/null || { log "not root and no sudo: install ${missing[*]} by hand"; exit 1; }
    as_root=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${as_root[@]}" apt-get update -qq
  "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

configure_and_build() {
  local werror=OFF
  [[ "${CI:-}" == "true" ]] && werror=ON
  if [[ ! -f "$BUILD/build.ninja" ]] || ! grep -q "SPINPDR_WERROR:BOOL=$werror" "$BUILD/CMakeCache.txt"; then
    cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSPINPDR_WERROR="$werror"
  fi
  cmake --build "$BUILD" -j "$JOBS"
}

run_demo() {
  log "demo: spinpdr run config_ini/demo.ini (the paper's experiment, simulated: rawlogs/README.md)"
  "$BUILD/bin/spinpdr" run "$ROOT/config_ini/demo.ini" --out "$ROOT/out"
}

main() {
  local cmd="${1:-help}"
  shift || true
  case "$cmd" in
    build) install_packages 0; configure_and_build ;;
    demo) install_packages 0; configure_and_build; run_demo ;;
    test)
      install_packages 1
      configure_and_build
      ctest --test-dir "$BUILD" --output-on-failure -j "$JOBS" "$@"
      ;;
    help | -h | --help) usage ;;
    *) usage >&2; exit 2 ;;
  esac
}

main "$@"
