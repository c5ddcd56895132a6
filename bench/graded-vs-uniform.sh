#!/usr/bin/env bash
# Whole-process time of graded against uniform `certimesh stuff`, in paired runs (REPEATS
# pairs, one thread, the order alternating: uniform first in odd pairs, graded first in
# even ones, so neither mesher always runs after the other): the unit sphere at H = 2/80 (row 2) and CGAL's
# bunny00 from its surface at 200 cells across (row 3). Prints per run the wall and CPU
# (user + sys) seconds, the tetrahedra and the meshing rate (the meshing phase as the mesher
# times it, wall clock), then the medians and the graded/uniform ratios of the medians.
# On a shared machine wall time follows the load; CPU time much less: both are printed,
# with the load average before and after. `--threads 1` holds for the whole process
# (the quality pass that --check-bounds reads included: before, that pass ran on every
# hardware thread, two thirds of the uniform run's CPU, so the uniform's wall time rose and
# fell with whatever else held the second core).
# Usage: bench/graded-vs-uniform.sh [CERTIMESH_BINARY] [REPEATS]
set -euo pipefail
command -v /usr/bin/time >/dev/null || { echo "graded-vs-uniform: needs /usr/bin/time (Debian package time)"; exit 1; }
bin=$(realpath "${1:-build/app/certimesh}")
repeats=${2:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$work" data/meshes/bunny00.off
bunny="$work/data/meshes/bunny00.off"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for input in "sphere|--shape sphere --spacing 0.025 --alpha-row 2" "bunny00|--surface $bunny --cells-across 200 --alpha-row 3"; do
  name=${input%%|*}
  args=${input#*|}
  : >"$work/runs"
  for run in $(seq 1 "$repeats"); do
    order="uniform graded"
    [ $((run % 2)) -eq 0 ] && order="graded uniform"
    for mesher in $order; do
      flag=""
      [ "$mesher" = graded ] && flag="--graded"
      /usr/bin/time -f "%e %U %S" -o "$work/time" "$bin" stuff $args $flag --threads 1 --check-bounds -q --json "$work/s.json"
      python3 - "$work/s.json" "$work/time" "$mesher" >>"$work/runs" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); wall, user, system = map(float, open(sys.argv[2]).read().split()[-3:])
print(json.dumps({"mesher": sys.argv[3], "wall": wall, "cpu": user + system, "tets": j["tetrahedra"], "meshing": j["seconds"]["meshing"]}))
PY
    done
  done
  python3 - "$work/runs" "$name" <<'PY'
import json, statistics, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
print(f"\n{sys.argv[2]}\n| mesher | wall s | CPU s | tetrahedra | meshing s | meshing tets/ms |\n|---|---:|---:|---:|---:|---:|")
for r in runs:
    print(f"| {r['mesher']} | {r['wall']:.2f} | {r['cpu']:.2f} | {r['tets']:,} | {r['meshing']:.3f} | {r['tets'] / r['meshing'] / 1000:,.0f} |")
med = {m: {k: statistics.median(r[k] for r in runs if r["mesher"] == m) for k in ("wall", "cpu", "meshing")} for m in ("uniform", "graded")}
tets = {m: next(r["tets"] for r in runs if r["mesher"] == m) for m in ("uniform", "graded")}
for m in ("uniform", "graded"):
    print(f"median {m}: wall {med[m]['wall']:.2f} s, CPU {med[m]['cpu']:.2f} s, meshing {tets[m] / med[m]['meshing'] / 1000:,.0f} tets/ms")
print(f"graded/uniform: wall {med['graded']['wall'] / med['uniform']['wall']:.2f}x, CPU {med['graded']['cpu'] / med['uniform']['cpu']:.2f}x, "
      f"{tets['uniform'] / tets['graded']:.1f}x fewer tetrahedra")
PY
done
echo
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
