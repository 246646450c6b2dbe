#!/usr/bin/env bash
# tools/compare_outputs.sh: shows that a refactor left spinpdr's behaviour unchanged.
#
#   tools/compare_outputs.sh (--old-tree DIR [--old-bin BIN] | --old-rev REV)
#                            [--new-tree DIR] [--new-bin BIN] [--work DIR] [--keep]
#
# Runs the same inputs with an OLD and a NEW spinpdr, each with the INI files and rawlogs of
# its own source tree, into WORK/old/<case> and WORK/new/<case>, and compares every output file
# except *.png and *.html byte for byte. The cases:
#   demo              spinpdr run config_ini/demo.ini
#   ipin2023          spinpdr run config_ini/real/ipin2023.ini --jobs 2 (needs ../shared/datasets)
#   sim_paper_loop150, sim_indoor_disturbed, sim_office_floorplan
#                     spinpdr sim config_ini/scenarios/NAME.ini --out .../walk --seed 1, then
#                     spinpdr run on walk.rawlog with the run INI the studies pair it with:
#                     config_ini/paper_chest.ini, config_ini/sim/indoor_disturbed.ini, and for
#                     office_floorplan the known-start run of the particle-filter study
#                     (tests/mapmatch/office_study.cpp), written to WORK/office_floorplan_pf.ini
#
# NEW defaults to the tree this script is in and <tree>/build/bin/spinpdr. --old-rev REV checks
# REV out as a git worktree in <new tree>/build-compare/tree (replacing one of another rev),
# links build-compare/shared to the new tree's ../shared, and builds only the spinpdr target
# in build-compare/build. WORK defaults to a fresh mktemp -d folder, removed at the end unless
# --keep; a WORK given with --work is kept (its old/, new/, norm/ and logs/ are emptied first).
#
# Normalisations (sed, on copies of the text files in WORK/norm/), and nothing else:
#   WORK/old, WORK/new -> @WORK@   output paths in metrics.json, summary.json, report.md, ...
#   <tree>             -> @TREE@   INI paths and those joined to them (metrics.json "source",
#                                  the waypoint header, e.g. @TREE@/config_ini/real/../../../shared)
#   <tree>/../shared, lexical and physical -> @SHARED@   absent from today's outputs, but a side
#                                  that resolved paths would print build-compare/shared there
# applied longest first, so that a path inside another is replaced whole. Nothing else needed
# it: two runs of one binary give identical files (no timings or dates are written; the
# progress lines with timings go to WORK/logs, which is not compared).
#
# Exit status: 0 every file identical, 1 any difference, 2 usage error, 3 a command failed
# (spinpdr, the build) or the inputs are missing.
set -euo pipefail

ME="compare_outputs.sh"
CASES=(demo ipin2023 sim_paper_loop150 sim_indoor_disturbed sim_office_floorplan)

usage() { sed -n '4,5{s/^#   //;p}' "${BASH_SOURCE[0]}" | sed '1s/^/usage: /; 2s/^/       /'; }
usage_error() { echo "$ME: $*" >&2; usage >&2; exit 2; }
fail() { echo "$ME: $*" >&2; exit 3; }
log() { echo "$ME: $*" >&2; }

old_tree="" old_bin="" old_rev="" new_tree="" new_bin="" work="" keep=0
while (($#)); do
  case "$1" in
    -h | --help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    --keep) keep=1; shift; continue ;;
    --old-tree | --old-bin | --old-rev | --new-tree | --new-bin | --work)
      if (($# < 2)) || [[ -z "$2" ]]; then usage_error "$1 needs a value"; fi ;;
    *) usage_error "unknown argument '$1'" ;;
  esac
  case "$1" in
    --old-tree) old_tree="$2" ;; --old-bin) old_bin="$2" ;; --old-rev) old_rev="$2" ;;
    --new-tree) new_tree="$2" ;; --new-bin) new_bin="$2" ;; --work) work="$2" ;;
  esac
  shift 2
done

[[ -n "$old_tree" || -n "$old_rev" ]] || usage_error "give --old-tree DIR or --old-rev REV"
[[ -z "$old_tree" || -z "$old_rev" ]] || usage_error "--old-tree and --old-rev exclude each other"
[[ -z "$old_rev" || -z "$old_bin" ]] || usage_error "--old-bin goes with --old-tree, not --old-rev"

# Physical absolute paths: these are the strings the normalisation looks for in the outputs.
abs_dir() { [[ -d "$1" ]] || usage_error "$2: no such folder: $1"; (cd "$1" && pwd -P); }
abs_bin() {
  [[ -x "$1" && -f "$1" ]] || usage_error "$2: not an executable file: $1"
  echo "$(cd "$(dirname "$1")" && pwd -P)/$(basename "$1")"
}
new_tree="$(abs_dir "${new_tree:-$(dirname "${BASH_SOURCE[0]}")/..}" "--new-tree")"
new_bin="$(abs_bin "${new_bin:-$new_tree/build/bin/spinpdr}" "--new-bin")"
if [[ -n "$old_tree" ]]; then
  old_tree="$(abs_dir "$old_tree" "--old-tree")"
  old_bin="$(abs_bin "${old_bin:-$old_tree/build/bin/spinpdr}" "--old-bin")"
fi

if [[ -n "$work" ]]; then
  mkdir -p "$work"
  work="$(abs_dir "$work" "--work")"
  rm -rf "${work:?}/old" "$work/new" "$work/norm" "$work/logs"
else
  work="$(mktemp -d)"
  # Kept after a failure (exit 3), for its logs.
  ((keep)) || trap 'rc=$?; if ((rc == 3)); then log "kept $work"; else rm -rf "$work"; fi' EXIT
fi
mkdir -p "$work/logs"

# --old-rev: a worktree beside the new tree's own build, with ../shared reachable from it as
# from the new tree, so that the old tree's INIs find the data sets by the same relative paths.
build_old_rev() {
  local cmp="$new_tree/build-compare" want have=""
  want="$(git -C "$new_tree" rev-parse --verify --quiet "$old_rev^{commit}")" ||
    usage_error "--old-rev: not a commit in $new_tree: $old_rev"
  mkdir -p "$cmp"
  # A worktree has a .git file; git -C in any other folder would answer for the new tree.
  [[ ! -f "$cmp/tree/.git" ]] || have="$(git -C "$cmp/tree" rev-parse HEAD 2>/dev/null || true)"
  # Another rev, edits in ours or no worktree at all: start from a clean checkout of REV.
  if [[ -e "$cmp/tree" ]] &&
    { [[ "$have" != "$want" ]] || ! git -C "$cmp/tree" diff --quiet HEAD; }; then
    log "replacing build-compare/tree (${have:0:7}) by $old_rev (${want:0:7})"
    git -C "$new_tree" worktree remove --force "$cmp/tree" 2>/dev/null || rm -rf "$cmp/tree"
  fi
  git -C "$new_tree" worktree prune
  [[ -e "$cmp/tree" ]] || git -C "$new_tree" worktree add --detach "$cmp/tree" "$want" >&2 ||
    fail "git worktree add $cmp/tree $old_rev failed"
  ln -sfn "$(dirname "$new_tree")/shared" "$cmp/shared"
  log "building spinpdr of $old_rev in $cmp/build"
  { cmake -S "$cmp/tree" -B "$cmp/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DSPINPDR_BUILD_TESTS=OFF -DSPINPDR_BUILD_BENCH=OFF >&2 &&
    cmake --build "$cmp/build" --target spinpdr >&2; } || fail "building $old_rev in $cmp/build failed"
  old_tree="$(cd "$cmp/tree" && pwd -P)"
  old_bin="$cmp/build/bin/spinpdr"
}
[[ -z "$old_rev" ]] || build_old_rev

# One value of an INI file: key in [section], without comment and surrounding blanks.
ini_get() {
  awk -v sec="[$2]" -v key="$3" '/^[ \t]*\[/ { s = $1; next }
    s == sec && index($0, "=") { k = substr($0, 1, index($0, "=") - 1); gsub(/[ \t]/, "", k)
      if (k == key) { v = substr($0, index($0, "=") + 1); sub(/[ \t]*;.*/, "", v)
        gsub(/^[ \t]+|[ \t]+$/, "", v); print v; exit } }' "$1"
}

# The office walk's run INI: paper_chest.ini's chest mount and step model with the paper's
# heading only, the study's injected errors, and the filter started at the route's first stop
# on the scenario's map, as run_config() in tests/mapmatch/office_study.cpp sets them (its
# known-start run; the uniform start with 20000 particles would cost ten times as much).
# Taken from the new tree and used by both sides, so that only the binaries differ.
write_office_ini() {
  local scen="$new_tree/config_ini/scenarios/office_floorplan.ini" map stops x y
  map="$(ini_get "$scen" route map)"
  stops="$(ini_get "$scen" route stops_m)"
  [[ -n "$map" && -n "$stops" ]] || fail "no [route] map and stops_m in $scen"
  [[ "$map" == /* ]] || map="$(dirname "$scen")/$map"
  IFS=', ' read -r x y _ <<<"${stops//,/ }"
  printf '%s\n' "; written by tools/compare_outputs.sh after tests/mapmatch/office_study.cpp" \
    '[input]' 'rawlog = walk.rawlog' \
    '[sensor]' 'up_axis = +x' 'forward_axis = +z' 'declination_deg = 0' \
    '[heading]' 'algorithms = spincal' 'reference = spincal' \
    '[step_detection]' 'method = paper' 'lowpass_hz = 5' 'min_peak_mps2 = 11' 'min_interval_s = 0.4' \
    '[step_length]' 'model = linear' 'k = 0.091' \
    '[spin_calibration]' 'min_rate_dps = 45' 'min_turns = 1.5' \
    '[perturb]' 'heading_bias_deg = 5' 'step_scale = 1.08' \
    '[particle_filter]' 'enabled = true' "map = $map" 'particles = 2000' 'seed = 1' \
    "start_x_m = $x" "start_y_m = $y" 'start_spread_m = 1.0' 'bias_spread_deg = 8' \
    'scale_spread = 0.12' 'heading_sigma_deg = 1' 'length_sigma = 0.03' 'bias_walk_deg = 0.05' \
    'scale_walk = 0.001' >"$work/office_floorplan_pf.ini"
}

# Runs one spinpdr command of a case; its output goes to WORK/logs (not compared: the progress
# lines carry timings), and a failure stops everything.
step() {
  local side="$1" case="$2"; shift 2
  local logf="$work/logs/$side-$case.log"
  log "$side $case: ${*//"$work"/WORK}"
  if ! "$@" >>"$logf" 2>&1; then
    tail -n 20 "$logf" >&2
    fail "case $case ($side): command failed: $* (log: $logf)"
  fi
}

run_side() {
  local side="$1" tree="$2" bin="$3" out="$work/$1" name ini d
  step "$side" demo "$bin" run "$tree/config_ini/demo.ini" --out "$out/demo"

  # ipin2023.ini skips missing logfiles ([batch] skip_missing): a comparison must not.
  [[ -d "$tree/../shared/datasets/ipin2023-t3" ]] ||
    fail "case ipin2023 ($side): no data sets in $tree/../shared/datasets/ipin2023-t3"
  step "$side" ipin2023 "$bin" run "$tree/config_ini/real/ipin2023.ini" --out "$out/ipin2023" --jobs 2
  grep -Eq '"runs_skipped": *0([^0-9]|$)' "$out/ipin2023/summary.json" ||
    fail "case ipin2023 ($side): runs were skipped (see $work/logs/$side-ipin2023.log)"

  for name in paper_loop150 indoor_disturbed office_floorplan; do
    case "$name" in
      paper_loop150) ini="$tree/config_ini/paper_chest.ini" ;;
      indoor_disturbed) ini="$tree/config_ini/sim/indoor_disturbed.ini" ;;
      office_floorplan) ini="$work/office_floorplan_pf.ini" ;;
    esac
    d="$out/sim_$name"
    step "$side" "sim_$name" "$bin" sim "$tree/config_ini/scenarios/$name.ini" --out "$d/walk" --seed 1
    step "$side" "sim_$name" "$bin" run "$ini" --out "$d/run" --set "input.rawlog=$d/walk.rawlog" \
      --set "input.ground_truth=$d/walk_gt.txt" --set "input.true_steps=$d/walk_steps.txt"
  done
}

# sed script replacing this side's absolute paths by placeholders, longest path first.
sed_escape() { printf '%s' "$1" | sed 's/[][\\|.*^$&]/\\&/g'; }
norm_script() {
  local side="$1" tree="$2" from to shared
  shared="$(cd "$(dirname "$tree")/shared" 2>/dev/null && pwd -P)" || shared=""
  printf '%s\t@WORK@\n%s\t@SHARED@\n%s\t@SHARED@\n%s\t@TREE@\n' "$work/$side" \
    "$(dirname "$tree")/shared" "${shared:-$(dirname "$tree")/shared}" "$tree" |
    awk -F'\t' '{ print length($1) "\t" $0 }' | sort -rn | cut -f2- |
    while IFS=$'\t' read -r from to; do printf 's|%s|%s|g\n' "$(sed_escape "$from")" "$to"; done
}

is_text() { [[ "$1" != *.rawlog ]] && LC_ALL=C grep -qI '' "$1"; }

# The first line where two text files differ: "N old-line new-line" (200 characters each),
# separated by \x1f, which no output file holds (tabs they may).
first_diff() {
  LC_ALL=C awk -v f2="$2" '
    { if ((getline b < f2) <= 0) { n = NR; a = $0; b = "(end of file)"; exit }
      if ($0 != b) { n = NR; a = $0; exit } }
    END { if (!n && (getline b < f2) > 0) { n = NR + 1; a = "(end of file)" }
      if (n) printf "%d\037%s\037%s\n", n, substr(a, 1, 200), substr(b, 1, 200) }' "$1"
}

compare_case() {
  local case="$1" a="$work/old/$1" b="$work/new/$1" rel same=0 differ=0 n line l1 l2
  local -a diffs=()
  while IFS= read -r rel; do
    if [[ ! -f "$a/$rel" || ! -f "$b/$rel" ]]; then
      differ=$((differ + 1))
      diffs+=("  $rel: only in $([[ -f "$a/$rel" ]] && echo old || echo new)")
    elif is_text "$a/$rel" && is_text "$b/$rel"; then
      mkdir -p "$work/norm/old/$case/$(dirname "$rel")" "$work/norm/new/$case/$(dirname "$rel")"
      sed -f "$work/norm/old.sed" "$a/$rel" >"$work/norm/old/$case/$rel"
      sed -f "$work/norm/new.sed" "$b/$rel" >"$work/norm/new/$case/$rel"
      if cmp -s "$work/norm/old/$case/$rel" "$work/norm/new/$case/$rel"; then
        same=$((same + 1))
      else
        differ=$((differ + 1))
        line="$(first_diff "$work/norm/old/$case/$rel" "$work/norm/new/$case/$rel")"
        if [[ -n "$line" ]]; then
          IFS=$'\x1f' read -r n l1 l2 <<<"$line"
          diffs+=("  $rel: line $n" "    old: $l1" "    new: $l2")
        else
          diffs+=("  $rel: differs in line endings or the final newline")
        fi
      fi
    elif cmp -s "$a/$rel" "$b/$rel"; then
      same=$((same + 1))
    else
      differ=$((differ + 1))
      diffs+=("  $rel: binary files differ")
    fi
  done < <( { [[ ! -d "$a" ]] || (cd "$a" && find . -type f ! -name '*.png' ! -name '*.html'); \
              [[ ! -d "$b" ]] || (cd "$b" && find . -type f ! -name '*.png' ! -name '*.html'); } |
            sed 's|^\./||' | LC_ALL=C sort -u)
  echo "$case: $same files identical, $differ differ"
  ((${#diffs[@]} == 0)) || printf '%s\n' "${diffs[@]}"
  ((${#diffs[@]} == 0))
}

start=$SECONDS
log "old: $old_bin on $old_tree"
log "new: $new_bin on $new_tree"
log "work: $work"
write_office_ini
run_side old "$old_tree" "$old_bin"
run_side new "$new_tree" "$new_bin"

mkdir -p "$work/norm"
norm_script old "$old_tree" >"$work/norm/old.sed"
norm_script new "$new_tree" >"$work/norm/new.sed"
status=0
for c in "${CASES[@]}"; do compare_case "$c" || status=1; done
log "done in $((SECONDS - start)) s; $( ((status)) && echo "differences found" || echo "all identical")"
exit "$status"
