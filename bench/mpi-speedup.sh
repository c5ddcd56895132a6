#!/usr/bin/env bash
# The speed-up of MPI ranks on the full Table 3.2 proof at 1e-5°, all measured in the same
# run: 2 ranks × 1 thread (each schedule) and 1 rank × 2 threads, against 1 rank × 1
# thread, and a plain process (no mpirun) for reference. The configurations take turns
# (the order rotates every repetition) so that a change of the machine's load hits them
# alike; each result is checked byte-identical (timings aside) to the first.
# Prints, per configuration, the median wall and CPU time and the median of the
# per-repetition speed-ups, with the load average seen before each run.
# Usage: bench/mpi-speedup.sh [CERTIMESH [REPEATS [EXTRA PROVE OPTIONS...]]]
#        (about 5 × 5 proofs; each takes 15-60 s on a shared 2-core machine)
set -euo pipefail
cli=$(realpath "${1:-build/app/certimesh}")
repeats=${2:-5}
shift $(($# > 2 ? 2 : $#))
extra=("$@")
mpirun=(mpirun --oversubscribe --allow-run-as-root)
export OMPI_MCA_btl_vader_single_copy_mechanism=none
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
names=(process 1x1 2x1-counter 2x1-master 1x2)
command_of() {
  case $1 in
    process) echo "$cli" ;;
    1x1) echo "${mpirun[*]} -np 1 $cli" ;;
    2x1-counter) echo "env CERTIMESH_MPI_SCHEDULE=counter ${mpirun[*]} -np 2 $cli" ;;
    2x1-master) echo "env CERTIMESH_MPI_SCHEDULE=master ${mpirun[*]} -np 2 $cli" ;;
    1x2) echo "${mpirun[*]} -np 1 $cli" ;;
  esac
}
threads_of() { case $1 in 1x2) echo 2 ;; *) echo 1 ;; esac; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
strip() { sed -E '/"seconds":/d' "$1"; }

echo "certimesh: $cli; $(nproc) cores; prove table-3.2 --tolerance 1e-5 ${extra[*]}; $repeats repetitions"
for ((r = 0; r < repeats; ++r)); do
  for ((k = 0; k < ${#names[@]}; ++k)); do
    name=${names[$(((k + r) % ${#names[@]}))]}
    load=$(cut -d' ' -f1 /proc/loadavg)
    TIMEFORMAT='%R %U %S'
    # shellcheck disable=SC2046
    { time $(command_of "$name") prove table-3.2 --tolerance 1e-5 --threads "$(threads_of "$name")" "${extra[@]}" \
        --json "$out/$name.json" >/dev/null 2>"$out/$name.err"; } 2>"$out/time" || { cat "$out/$name.err"; exit 1; }
    read -r wall user sys <"$out/time"
    cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN {print u + s}')
    echo "$name $wall $cpu $load" >>"$out/runs"
    printf '  repetition %d  %-12s wall %7.2f s  cpu %7.2f s  load %s\n' "$((r + 1))" "$name" "$wall" "$cpu" "$load"
    if [ -e "$out/first.json" ]; then
      cmp -s <(strip "$out/first.json") <(strip "$out/$name.json") || { echo "$name: the JSON differs from the first run's"; exit 1; }
    else
      cp "$out/$name.json" "$out/first.json"
    fi
  done
done
echo
echo "| configuration | median wall (s) | median CPU (s) | speed-up over 1x1 (median of repetitions) | load averages seen |"
echo "|---|---:|---:|---:|---|"
for name in "${names[@]}"; do
  walls=$(awk -v n="$name" '$1 == n {print $2}' "$out/runs")
  base=$(awk '$1 == "1x1" {print $2}' "$out/runs")
  ratios=$(paste <(echo "$base") <(echo "$walls") | awk '{printf "%.3f\n", $1 / $2}')
  printf '| %s | %.2f | %.2f | %.2f× | %s |\n' "$name" "$(echo "$walls" | median)" \
    "$(awk -v n="$name" '$1 == n {print $3}' "$out/runs" | median)" "$(echo "$ratios" | median)" \
    "$(awk -v n="$name" '$1 == n {printf "%s ", $4}' "$out/runs")"
done
echo "(every run's JSON identical to the first, timings aside)"
