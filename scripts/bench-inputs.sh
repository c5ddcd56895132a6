#!/usr/bin/env bash
# Whole-process timing of `certimesh stuff --surface` on CGAL's bunny00 (libcgal-demo's
# data tarball) at about 1 M tetrahedra, on 1 and 2 threads, beside the cut-function share
# of the same run; prints the Markdown table of reports/inputs-benchmark.md.
# Usage: scripts/bench-inputs.sh [CERTIMESH_BINARY] [CELLS_ACROSS] [REPEATS]
set -euo pipefail
command -v /usr/bin/time >/dev/null || { echo "bench-inputs: needs /usr/bin/time (Debian package time)"; exit 1; }
bin=${1:-build/app/certimesh}
cells=${2:-117}
repeats=${3:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$work" data/meshes/bunny00.off
model="$work/data/meshes/bunny00.off"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| threads | run | wall s (whole process) | CPU s (user+sys) | stuff_uniform s | cut function s | cut-function share of wall | tetrahedra | dihedral ° |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for threads in 1 2; do
  for run in $(seq 1 "$repeats"); do
    /usr/bin/time -f "%e %U %S" -o "$work/time" \
      "$bin" stuff --surface "$model" --cells-across "$cells" --alpha-row 3 --threads "$threads" --check-bounds -q --json "$work/s.json"
    python3 - "$work/s.json" "$work/time" "$threads" "$run" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); wall, user, system = map(float, open(sys.argv[2]).read().split()[-3:])
s = j["seconds"]
print(f"| {sys.argv[3]} | {sys.argv[4]} | {wall:.2f} | {user + system:.2f} | {s['total']:.2f} | {s['cut_function']:.2f} | {s['cut_function']/wall:.0%} | "
      f"{j['tetrahedra']:,} | {j['dihedral_deg']['min']:.2f} .. {j['dihedral_deg']['max']:.2f} |")
PY
  done
done
