#!/usr/bin/env bash
# bench/run_benchmarks.sh [--rounds N] [--no-10h] [--baseline BUILD_DIR]
#
# Prints one Markdown table of spinpdr's performance figures (docs/performance.md):
#   - IMU samples/s of each heading algorithm's update() (bench_heading, Google Benchmark);
#   - `spinpdr run` with all eight algorithms on the simulated 1-hour rawlog
#     (config_ini/scenarios/long_1h.ini) against a bare MRPT deserialisation loop over the same
#     file (bare_read_loop), median of N rounds taken in turns (default 3); the loop both by
#     its own clock and as a whole process, timed as the run is (/usr/bin/time);
#   - peak RSS of `spinpdr run` on the 1-hour and on a 10-hour rawlog (the same scenario with
#     160 laps, generated into a temporary folder and deleted afterwards), each without the
#     simulator's ground-truth track beside it (the rawlog streamed alone), and the 1-hour one
#     with it (the run loads the whole track for its ATE).
# Needs a Release build in build/ (or SPINPDR_BUILD_DIR) with bench_heading (libbenchmark-dev).
#
# --baseline BUILD_DIR: the same figures from another build (an earlier commit's, with its
# spinpdr and bench_heading), measured in the same rounds, taken in turns with this build's,
# and a last column with this build's figure over the baseline's (for times: > 1 is slower).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${SPINPDR_BUILD_DIR:-$ROOT/build}"
BIN="$BUILD/bin"
ROUNDS=3
TEN_HOURS=1
BASE=""
while (($#)); do
  case "$1" in
    --rounds) ROUNDS="$2"; shift 2 ;;
    --no-10h) TEN_HOURS=0; shift ;;
    --baseline) BASE="$2/bin"; shift 2 ;;
    *) echo "usage: bench/run_benchmarks.sh [--rounds N] [--no-10h] [--baseline BUILD_DIR]" >&2; exit 2 ;;
  esac
done
for exe in spinpdr bare_read_loop bench_heading; do
  [[ -x "$BIN/$exe" ]] || { echo "run_benchmarks.sh: $BIN/$exe missing: build first" >&2; exit 1; }
done
if [[ -n "$BASE" ]]; then
  for exe in spinpdr bench_heading; do
    [[ -x "$BASE/$exe" ]] || { echo "run_benchmarks.sh: $BASE/$exe missing" >&2; exit 1; }
  done
fi
log() { printf 'run_benchmarks.sh: %s\n' "$*" >&2; }

TMP="$(mktemp -d "${TMPDIR:-/tmp}/spinpdr-bench.XXXXXX")"
trap 'rm -rf "$TMP"' EXIT
SCENARIO="$ROOT/config_ini/scenarios/long_1h.ini"
ALGOS="spincal, magnetic, rotvec, heuristic, madgwick, mahony, spincal3d, fused"

run_ini() {  # name rawlog
  printf '[input]\nrawlog = %s\n[heading]\nalgorithms = %s\n' "$2" "$ALGOS" >"$TMP/$1.ini"
}
median() { sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }
# Runs spinpdr run on an INI; prints "elapsed_s peak_rss_kB".
timed_run() {  # name [bin folder]
  /usr/bin/time -f '%e %M' -o "$TMP/time.txt" "${2:-$BIN}/spinpdr" run "$TMP/$1.ini" \
    --out "$TMP/out" --quiet >/dev/null 2>"$TMP/run_stderr.txt" \
    || { cat "$TMP/run_stderr.txt" >&2; exit 1; }
  cat "$TMP/time.txt"
  rm -rf "$TMP/out"
}

log "simulating the 1-hour walk"
"$BIN/spinpdr" sim "$SCENARIO" --out "$TMP/long_1h" >/dev/null
run_ini long_1h "$TMP/long_1h.rawlog"
samples_1h=""
: >"$TMP/bare.txt"
: >"$TMP/bare_process.txt"
: >"$TMP/run.txt"
: >"$TMP/base_run.txt"
for ((r = 1; r <= ROUNDS; ++r)); do
  log "round $r of $ROUNDS: bare MRPT loop, spinpdr run"
  # The loop's own clock (after its process has loaded MRPT), and the whole process timed as
  # the run is: the run's figure includes loading its shared libraries, the loop's does not.
  /usr/bin/time -f '%e' -o "$TMP/bare_time.txt" "$BIN/bare_read_loop" "$TMP/long_1h.rawlog" \
    >"$TMP/bare_out.txt"
  read -r n s <"$TMP/bare_out.txt"
  samples_1h="$n"
  echo "$s" >>"$TMP/bare.txt"
  cat "$TMP/bare_time.txt" >>"$TMP/bare_process.txt"
  timed_run long_1h >>"$TMP/run.txt"
  [[ -z "$BASE" ]] || timed_run long_1h "$BASE" >>"$TMP/base_run.txt"
done
bare_s="$(median <"$TMP/bare.txt")"
bare_process_s="$(median <"$TMP/bare_process.txt")"
run_s="$(awk '{print $1}' "$TMP/run.txt" | median)"
rss_1h_gt_kB="$(awk '{print $2}' "$TMP/run.txt" | sort -g | tail -1)"
mb_1h="$(du -m "$TMP/long_1h.rawlog" | cut -f1)"
log "spinpdr run on the 1-hour rawlog without its ground truth"
rm "$TMP/long_1h_gt.txt"
read -r _ rss_1h_kB < <(timed_run long_1h)
[[ -z "$BASE" ]] || read -r _ base_rss_1h_kB < <(timed_run long_1h "$BASE")

if ((TEN_HOURS)); then
  log "simulating the 10-hour walk (160 laps)"
  "$BIN/spinpdr" sim "$SCENARIO" --out "$TMP/long_10h" --set route.laps=160 \
    --set route.length_m=43200 >/dev/null
  rm -f "$TMP"/long_1h*.rawlog "$TMP/long_10h_gt.txt"
  run_ini long_10h "$TMP/long_10h.rawlog"
  log "spinpdr run on the 10-hour rawlog"
  read -r run10_s rss_10h_kB < <(timed_run long_10h)
  [[ -z "$BASE" ]] || read -r base_run10_s base_rss_10h_kB < <(timed_run long_10h "$BASE")
  mb_10h="$(du -m "$TMP/long_10h.rawlog" | cut -f1)"
fi

log "bench_heading (Google Benchmark)"
"$BIN/bench_heading" --benchmark_format=csv --benchmark_min_time=0.5 2>/dev/null \
  | grep '^"heading/' >"$TMP/heading.csv"
if [[ -n "$BASE" ]]; then
  "$BASE/bench_heading" --benchmark_format=csv --benchmark_min_time=0.5 2>/dev/null \
    | grep '^"heading/' >"$TMP/base_heading.csv"
  # The baseline's figures side by side, one table row each.
  base_run_s="$(awk '{print $1}' "$TMP/base_run.txt" | median)"
  base_rss_1h_gt_kB="$(awk '{print $2}' "$TMP/base_run.txt" | sort -g | tail -1)"
  echo "| figure | this build | baseline | this / baseline |"
  echo "|---|---:|---:|---:|"
  awk -F, 'NR == FNR {gsub(/"/, "", $1); base[$1] = $4; next}
    {gsub(/"/, "", $1); n = $1; sub(/^heading\//, "", n);
     if ($1 in base) printf "| %s update() [ns/sample] | %.0f | %.0f | %.3f |\n", n, $4, base[$1], $4 / base[$1]}' \
    "$TMP/base_heading.csv" "$TMP/heading.csv"
  row() { awk -v n="$1" -v a="$2" -v b="$3" 'BEGIN {printf "| %s | %.2f | %.2f | %.3f |\n", n, a, b, a / b}'; }
  row "\`spinpdr run\`, 1-hour rawlog, median of $ROUNDS [s]" "$run_s" "$base_run_s"
  row "peak RSS, 1-hour rawlog [MB]" "$(awk -v k="$rss_1h_kB" 'BEGIN {print k / 1024}')" \
    "$(awk -v k="$base_rss_1h_kB" 'BEGIN {print k / 1024}')"
  row "peak RSS, 1-hour rawlog with its ground truth [MB]" \
    "$(awk -v k="$rss_1h_gt_kB" 'BEGIN {print k / 1024}')" \
    "$(awk -v k="$base_rss_1h_gt_kB" 'BEGIN {print k / 1024}')"
  if ((TEN_HOURS)); then
    row "\`spinpdr run\`, 10-hour rawlog [s]" "$run10_s" "$base_run10_s"
    row "peak RSS, 10-hour rawlog [MB]" "$(awk -v k="$rss_10h_kB" 'BEGIN {print k / 1024}')" \
      "$(awk -v k="$base_rss_10h_kB" 'BEGIN {print k / 1024}')"
  fi
  echo
fi

echo "| figure | value | goal |"
echo "|---|---:|---|"
awk -F, '{gsub(/"/, "", $1); sub(/^heading\//, "", $1);
  printf "| %s heading update() | %.0f samples/s (%.0f ns/sample) | |\n", $1, $7, $4}' \
  "$TMP/heading.csv"
awk -v b="$bare_s" -v p="$bare_process_s" -v r="$run_s" -v n="$samples_1h" -v mb="$mb_1h" \
  -v k="$ROUNDS" 'BEGIN {
  printf "| bare MRPT read loop, 1-hour rawlog (%d IMU objects, %d MB): the loop | %.2f s | |\n", n, mb, b
  printf "| the same loop as a whole process (loading MRPT included) | %.2f s | |\n", p
  printf "| `spinpdr run`, all 8 algorithms, same file, whole process | %.2f s | |\n", r
  printf "| run / the loop (median of %d rounds) | %.2f | <= 1.5 |\n", k, r / b
  printf "| run / the loop'"'"'s process, both timed alike (median of %d rounds) | %.2f | <= 1.5 |\n", k, r / p }'
awk -v a="$rss_1h_kB" -v g="$rss_1h_gt_kB" 'BEGIN {
  printf "| peak RSS, 1-hour rawlog | %.1f MB | <= 150 MB |\n", a / 1024
  printf "| peak RSS, 1-hour rawlog with its ground-truth track | %.1f MB | |\n", g / 1024 }'
if ((TEN_HOURS)); then
  awk -v a="$rss_1h_kB" -v b="$rss_10h_kB" -v s="$run10_s" -v mb="$mb_10h" 'BEGIN {
    printf "| peak RSS, 10-hour rawlog (%d MB; run %.1f s) | %.1f MB | <= 150 MB |\n", mb, s, b / 1024
    printf "| peak RSS 10 h / 1 h | %.2f | within 20 %% |\n", b / a }'
fi
