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
run() {  # run NAME COMMAND...: the JSON in $out/NAME.json
  local name=$1
  shift
  if ! "$@" --json "$out/$name.json" >"$out/$name.out" 2>"$out/$name.err"; then
    echo "FAILED: $*"
    cat "$out/$name.err"
    exit 1
  fi
}
run one "$cli" "${search[@]}" --threads 1
run ranks "${mpirun[@]}" -np 2 "$cli" "${search[@]}" --threads 1
CERTIMESH_MPI_SCHEDULE=master run master "${mpirun[@]}" -np 2 "$cli" "${search[@]}" --threads 1
run threads "$cli" "${search[@]}" --threads 2
status=0
grep -q '"found": true' "$out/one.json" || { echo "search-alpha: no feasible α found (the test region should hold one)"; status=1; }
for v in ranks master threads; do
  if cmp -s "$out/one.json" "$out/$v.json"; then
    echo "search-alpha: $v identical to one process"
  else
    echo "search-alpha: $v DIFFERS from one process:"
    diff "$out/one.json" "$out/$v.json" | head -20
    status=1
  fi
done
reports=$(grep -c '^search-alpha:' "$out/ranks.out" || true)
if [ "$reports" != 1 ]; then
  echo "search-alpha: 2 ranks printed $reports reports, not 1"
  status=1
fi
exit $status
