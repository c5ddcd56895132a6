#!/usr/bin/env bash
# certimesh search-alpha writes the same JSON, byte for byte, for one process, 2 MPI ranks ×
# 1 thread (both schedules) and 1 process × 2 threads: the α boxes' screens and the final
# points' subproblems are shared over the ranks, and the budget is in proofs (a budget in
# seconds would make how far the search gets depend on the machine). The region holds safe
# and unsafe α (--safe) and a constraint, so that every kind of box decision is taken.
# The report is printed once. Run by CTest (label mpi).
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
run ranks "${mpirun[@]}" -np 2 "$cli" "${search[@]}" --threads 1
CERTIMESH_MPI_SCHEDULE=master run master "${mpirun[@]}" -np 2 "$cli" "${search[@]}" --threads 1
run threads "$cli" "${search[@]}" --threads 2
status=0
grep -q '"found": true' "$out/one.json" || { echo "search-alpha: no feasible α found (the test region should hold one)"; status=1; }
same_as_one search-alpha json ranks master threads
printed_once search-alpha '^search-alpha:' reports
exit $status
