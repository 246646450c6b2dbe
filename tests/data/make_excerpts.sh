#!/bin/sh
# Regenerates the excerpts in this folder from the shared recordings (see README.md).
# Usage: tests/data/make_excerpts.sh [DATASETS_DIR]   (default: ../shared/datasets)
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
D=${1:-$HERE/../../../shared/datasets}

# Xsens chest walk: the header and the first 200 samples (standing still, then the first step).
head -n 201 "$D/xsens-chest/k_calibration_test1.txt" > "$HERE/xsens_k_calibration_test1_head.txt"

# Oxford hand-held walk: 300 samples from the middle of the walk, ground-truth step count 16 to 21.
sed -n '1001,1300p' "$D/oxford-steps/user1_hand_1506421989895.csv" > "$HERE/oxford_hand_excerpt.csv"

# Fusion AHRS: the header and the first 200 samples.
head -n 201 "$D/fusion-ahrs/sensor_data.csv" > "$HERE/fusion_ahrs_head.csv"

# IPIN logfiles: the header comments, then three (two) windows of AppTimestamp: around the
# first two POSI records and, for the A5 phone, an ACCE dropout of 40 ms at 73.90 s.
ipin_windows() {  # file windows...
  f=$1; shift
  awk -F';' -v w="$*" 'BEGIN { n = split(w, a, " ") }
    /^%/ || NF < 2 { print; next }
    { for (i = 1; i < n; i += 2) if ($2 >= a[i] && $2 <= a[i + 1]) { print; next } }' "$f"
}
ipin_windows "$D/ipin2023-t3/IPIN2023_T3_TrainingTrial01_repetition01.txt" \
  61.30 61.60 67.90 68.20 73.80 74.10 > "$HERE/ipin_a5_trial01_excerpt.txt"
ipin_windows "$D/ipin2023-t3/IPIN2023_T3_TrainingTrial21_repetition01.txt" \
  60.95 61.25 65.85 66.10 > "$HERE/ipin_s7_trial21_excerpt.txt"

# IPIN walk over two floors by stairs: the header comments, every PRES and POSI record (the
# barometer and the floors of the whole walk) and the other records of its first 0.3 s, so
# that it imports.
awk -F';' '/^%/ || NF < 2 { print; next } $1 == "PRES" || $1 == "POSI" || $2 <= 0.30 { print }' \
  "$D/ipin2023-t3-floors/IPIN2023_T3_TrainingTrial52_repetition01.txt" \
  > "$HERE/ipin_s7_trial52_floors_excerpt.txt"
