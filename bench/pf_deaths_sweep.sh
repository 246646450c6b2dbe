#!/usr/bin/env bash
# bench/pf_deaths_sweep.sh KEEP_DIR [--set key=value]...
#
# pf_deaths on the ten known-start runs that `pf_study --scenario
# config_ini/scenarios/building_walk.ini --noise defaults --keep KEEP_DIR` left in KEEP_DIR, one
# line over seeds 1-10 per max_step_m of 0, 1.2, 1.5, 2 and 3 (docs/particle-filter.md, "A
# building walk through wings and rooms"): re-seeds, how many of them sit at or within two
# steps after a PDR step over 1.5 m, the weight killed a step and its share at unknown cells,
# the RMS of the printed steps' errors; and the PDR's steps over 5 m. Extra --set pairs go to
# every run. Needs build/bin/pf_deaths (or SPINPDR_BUILD_DIR).
set -euo pipefail
keep=$1
shift
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${SPINPDR_BUILD_DIR:-$here/build}/bin/pf_deaths
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for m in 0 1.2 1.5 2 3; do
  for s in 1 2 3 4 5 6 7 8 9 10; do
    "$bin" "$here/share/maps/malaga-cs-fac-building.yaml" "$keep/pose/office$s/track_spincal.txt" \
      "$keep/office${s}_gt.txt" 14.5 -18.5 --particles 2000 --seed "$s" --set "max_step_m=$m" "$@" \
      >"$out/pd_${m}_$s.txt"
  done
done
python3 - "$out" <<'PY'
import re, sys
out = sys.argv[1]
def load(m, s): return open(f"{out}/pd_{m}_{s}.txt").read()
long5 = []
for m in ["0", "1.2", "1.5", "2", "3"]:
    res, near, kill, unk, rms = [], 0, [], [], []
    for s in range(1, 11):
        t = load(m, s)
        r = re.search(r"reseeds: (\d+), at step[^:]*:(.*)", t)
        res.append(int(r.group(1)))
        near += sum(1 for g in re.findall(r"\d+ \((\d+|-)\)", r.group(2)) if g != "-" and int(g) <= 2)
        k = re.search(r"shadow\): ([\d.]+); of it at unknown cells ([\d.]+)", t)
        kill.append(float(k.group(1)))
        unk.append(float(k.group(2)))
        errs = [float(l.split()[3]) for l in t.splitlines() if l and l[0].isdigit()]
        rms.append((sum(e * e for e in errs) / len(errs)) ** 0.5)
        if m == "0":
            pl = re.search(r"length\):(.*)", t).group(1)
            long5 += [float(v) for _, v in re.findall(r" (\d+): ([\d.]+)", pl) if float(v) > 5]
    print(f"max_step_m={m}: re-seeds {sum(res)} ({min(res)}-{max(res)} a seed), {near} of them at or "
          f"within 2 steps after a PDR step over 1.5 m; weight killed a step {min(kill):.3f}-"
          f"{max(kill):.3f}, of it at unknown cells {100 * min(unk):.0f}-{100 * max(unk):.0f} %; "
          f"RMS error of the printed steps {min(rms):.2f}-{max(rms):.2f} m")
print(f"PDR steps over 5 m on seeds 1-10: {len(long5)}, {min(long5):.1f}-{max(long5):.1f} m")
PY
