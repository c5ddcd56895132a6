#!/usr/bin/env bash
# The Table 3.2 proofs write the same JSON, timings aside, for one process, 2 MPI ranks ×
# 1 thread (both schedules) and 1 process × 2 threads, and so does the graded proof for one
# process and 2 ranks; the terminal summary is printed once. Run by CTest (label mpi).
# Usage: tests/mpi_table32_identical.sh CERTIMESH MPIEXEC [MPIEXEC FLAGS...]
set -euo pipefail
cli=$1
shift
mpirun=("$@")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/mpi_runs.sh"
status=0
for proof in "table-3.2 --rows 13" "table-3.2-graded --rows 13"; do
  # shellcheck disable=SC2086
  set -- $proof
  run one "$cli" prove "$@" --threads 1
  run ranks "${mpirun[@]}" -np 2 "$cli" prove "$@" --threads 1
  variants=(ranks)
  if [ "$1" = table-3.2 ]; then
    CERTIMESH_MPI_SCHEDULE=master run master "${mpirun[@]}" -np 2 "$cli" prove "$@" --threads 1
    run threads "$cli" prove "$@" --threads 2
    variants+=(master threads)
  fi
  for v in one "${variants[@]}"; do sed -E '/"seconds":/d' "$out/$v.json" >"$out/$v.stripped"; done
  same_as_one "prove $proof" stripped "${variants[@]}"
  printed_once "prove $proof" '^Table 3.2' summaries
done
exit $status
