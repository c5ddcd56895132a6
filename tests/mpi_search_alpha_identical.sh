#!/usr/bin/env bash
# certimesh search-alpha writes the same JSON, byte for byte, for one process, 2 MPI ranks ×
# 1 thread (both schedules) and 1 process × 2 threads: the regime's unsafe-corner test, the α
# boxes' screens and the final points are shared over the ranks, and the budget is in proofs
# (a budget in seconds would make how far the search gets depend on the machine). The region
# (about 8 s of CPU a run) holds safe and unsafe α (--safe) and a constraint, so that every
# kind of box decision is taken: screened boxes (split after their screen), boxes split by
# their witnesses alone, boxes closed, boxes discarded as unsafe, a feasible (safe) α, and
# more than one final point (under mpirun a round of their own, one point per rank); the
# test fails if any of them is missing, and if a shared phase did not run as a round of
# both ranks (CERTIMESH_MPI_STATS). The report is printed once. Run by CTest (label mpi).
# Usage: tests/mpi_search_alpha_identical.sh CERTIMESH MPIEXEC [MPIEXEC FLAGS...]
set -euo pipefail
cli=$1
shift
mpirun=("$@")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
search=(search-alpha --objective min_dihedral --safe --constraint 'max_plane<=160' --box 0.23,0.27,0.39,0.43 --budget 2)
source "$(dirname "${BASH_SOURCE[0]}")/mpi_runs.sh"
run one "$cli" "${search[@]}" --threads 1
CERTIMESH_MPI_STATS=1 run ranks "${mpirun[@]}" -np 2 "$cli" "${search[@]}" --threads 1
CERTIMESH_MPI_SCHEDULE=master CERTIMESH_MPI_STATS=1 run master "${mpirun[@]}" -np 2 "$cli" "${search[@]}" --threads 1
run threads "$cli" "${search[@]}" --threads 2
status=0
grep -q '"found": true' "$out/one.json" || { echo "search-alpha: no feasible α found (the test region should hold one)"; status=1; }
# The decisions (the same in every run once the JSON is): each kind at least once.
grep '^- [0-9]* screens' "$out/one.out" | sed 's/^- /search-alpha decisions: /'
count() { sed -nE "s/^ *\"$1\": ([0-9]+),?$/\1/p" "$out/one.json" | head -1; }
for kind in screens witness_splits closed_boxes unsafe_boxes; do
  [ "$(count "$kind")" -gt 0 ] || { echo "search-alpha: no $kind in the test's search"; status=1; }
done
[ "$(count point_proofs)" -gt 1 ] || { echo "search-alpha: fewer than 2 final points (their round needs 2)"; status=1; }
# The shared phases ran as rounds of both ranks, under both schedules.
for run_name in ranks master; do
  for label in 'α search: unsafe corners' 'α search: screens' 'α search: final points'; do
    for rank in 0 1; do
      line=$(grep -F "(rank $rank of 2) round '$label'" "$out/$run_name.err" || true)
      if [ -z "$line" ]; then
        echo "search-alpha ($run_name): rank $rank did not take part in a round '$label'"
        status=1
      elif [ "$run_name" = ranks ]; then
        echo "search-alpha: ${line#certimesh }"
      fi
    done
  done
done
same_as_one search-alpha json ranks master threads
printed_once search-alpha '^search-alpha:' reports
exit $status
