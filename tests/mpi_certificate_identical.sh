#!/usr/bin/env bash
# The certificate of a Table 3.2 proof is the same bytes for one process and 2 MPI ranks ×
# 1 thread (the leaves of each subproblem's branch and bound, computed on whichever rank,
# reach the writer in index order; the root alone writes), and certimesh-check accepts it.
# The certificate's Meta section holds no timing, so the files are compared whole.
# Run by CTest (label mpi).
# Usage: tests/mpi_certificate_identical.sh CERTIMESH CERTIMESH-CHECK MPIEXEC [MPIEXEC FLAGS...]
set -euo pipefail
cli=$1
check=$2
shift 2
mpirun=("$@")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
certificates=1
source "$(dirname "${BASH_SOURCE[0]}")/mpi_runs.sh"
run one "$cli" prove table-3.2 --rows 13 --threads 1
run ranks "${mpirun[@]}" -np 2 "$cli" prove table-3.2 --rows 13 --threads 1
status=0
same_as_one certificate cert ranks
printed_once certificate '^certificate:' announcements
if "$check" "$out/ranks.cert" --threads 2 >"$out/check.out" 2>&1; then
  echo "certimesh-check accepts the 2-rank certificate"
else
  echo "certimesh-check REJECTS the 2-rank certificate:"
  tail -5 "$out/check.out"
  status=1
fi
exit $status
