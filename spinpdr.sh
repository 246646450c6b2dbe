#!/usr/bin/env bash
# spinpdr.sh build | demo | test [--full] [ctest args...] | fuzz [SECONDS]
#
# Installs the Debian packages listed in share/apt-packages.txt that are missing (apt-get as
# root, sudo otherwise), configures a Release build in build/ with Ninja, builds with all
# cores, then runs the demo or the test suite. A second call with everything in place does no
# apt work and rebuilds only what changed.
#
# test --full (implied by CI=true) also builds the suite under AddressSanitizer and
# UndefinedBehaviorSanitizer in build-asan/ and runs it, then runs every fuzzer (fuzz 60).
# fuzz builds the libFuzzer targets with clang in build-fuzz/ and runs each for SECONDS.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
BUILD="${SPINPDR_BUILD_DIR:-$ROOT/build}"
PACKAGES="$ROOT/share/apt-packages.txt"
JOBS="$(nproc 2>/dev/null || echo 2)"

usage() {
  cat <<USAGE
usage: ./spinpdr.sh COMMAND [ARGS...]

  build          install missing packages, configure and build (build/bin/spinpdr)
  demo           build, then run the batch config_ini/demo.ini on the two committed rawlogs
                 (outputs and out/report.html in out/)
  test [--full] [ARGS]
                 build, then run the test suite (ctest --output-on-failure ARGS); with --full
                 (or CI=true) also the suite under ASan+UBSan (build-asan/) and every fuzzer
                 for 60 s (about 25 minutes more on 2 cores)
  fuzz [SECONDS] build the libFuzzer targets (clang, build-fuzz/) and run each SECONDS
                 (default 60); crashes are saved under build-fuzz/artifacts/
  help           this text

Environment: SPINPDR_BUILD_DIR (default build/), CI=true (warnings are errors, test is
--full).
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

# The whole suite under ASan+UBSan, built by gcc in build-asan/ (MRPT and the other system
# libraries are not instrumented; see the README's "Sanitizers" for the options below).
# Never with -Werror: GCC's manual (-fsanitize=address) warns that sanitizers raise false
# -Wmaybe-uninitialized warnings and advises against combining the two, and GCC 12 does flag
# Eigen's fixed-size vectors here. The Release build keeps the project at zero warnings.
run_asan_tests() {
  local dir="$ROOT/build-asan"
  if [[ ! -f "$dir/build.ninja" ]]; then
    # -O1, the level the AddressSanitizer documentation suggests; it compiles faster than -O3.
    cmake -S "$ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DSPINPDR_WERROR=OFF \
      -DSPINPDR_SANITIZE=address,undefined -DSPINPDR_BUILD_BENCH=OFF
  fi
  log "building the ASan+UBSan test suite in $dir"
  cmake --build "$dir" -j "$JOBS"
  log "running the test suite under ASan+UBSan"
  ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:${ASAN_OPTIONS:-}" \
    UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:${UBSAN_OPTIONS:-}" \
    ctest --test-dir "$dir" --output-on-failure -j "$JOBS" "$@"
}

FUZZ_TARGETS=(rawlog ini import_csv import_ipin import_xsens import_oxford)

# Builds the fuzz targets with clang-14 in build-fuzz/ and runs each for $1 seconds, one after
# the other, on a working corpus in build-fuzz/corpus/<target> seeded from tests/fuzz/corpus.
run_fuzzers() {
  local seconds="${1:-60}" dir="$ROOT/build-fuzz" target failed=0
  [[ "$seconds" =~ ^[0-9]+$ ]] || { log "fuzz: SECONDS must be a whole number, not '$seconds'"; exit 2; }
  if [[ ! -f "$dir/build.ninja" ]]; then
    CXX=clang++-14 cmake -S "$ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DSPINPDR_FUZZ=ON -DSPINPDR_BUILD_TESTS=OFF -DSPINPDR_BUILD_BENCH=OFF
  fi
  cmake --build "$dir" -j "$JOBS" --target fuzz_all
  mkdir -p "$dir/artifacts"
  for target in "${FUZZ_TARGETS[@]}"; do
    mkdir -p "$dir/corpus/$target"
    log "fuzz_$target for $seconds s"
    # -malloc_limit_mb: a single allocation above 256 MB is a finding (a damaged length field
    # that reached an allocation); -rss_limit_mb: the whole process stays under 1 GB. A fixed
    # -seed: from the committed seeds alone (a fresh build-fuzz/, as in CI) every run tries the
    # same inputs in the same order, as far as its SECONDS reach, so that CI does not pass or
    # fail by the draw.
    if ! ASAN_OPTIONS="halt_on_error=1:detect_leaks=1" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
      "$dir/bin/fuzz_$target" -seed=1 -max_total_time="$seconds" -timeout=10 -rss_limit_mb=1024 \
      -malloc_limit_mb=256 -print_final_stats=1 -artifact_prefix="$dir/artifacts/$target-" \
      "$dir/corpus/$target" "$ROOT/tests/fuzz/corpus/$target" 2>"$dir/fuzz_$target.log"; then
      tail -n 60 "$dir/fuzz_$target.log" >&2
      log "fuzz_$target FAILED (log: $dir/fuzz_$target.log, input: $dir/artifacts/)"
      failed=1
    else
      grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$dir/fuzz_$target.log" \
        | tr '\n' ' ' >&2
      echo >&2
    fi
  done
  return "$failed"
}

run_demo() {
  log "demo: spinpdr run config_ini/demo.ini (the paper's experiment, simulated, and a real Xsens walk: rawlogs/README.md)"
  "$BUILD/bin/spinpdr" run "$ROOT/config_ini/demo.ini" --out "$ROOT/out"
}

main() {
  local cmd="${1:-help}"
  shift || true
  case "$cmd" in
    build) install_packages 0; configure_and_build ;;
    demo) install_packages 0; configure_and_build; run_demo ;;
    test)
      # CI runs everything (the sanitizer suite and the fuzzers); a user's plain `test`
      # stays quick.
      local full=0
      [[ "${CI:-}" == "true" ]] && full=1
      if [[ "${1:-}" == "--full" ]]; then full=1; shift; fi
      install_packages 1
      configure_and_build
      ctest --test-dir "$BUILD" --output-on-failure -j "$JOBS" "$@"
      if ((full)); then
        run_asan_tests "$@"
        run_fuzzers 60
      fi
      ;;
    fuzz) install_packages 1; run_fuzzers "${1:-60}" ;;
    help | -h | --help) usage ;;
    *) usage >&2; exit 2 ;;
  esac
}

main "$@"
