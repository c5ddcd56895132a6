#!/usr/bin/env bash
# Whole-process timing of `certimesh stuff --surface` on CGAL's bunny00 (libcgal-demo's
# data tarball) at about 1 M tetrahedra, writing the mesh (-o out.vtu), on 1 and 2 threads
# (alternating, so both see the same machine), beside the cut-function share of the same
# run; prints the Markdown table of reports/inputs-benchmark.md, then the medians and the
# 1-thread / 2-thread wall-time ratio. The machine's load average is printed before and
# after: on a shared machine compare the CPU column (user + system) too.
# Usage: scripts/bench-inputs.sh [CERTIMESH_BINARY] [CELLS_ACROSS] [REPEATS]
set -euo pipefail
command -v /usr/bin/time >/dev/null || { echo "bench-inputs: needs /usr/bin/time (Debian package time)"; exit 1; }
bin=${1:-build/app/certimesh}
cells=${2:-119}
repeats=${3:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$work" data/meshes/bunny00.off
model="$work/data/meshes/bunny00.off"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| threads | run | wall s (whole process) | CPU s (user+sys) | stuff_uniform s | cut function s | cut-function share of wall | tetrahedra | dihedral ° |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for run in $(seq 1 "$repeats"); do
  for threads in 1 2; do
    /usr/bin/time -f "%e %U %S" -o "$work/time" \
      "$bin" stuff --surface "$model" --cells-across "$cells" --alpha-row 3 --threads "$threads" --check-bounds -q \
      --json "$work/s.json" -o "$work/out.vtu"
    python3 - "$work/s.json" "$work/time" "$threads" "$run" "$work/walls" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); wall, user, system = map(float, open(sys.argv[2]).read().split()[-3:])
s = j["seconds"]
print(f"| {sys.argv[3]} | {sys.argv[4]} | {wall:.2f} | {user + system:.2f} | {s['total']:.2f} | {s['cut_function']:.2f} | {s['cut_function']/wall:.0%} | "
      f"{j['tetrahedra']:,} | {j['dihedral_deg']['min']:.2f} .. {j['dihedral_deg']['max']:.2f} |")
open(sys.argv[5], "a").write(f"{sys.argv[3]} {wall} {user + system}\n")
PY
  done
done
echo
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$work/walls" <<'PY'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]
wall = {t: [float(w) for k, w, _ in rows if k == t] for t in ("1", "2")}
cpu = {t: [float(c) for k, _, c in rows if k == t] for t in ("1", "2")}
for t in ("1", "2"):
    print(f"{t} thread{'s' if t == '2' else ''}: wall median {statistics.median(wall[t]):.2f} s (best {min(wall[t]):.2f}), "
          f"CPU median {statistics.median(cpu[t]):.2f} s")
print(f"ratio 1-thread / 2-thread wall (medians): {statistics.median(wall['1']) / statistics.median(wall['2']):.2f}")
PY
