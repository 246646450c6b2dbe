#!/usr/bin/env bash
# Installs the test suite's own build into a temporary prefix, builds examples/pdr_basic
# against it as another CMake project would, runs it and checks the track it prints.
#
#   example_builds.sh --build-dir=DIR --source-dir=DIR --work-dir=DIR --generator=G
#                     [--make-program=P] --compiler=CXX [--config=C] [--cxx-flags=F]
#                     [--linker-flags=F] [--werror=ON|OFF]
#
# Everything it writes is under --work-dir, which it empties first; `cmake --install` also
# writes the build directory's install_manifest.txt, which is put back as it was.
set -euo pipefail

build_dir="" source_dir="" work_dir="" generator="" make_program="" compiler="" config=""
cxx_flags="" linker_flags="" werror=OFF
for arg in "$@"; do
  case "$arg" in
    --build-dir=*) build_dir="${arg#*=}" ;;
    --source-dir=*) source_dir="${arg#*=}" ;;
    --work-dir=*) work_dir="${arg#*=}" ;;
    --generator=*) generator="${arg#*=}" ;;
    --make-program=*) make_program="${arg#*=}" ;;
    --compiler=*) compiler="${arg#*=}" ;;
    --config=*) config="${arg#*=}" ;;
    --cxx-flags=*) cxx_flags="${arg#*=}" ;;
    --linker-flags=*) linker_flags="${arg#*=}" ;;
    --werror=*) werror="${arg#*=}" ;;
    *) echo "example_builds.sh: unknown argument '$arg'" >&2; exit 2 ;;
  esac
done
for required in build_dir source_dir work_dir generator compiler; do
  [[ -n "${!required}" ]] || { echo "example_builds.sh: --${required//_/-} is required" >&2; exit 2; }
done

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
# Prints a log to stderr and fails: ctest --output-on-failure then shows why.
fail_with_log() {
  local log="$1"
  shift
  echo "---- $log" >&2
  cat "$log" >&2
  fail "$*"
}

build_dir="$(cd "$build_dir" && pwd -P)"
source_dir="$(cd "$source_dir" && pwd -P)"
mkdir -p "$work_dir"
work_dir="$(cd "$work_dir" && pwd -P)"
# It is emptied with rm -rf: a folder of the build directory's only.
[[ "$work_dir" == "$build_dir"/?* ]] || fail "--work-dir $work_dir is not inside $build_dir"
rm -rf "$work_dir"
mkdir -p "$work_dir"
prefix="$work_dir/prefix"

manifest="$build_dir/install_manifest.txt"
if [[ -e "$manifest" ]]; then
  cp -p "$manifest" "$work_dir/install_manifest.saved"
  trap 'mv -f "$work_dir/install_manifest.saved" "$manifest"' EXIT
else
  trap 'rm -f "$manifest"' EXIT
fi

config_args=()
[[ -n "$config" ]] && config_args=(--config "$config")
cmake --install "$build_dir" --prefix "$prefix" "${config_args[@]}" >"$work_dir/install.log" 2>&1 ||
  fail_with_log "$work_dir/install.log" "cmake --install $build_dir --prefix $prefix"
installed_files="$(find "$prefix" -type f | wc -l)"

# --- The install tree: the package files, every module, the executable, nothing else.
package_dir="$(dirname "$(find "$prefix" -path '*/cmake/spinpdr/spinpdrConfig.cmake' | head -n 1)")"
[[ -f "$package_dir/spinpdrConfig.cmake" ]] || fail "no lib*/cmake/spinpdr/spinpdrConfig.cmake under $prefix"
for f in spinpdrConfigVersion.cmake spinpdrTargets.cmake; do
  [[ -f "$package_dir/$f" ]] || fail "$package_dir/$f is missing"
done
lib_dir="$(dirname "$(dirname "$package_dir")")"
modules=()
for dir in "$source_dir"/modules/*/include/spinpdr/*/; do
  name="$(basename "$dir")"
  modules+=("$name")
  [[ -f "$lib_dir/libspinpdr_$name.a" ]] || fail "module $name: $lib_dir/libspinpdr_$name.a not installed"
  [[ -d "$prefix/include/spinpdr/$name" ]] || fail "module $name: include/spinpdr/$name not installed"
  for header in "$dir"*; do
    [[ -e "$prefix/include/spinpdr/$name/$(basename "$header")" ]] ||
      fail "module $name: $(basename "$header") not installed"
  done
done
is_module() {
  local m
  for m in "${modules[@]}"; do [[ "$m" == "$1" ]] && return 0; done
  return 1
}
for lib in "$lib_dir"/*.a; do
  name="$(basename "$lib" .a)"
  is_module "${name#libspinpdr_}" || fail "installed $lib is not a module's library (test or bench?)"
done
[[ "$(ls "$prefix/bin")" == spinpdr ]] || fail "bin/ holds more than spinpdr: $(ls "$prefix/bin" | tr '\n' ' ')"
[[ -x "$prefix/bin/spinpdr" ]] || fail "bin/spinpdr is not executable"
exported="$(grep -oE '^add_library\(spinpdr::[A-Za-z0-9_]+' "$package_dir/spinpdrTargets.cmake" |
  sed 's/.*:://')"
for name in $exported; do
  is_module "$name" || [[ "$name" == opencv ]] || fail "exported target spinpdr::$name is not a module"
done

# --- The package config finds every package whose targets spinpdrTargets.cmake names (the
# example below links pdr only, which would leave the other modules' dependencies untried).
check_dir="$work_dir/targets_check"
mkdir -p "$check_dir"
cat >"$check_dir/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.22)
project(targets_check LANGUAGES CXX)
find_package(spinpdr REQUIRED)
# Every word `a::b` is a target name; `::` stands aside while the text is cut into words so
# that `$<LINK_ONLY:a::b>` yields a::b. The per-configuration files name only files.
file(READ "${spinpdr_DIR}/spinpdrTargets.cmake" _text)
string(REPLACE "::" "@@" _text "${_text}")
string(REGEX REPLACE "[^A-Za-z0-9_@]+" ";" _names "${_text}")
list(FILTER _names INCLUDE REGEX "^[A-Za-z][A-Za-z0-9_]*@@[A-Za-z0-9_]+$")
list(TRANSFORM _names REPLACE "@@" "::")
list(REMOVE_DUPLICATES _names)
foreach(_name IN LISTS _names)
  if(NOT TARGET ${_name})
    message(SEND_ERROR "spinpdrTargets.cmake names ${_name}, which spinpdrConfig.cmake does not define")
  endif()
endforeach()
message(STATUS "imported targets checked: ${_names}")
message(STATUS "spinpdr_DIR=${spinpdr_DIR}")
CMAKE
cmake_args=(-G "$generator" "-DCMAKE_CXX_COMPILER=$compiler" "-DCMAKE_PREFIX_PATH=$prefix")
[[ -n "$make_program" ]] && cmake_args+=("-DCMAKE_MAKE_PROGRAM=$make_program")
cmake -S "$check_dir" -B "$check_dir/build" "${cmake_args[@]}" >"$work_dir/targets_check.log" 2>&1 ||
  fail_with_log "$work_dir/targets_check.log" "find_package(spinpdr) leaves imported targets undefined"
grep -qF "spinpdr_DIR=$package_dir" "$work_dir/targets_check.log" ||
  fail_with_log "$work_dir/targets_check.log" "find_package(spinpdr) did not find $package_dir"

# --- The example, configured and built as a user would, with the same compiler and generator.
example_build="$work_dir/pdr_basic"
[[ -n "$config" ]] && cmake_args+=("-DCMAKE_BUILD_TYPE=$config")
# An instrumented library links only into an instrumented program.
[[ -n "$cxx_flags" ]] && cmake_args+=("-DCMAKE_CXX_FLAGS=$cxx_flags")
[[ -n "$linker_flags" ]] && cmake_args+=("-DCMAKE_EXE_LINKER_FLAGS=$linker_flags")
cmake -S "$source_dir/examples/pdr_basic" -B "$example_build" "${cmake_args[@]}" \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >"$work_dir/example_configure.log" 2>&1 ||
  fail_with_log "$work_dir/example_configure.log" "configuring examples/pdr_basic against $prefix"
grep -qxF "spinpdr_DIR:PATH=$package_dir" "$example_build/CMakeCache.txt" ||
  fail "examples/pdr_basic found spinpdr elsewhere: $(grep '^spinpdr_DIR' "$example_build/CMakeCache.txt")"
cmake --build "$example_build" "${config_args[@]}" >"$work_dir/example_build.log" 2>&1 ||
  fail_with_log "$work_dir/example_build.log" "building examples/pdr_basic against $prefix"
# Warnings fail the test where they fail the project's own build (SPINPDR_WERROR, on in CI).
if [[ "$werror" == ON ]] && grep -q 'warning:' "$work_dir/example_build.log"; then
  fail_with_log "$work_dir/example_build.log" "examples/pdr_basic compiles with warnings"
fi

# The example sees spinpdr's headers through the prefix only, never the source or build tree.
includes="$(grep -oE '(-I|-isystem )[^ "]+' "$example_build/compile_commands.json" |
  sed -E 's/^(-I|-isystem )//' | sort -u)"
[[ -n "$includes" ]] || fail "no include directories in $example_build/compile_commands.json"
grep -qxF "$prefix/include" <<<"$includes" || fail "the example does not include $prefix/include"
while read -r dir; do
  [[ "$dir" == "$prefix"/* ]] && continue
  dir_real="$(realpath -m "$dir")"
  [[ "$dir_real" == "$source_dir"/* || "$dir_real" == "$build_dir"/* ]] &&
    fail "the example's include path $dir is in the source or build tree"
done <<<"$includes"
if [[ "$generator" == Ninja* ]]; then
  deps="$("${make_program:-ninja}" -C "$example_build" -t deps)"
  grep -q "$prefix/include/spinpdr/pdr/dead_reckoning.h" <<<"$deps" ||
    fail "the example did not read the installed spinpdr/pdr/dead_reckoning.h"
  if grep -E '/spinpdr/[a-z0-9_]+/[^/ ]+\.h' <<<"$deps" | grep -vF "$prefix/"; then
    fail "the example read the spinpdr headers above from outside $prefix"
  fi
fi

# --- The program: a walk facing -135 deg (the example's default is 30).
heading_deg=-135
"$example_build/pdr_basic" "$heading_deg" >"$work_dir/track.txt" 2>"$work_dir/run.log" ||
  fail_with_log "$work_dir/run.log" "pdr_basic exited with status $?"
summary="$(awk -v want_deg="$heading_deg" '
  function fail(msg) { print "FAIL: track.txt:" NR ": " msg > "/dev/stderr"; bad = 1; exit 1 }
  /^#/ || /^[[:space:]]*$/ { next }
  {
    if (NF != 4) fail("expected `t x y phi`, got: " $0)
    for (i = 1; i <= 4; ++i)
      if ($i !~ /^-?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?$/) fail("not a finite number: " $i)
    if (poses > 0 && $1 <= t) fail("time does not increase: " $0)
    if (poses == 0) { x0 = $2; y0 = $3 }
    t = $1; x = $2; y = $3; phi = $4; ++poses
  }
  END {
    if (bad) exit 1
    steps = poses - 1
    if (steps < 3) { print "FAIL: " steps " steps printed, expected at least 3" > "/dev/stderr"; exit 1 }
    pi = atan2(0, -1); want = want_deg * pi / 180
    d = atan2(sin(phi - want), cos(phi - want))
    if (d < 0) d = -d
    if (d > 0.05) {
      printf "FAIL: last heading %.4f rad, synthesised %.4f rad\n", phi, want > "/dev/stderr"; exit 1
    }
    per_step = sqrt((x - x0) ^ 2 + (y - y0) ^ 2) / steps
    if (per_step < 0.5 || per_step > 1.0) {
      printf "FAIL: %.3f m per step, expected 0.5 to 1 m\n", per_step > "/dev/stderr"; exit 1
    }
    printf "%d steps, last pose %.3f %.3f %.4f (heading %.4f rad synthesised), %.3f m per step\n",
           steps, x, y, phi, want, per_step
  }' "$work_dir/track.txt")" || fail_with_log "$work_dir/track.txt" "pdr_basic's track"

echo "installed $installed_files files into $prefix (${#modules[@]} modules, bin/spinpdr)"
echo "examples/pdr_basic built against it: $summary"
