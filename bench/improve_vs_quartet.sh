#!/usr/bin/env bash
# Issue 16: certimesh stuff --improve beside Quartet's -o (Bridson and Doran's isosurface
# stuffing on the A15 tile, then its optimization pass), one run, the same model, a similar
# tetrahedron count. Quartet is not part of the project: build it from your own checkout
# (e.g. `git clone <quartet> /tmp/quartet && make -C /tmp/quartet release`) and pass the
# binary; nothing of it is committed.
#
# Usage: bench/improve_vs_quartet.sh QUARTET_BINARY [REPORT.md]
#   env CERTIMESH  the certimesh binary (default build/app/certimesh)
#       MODELS     default "sphere torus bunny00 fandisk"
#       GOAL       --improve-goal (default 30; max defaults to 180 - (32/15) goal, 116 at 30)
#       WORK       scratch directory (default a fresh mktemp -d)
#       SPHERE_H TORUS_H BUNNY_CELLS FANDISK_CELLS  sizes (defaults 0.065, 0.06, 70, 70:
#                  about 190 k, 200 k, 200 k, 200 k tetrahedra; Quartet -o takes minutes each)
#       PYTHON     a python3 with numpy (default /usr/bin/python3)
# Both run on one thread (Quartet is sequential): certimesh --threads 1.
#
# Per model: certimesh stuff row 2 at the spacing in the table below, --improve, --check-bounds
# (exit 1 if the improved mesh left the row's proven bounds); Quartet on the same surface
# (sphere and torus: a fine triangulation with its vertices on the surface; bunny00 and fandisk: the CGAL .off converted to .obj) at the dx that gives
# about our tetrahedron count (calibrated by one run at 2 dx), without and with -o. Angles of
# Quartet's meshes are computed here (numpy) with the same formula for every tet. Times are
# CPU seconds (user + system) of whole processes: "total" the command with improvement
# (Quartet -o; stuff --improve), "improvement" that minus the same command without it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
quartet=${1:?usage: bench/improve_vs_quartet.sh QUARTET_BINARY [REPORT.md]}
report=${2:-/dev/stdout}
certimesh=${CERTIMESH:-$root/build/app/certimesh}
models=${MODELS:-sphere torus bunny00 fandisk}
goal=${GOAL:-30}
work=${WORK:-$(mktemp -d)}
python=${PYTHON:-/usr/bin/python3}  # with numpy (Debian's python3-numpy)
mkdir -p "$work"
[ -x "$quartet" ] || { echo "improve_vs_quartet: $quartet is not an executable" >&2; exit 2; }
[ -x "$certimesh" ] || { echo "improve_vs_quartet: $certimesh missing (build certimesh first)" >&2; exit 2; }

data=$work/cgal-data
if [[ " $models " == *" bunny00 "* || " $models " == *" fandisk "* ]]; then
  tarball=/usr/share/doc/libcgal-dev/data.tar.gz
  [ -f "$tarball" ] || tarball=/usr/share/doc/libcgal-demo/data.tar.gz
  mkdir -p "$data"
  tar -xzf "$tarball" -C "$data" --wildcards '*/bunny00.off' '*/fandisk.off'
fi
off_of() { find "$data" -name "$1.off" | head -1; }

# OFF (polygons) to OBJ (triangle fans), for Quartet.
off_to_obj() {
  awk 'BEGIN { state = 0 }
       /^[ \t]*#/ || NF == 0 { next }
       state == 0 { if ($1 == "OFF" && NF >= 3) { nv = $2; nf = $3; state = 2 } else if ($1 == "OFF") state = 1; else { nv = $1; nf = $2; state = 2 }; next }
       state == 1 { nv = $1; nf = $2; state = 2; next }
       state == 2 && nv > 0 { print "v", $1, $2, $3; nv--; next }
       state == 2 && nf > 0 { for (i = 3; i <= $1; i++) print "f", $2 + 1, $(i) + 1, $(i + 1) + 1; nf--; next }' "$1" >"$2"
}

# A fine triangulation of the unit sphere (icosahedron subdivided 6 times, 81,920 triangles)
# or of torus(1, 0.4) (a 512 × 192 grid), vertices on the surface to rounding.
analytic_obj() {
  "$python" - "$1" "$2" <<'PY'
import sys, math
kind, out = sys.argv[1], open(sys.argv[2], "w")
if kind == "sphere":
    t = (1 + 5 ** 0.5) / 2
    V = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    F = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
         (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    V = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in V]
    for _ in range(6):
        mid, G = {}, []
        def m(a, b):
            k = (min(a, b), max(a, b))
            if k not in mid:
                p = [(V[a][i] + V[b][i]) / 2 for i in range(3)]
                n = math.sqrt(sum(x * x for x in p))
                V.append(tuple(x / n for x in p))
                mid[k] = len(V) - 1
            return mid[k]
        for a, b, c in F:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            G += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        F = G
else:
    R, r, nu, nv = 1.0, 0.4, 512, 192
    V = [((R + r * math.cos(2 * math.pi * j / nv)) * math.cos(2 * math.pi * i / nu), (R + r * math.cos(2 * math.pi * j / nv)) * math.sin(2 * math.pi * i / nu),
          r * math.sin(2 * math.pi * j / nv)) for i in range(nu) for j in range(nv)]
    idx = lambda i, j: (i % nu) * nv + (j % nv)
    F = []
    for i in range(nu):
        for j in range(nv):
            F += [(idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)), (idx(i, j), idx(i + 1, j + 1), idx(i, j + 1))]
for v in V: out.write("v %.17g %.17g %.17g\n" % v)
for f in F: out.write("f %d %d %d\n" % (f[0] + 1, f[1] + 1, f[2] + 1))
PY
}

# min max mean-of-tet-min dihedral (degrees), tetrahedra, volume of a Quartet .tet file.
tet_stats() {
  "$python" - "$1" <<'PY'
import sys, numpy as np
with open(sys.argv[1]) as f:
    _, nv, nt = f.readline().split()
    nv, nt = int(nv), int(nt)
    P = np.loadtxt(f, max_rows=nv)
    T = np.loadtxt(f, dtype=np.int64, max_rows=nt).reshape(-1, 4)
p = P[T]
faces = [(1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1)]
n = []
for a, b, c in faces:
    v = np.cross(p[:, b] - p[:, a], p[:, c] - p[:, a])
    n.append(v / np.linalg.norm(v, axis=1)[:, None])
# the dihedral angle at the edge shared by faces i and j
A = np.array([np.degrees(np.arccos(np.clip(-(n[i] * n[j]).sum(1), -1, 1))) for i in range(4) for j in range(i + 1, 4)]).T
vol = np.einsum('ij,ij->i', p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0])) / 6
print("%.2f %.2f %d %.6g %d" % (A.min(), A.max(), nt, abs(vol.sum()), int((vol * np.sign(vol.sum()) <= 0).sum())))
PY
}

# user + system CPU seconds of a command (the machine is shared: wall time is not the
# process's own); its stdout to $CPU_LOG.
cpu() { /usr/bin/time -f '%U %S' -o "$work/time.txt" "$@" >"${CPU_LOG:-/dev/null}"; awk '{print $1 + $2}' "$work/time.txt"; }
field() { "$python" -c "import json,sys; j=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

{
echo "# certimesh stuff --improve vs Quartet -o"
echo
echo "One run of \`bench/improve_vs_quartet.sh\` ($(date -u +%F), goal $goal°, one thread each, on $(nproc) cores shared with other jobs: timings are noisy, ratios are from the same run)."
echo
echo "| model | mesher | tetrahedra | min dihedral | max dihedral | volume | improvement CPU s | total CPU s |"
echo "|---|---|---:|---:|---:|---:|---:|---:|"
} >"$work/report.md"
summary=""

for m in $models; do
  fine=
  case $m in
    sphere) dom=(--shape sphere -H "${SPHERE_H:-0.065}"); fine=sphere ;;
    torus) dom=(--shape "torus(1,0.4)" -H "${TORUS_H:-0.06}"); fine=torus ;;
    bunny00) dom=(--surface "$(off_of bunny00)" --cells-across "${BUNNY_CELLS:-70}") ;;
    fandisk) dom=(--surface "$(off_of fandisk)" --cells-across "${FANDISK_CELLS:-70}") ;;
    *) echo "improve_vs_quartet: unknown model $m" >&2; exit 2 ;;
  esac
  # certimesh: stuff, then improve (one command), checking the row's bounds after; and the
  # same stuffing alone, whose CPU time is subtracted for the improvement's.
  ours_total=$(cpu "$certimesh" stuff "${dom[@]}" --alpha-row 2 --threads 1 --improve --improve-goal "$goal" --check-bounds -q --json "$work/$m.json")
  ours_stuff=$(cpu "$certimesh" stuff "${dom[@]}" --alpha-row 2 --threads 1 -q)
  # Quartet's input surface.
  if [ -n "$fine" ]; then
    analytic_obj "$fine" "$work/$m.obj"
  else
    off_to_obj "$(off_of "$m")" "$work/$m.obj"
  fi
  ours_tets=$(field "$work/$m.json" "j['tetrahedra']")
  # dx for about our count: Quartet's count scales as dx^-3; calibrate at a coarse dx.
  diag=$(field "$work/$m.json" "j['spacing']")
  dx0=$(echo "$diag * 1.6" | bc -l)
  "$quartet" "$work/$m.obj" "$dx0" "$work/q0_$m.tet" >"$work/q0_$m.log"
  n0=$(head -1 "$work/q0_$m.tet" | awk '{print $3}')
  dx=$("$python" -c "print($dx0 * ($n0 / $ours_tets) ** (1 / 3))")
  q_total0=$(CPU_LOG="$work/q_$m.log" cpu "$quartet" "$work/$m.obj" "$dx" "$work/q_$m.tet")
  q_total=$(CPU_LOG="$work/qo_$m.log" cpu "$quartet" "$work/$m.obj" "$dx" "$work/qo_$m.tet" -o)
  read -r q_min q_max q_n q_vol q_inv <<<"$(tet_stats "$work/q_$m.tet")"
  read -r qo_min qo_max qo_n qo_vol qo_inv <<<"$(tet_stats "$work/qo_$m.tet")"
  q_opt=$(echo "$q_total - $q_total0" | bc -l)
  ours_imp=$(echo "$ours_total - $ours_stuff" | bc -l)
  read -r b_min b_max b_n b_vol a_min a_max a_n a_vol imp_s <<<"$(field "$work/$m.json" "' '.join(str(x) for x in [j['improvement']['before']['mesh']['dihedral_deg']['min'], j['improvement']['before']['mesh']['dihedral_deg']['max'], j['improvement']['before']['mesh']['tetrahedra'], j['improvement']['before']['mesh']['volume'], j['dihedral_deg']['min'], j['dihedral_deg']['max'], j['tetrahedra'], j['volume'], j['improvement']['seconds']])")"
  q_gen=$q_total0
  {
    printf '| %s | certimesh stuff (row 2) | %d | %.2f | %.2f | %.6g | | |\n' "$m" "$b_n" "$b_min" "$b_max" "$b_vol"
    printf '| %s | certimesh stuff --improve | %d | %.2f | %.2f | %.6g | %.2f | %.2f |\n' "$m" "$a_n" "$a_min" "$a_max" "$a_vol" "$ours_imp" "$ours_total"
    printf '| %s | Quartet (dx %.4g) | %d | %.2f | %.2f | %.6g | | %.2f |\n' "$m" "$dx" "$q_n" "$q_min" "$q_max" "$q_vol" "$q_gen"
    printf '| %s | Quartet -o | %d | %.2f | %.2f | %.6g | %.2f | %.2f |\n' "$m" "$qo_n" "$qo_min" "$qo_max" "$qo_vol" "$q_opt" "$q_total"
  } >>"$work/report.md"
  summary+=$(printf '| %s | %.3f | %.3f | %.3f | %.3f | %+.3f%% | %d |' "$m" \
    "$(echo "$a_min / $qo_min" | bc -l)" "$(echo "(180 - $a_max) / (180 - $qo_max)" | bc -l)" \
    "$(echo "$ours_imp / $q_opt" | bc -l)" "$(echo "$ours_total / $q_total" | bc -l)" \
    "$(echo "100 * ($a_vol - $b_vol) / $b_vol" | bc -l)" "$qo_inv")$'\n'
done

{
  echo
  echo "Ratios (certimesh / Quartet -o; angles: > 1 is better for us; times: < 1 is faster for us). Volume change: ours, improved vs stuffed."
  echo
  echo "| model | min dihedral ratio | (180 − max) ratio | improvement time ratio | total time ratio | our volume change | Quartet -o non-positive tets |"
  echo "|---|---:|---:|---:|---:|---:|---:|"
  printf '%s' "$summary"
} >>"$work/report.md"
cat "$work/report.md" >"$report"
