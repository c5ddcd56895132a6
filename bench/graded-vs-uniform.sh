#!/usr/bin/env bash
# Whole-process time of graded against uniform `certimesh stuff`, in paired runs (REPEATS
# pairs, one thread, the order alternating: uniform first in odd pairs, graded first in
# even ones, so neither mesher always runs after the other): the unit sphere at H = 2/80 (row 2) and CGAL's
# bunny00 from its surface at 200 cells across (row 3). Prints per run the wall and CPU
# (user + sys) seconds, the tetrahedra and the meshing rate (the meshing phase as the mesher
# times it: its wall clock, and its process CPU time, the JSON's cpu_seconds.meshing), then
# the medians and the graded/uniform ratios of the medians. The rate by CPU time is the one to
# read on a loaded machine: the wall time of a 0.2–0.4 s phase there follows the load
# (idle runs gave graded rates 1,812–2,315 tets/ms by wall clock for one build).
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
print(json.dumps({"mesher": sys.argv[3], "wall": wall, "cpu": user + system, "tets": j["tetrahedra"], "meshing": j["seconds"]["meshing"],
                  "meshing_cpu": j.get("cpu_seconds", {}).get("meshing")}))
PY
    done
  done
  python3 - "$work/runs" "$name" <<'PY'
import json, statistics, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
# A binary without cpu_seconds (before it existed) prints "-" for the CPU rate.
has_cpu = all(r["meshing_cpu"] is not None for r in runs)
rate = lambda tets, s: f"{tets / s / 1000:,.0f}" if s else "-"
print(f"\n{sys.argv[2]}\n| mesher | wall s | CPU s | tetrahedra | meshing s (wall) | meshing s (CPU) | meshing tets/ms (wall) | meshing tets/ms (CPU) |\n|---|---:|---:|---:|---:|---:|---:|---:|")
for r in runs:
    cpu = f"{r['meshing_cpu']:.3f}" if r["meshing_cpu"] is not None else "-"
    print(f"| {r['mesher']} | {r['wall']:.2f} | {r['cpu']:.2f} | {r['tets']:,} | {r['meshing']:.3f} | {cpu} | {rate(r['tets'], r['meshing'])} | {rate(r['tets'], r['meshing_cpu'])} |")
keys = ("wall", "cpu", "meshing") + (("meshing_cpu",) if has_cpu else ())
med = {m: {k: statistics.median(r[k] for r in runs if r["mesher"] == m) for k in keys} for m in ("uniform", "graded")}
tets = {m: next(r["tets"] for r in runs if r["mesher"] == m) for m in ("uniform", "graded")}
for m in ("uniform", "graded"):
    print(f"median {m}: wall {med[m]['wall']:.2f} s, CPU {med[m]['cpu']:.2f} s, meshing {rate(tets[m], med[m]['meshing'])} tets/ms wall, "
          f"{rate(tets[m], med[m].get('meshing_cpu'))} tets/ms CPU")
print(f"graded/uniform: wall {med['graded']['wall'] / med['uniform']['wall']:.2f}x, CPU {med['graded']['cpu'] / med['uniform']['cpu']:.2f}x, "
      f"{tets['uniform'] / tets['graded']:.1f}x fewer tetrahedra")
PY
done
echo
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
