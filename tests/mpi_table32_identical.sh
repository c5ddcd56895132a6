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
run() {  # run NAME COMMAND...: the JSON in $out/NAME.json
  local name=$1
  shift
  if ! "$@" --json "$out/$name.json" >"$out/$name.out" 2>"$out/$name.err"; then
    echo "FAILED: $*"
    cat "$out/$name.err"
    exit 1
  fi
}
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
  sed -E '/"seconds":/d' "$out/one.json" >"$out/one.stripped"
  for v in "${variants[@]}"; do
    sed -E '/"seconds":/d' "$out/$v.json" >"$out/$v.stripped"
    if cmp -s "$out/one.stripped" "$out/$v.stripped"; then
      echo "prove $proof: $v identical to one process"
    else
      echo "prove $proof: $v DIFFERS from one process:"
      diff "$out/one.stripped" "$out/$v.stripped" | head -20
      status=1
    fi
  done
  summaries=$(grep -c '^Table 3.2' "$out/ranks.out" || true)
  if [ "$summaries" != 1 ]; then
    echo "prove $proof: 2 ranks printed $summaries summaries, not 1"
    status=1
  fi
done
exit $status
