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
run() {  # run NAME COMMAND...: the certificate in $out/NAME.cert
  local name=$1
  shift
  if ! "$@" --certificate "$out/$name.cert" --json "$out/$name.json" >"$out/$name.out" 2>"$out/$name.err"; then
    echo "FAILED: $*"
    cat "$out/$name.err"
    exit 1
  fi
}
run one "$cli" prove table-3.2 --rows 13 --threads 1
run ranks "${mpirun[@]}" -np 2 "$cli" prove table-3.2 --rows 13 --threads 1
status=0
if cmp -s "$out/one.cert" "$out/ranks.cert"; then
  echo "certificate: 2 ranks identical to one process ($(stat -c %s "$out/one.cert") bytes)"
else
  echo "certificate: 2 ranks DIFFER from one process: $(cmp "$out/one.cert" "$out/ranks.cert" || true)"
  status=1
fi
lines=$(grep -c '^certificate:' "$out/ranks.out" || true)
if [ "$lines" != 1 ]; then
  echo "certificate: 2 ranks announced it $lines times, not once"
  status=1
fi
if "$check" "$out/ranks.cert" --threads 2 >"$out/check.out" 2>&1; then
  echo "certimesh-check accepts the 2-rank certificate"
else
  echo "certimesh-check REJECTS the 2-rank certificate:"
  tail -5 "$out/check.out"
  status=1
fi
exit $status
