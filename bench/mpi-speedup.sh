#!/usr/bin/env bash
# The speed-up of 2 MPI ranks over 1 rank, measured in the same run, on two workloads:
#   prove    the full Table 3.2 proof at 1e-5° (prove table-3.2 --tolerance 1e-5)
#   search   an α search with a budget in proofs (search-alpha ... --budget N: the same
#            boxes, screens and point proofs whatever the rank count; a budget in seconds
#            would measure how far it got, not how fast)
# Configurations (RANKSxTHREADS, under mpirun): 1x1, 2x1 and 1x2 (one rank, 2 threads: the
# same 2 cores without MPI's exchange) by default; MPI_SPEEDUP_CONFIGS may add 2x1-master
# (CERTIMESH_MPI_SCHEDULE=master) and process (no mpirun). Each rank prints its rounds, time
# computing and meeting (waiting and exchanging) and CPU (CERTIMESH_MPI_STATS), shown per run. Runs alternate: every repetition runs each workload under each
# configuration, the order rotating, so that a change of the machine's load hits them
# alike. Every run's JSON is checked identical to the first of its workload (timings
# aside). Prints each run (wall, CPU of the whole job, load average before it), then per
# workload and configuration the medians, the median of the per-repetition speed-ups over
# 1x1 (wall time of the same repetition) and the median of the per-repetition CPU ratios to
# 1x1 (the whole job's CPU: what sharing costs in extra work; 1.00× is none).
# Usage: bench/mpi-speedup.sh [CERTIMESH [REPEATS]]   (REPEATS ≥ 2, default 3; WORKLOADS=prove
#        or search runs one of the two; MPI_SPEEDUP_SEARCH_BUDGET=N the search's budget, default 45; on a shared 2-core machine a repetition takes 2-4 min)
set -euo pipefail
cli=$(realpath "${1:-build/app/certimesh}")
repeats=${2:-3}
read -r -a names <<<"${MPI_SPEEDUP_CONFIGS:-1x1 2x1 1x2}"
read -r -a workloads <<<"${WORKLOADS:-prove search}"
mpirun=(mpirun --oversubscribe --allow-run-as-root)
cap=(prlimit --as=6000000000 --)  # every process under a 6 GB address-space cap (the machine is shared)
export OMPI_MCA_btl_vader_single_copy_mechanism=none
export CERTIMESH_MPI_STATS=1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
command_of() {
  case $1 in
    process) echo "${cap[*]} $cli" ;;
    1x1) echo "${cap[*]} ${mpirun[*]} -np 1 $cli" ;;
    # Open MPI binds each of up to 2 ranks to one core: one rank's 2 threads would share it.
    1x2) echo "${cap[*]} ${mpirun[*]} --bind-to none -np 1 $cli" ;;
    2x1) echo "env CERTIMESH_MPI_SCHEDULE=counter ${cap[*]} ${mpirun[*]} -np 2 $cli" ;;
    2x1-master) echo "env CERTIMESH_MPI_SCHEDULE=master ${cap[*]} ${mpirun[*]} -np 2 $cli" ;;
    *) echo "unknown configuration $1" >&2; exit 2 ;;
  esac
}
threads_of() { case $1 in 1x2) echo 2 ;; *) echo 1 ;; esac; }
# Row 5's setting (safe, ordered warping) over its α ± 0.01: a budget of 45 proofs (batches of
# 1, 4 and then five of 8 boxes: 45 screens, so that after the first two batches every round
# holds 4 screens per rank), then the 3 best centres proven at 1e-5° (under mpirun each
# whole on one rank, the three one round). At a budget of 8 (13 screens in batches of 1, 4, 8) a rank was idle
# for a third of the screening rounds and the final proofs dominated.
search_args=(search-alpha --objective min_dihedral --safe --ordered-warping --box 0.23999,0.25999,0.41978,0.43978 --budget "${MPI_SPEEDUP_SEARCH_BUDGET:-45}")
args_of() {
  case $1 in
    prove) echo "prove table-3.2 --tolerance 1e-5" ;;
    search) echo "${search_args[*]}" ;;
  esac
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
strip() { sed -E '/"seconds":/d' "$1"; }

echo "certimesh: $cli; $(nproc) cores; $repeats repetitions of: ${workloads[*]} under ${names[*]}"
for w in "${workloads[@]}"; do echo "  $w: certimesh $(args_of "$w")"; done
for ((r = 0; r < repeats; ++r)); do
  for w in "${workloads[@]}"; do
    for ((k = 0; k < ${#names[@]}; ++k)); do
      name=${names[$(((k + r) % ${#names[@]}))]}
      load=$(cut -d' ' -f1 /proc/loadavg)
      TIMEFORMAT='%R %U %S'
      # shellcheck disable=SC2046
      { time $(command_of "$name") $(args_of "$w") --threads "$(threads_of "$name")" \
          --json "$out/$w-$name.json" >/dev/null 2>"$out/$w-$name.err"; } 2>"$out/time" || { cat "$out/$w-$name.err"; exit 1; }
      read -r wall user sys <"$out/time"
      cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN {print u + s}')
      echo "$w $name $wall $cpu $load" >>"$out/runs"
      printf '  repetition %d  %-6s %-10s wall %7.2f s  cpu %7.2f s  load %s\n' "$((r + 1))" "$w" "$name" "$wall" "$cpu" "$load"
      sed -nE 's/^certimesh \(rank ([0-9]+) of ([0-9]+), [a-z]+ schedule\): (.*)$/      rank \1 of \2: \3/p' "$out/$w-$name.err"
      if [ -e "$out/$w-first.json" ]; then
        cmp -s <(strip "$out/$w-first.json") <(strip "$out/$w-$name.json") || { echo "$w $name: the JSON differs from the first run's"; exit 1; }
      else
        cp "$out/$w-$name.json" "$out/$w-first.json"
      fi
    done
  done
done
echo
echo "| workload | configuration | median wall (s) | median CPU (s) | speed-up over 1x1 (median of repetitions) | CPU over 1x1 (median of repetitions) | load averages seen |"
echo "|---|---|---:|---:|---:|---:|---|"
for w in "${workloads[@]}"; do
  base=$(awk -v w="$w" '$1 == w && $2 == "1x1" {print $3}' "$out/runs")
  base_cpu=$(awk -v w="$w" '$1 == w && $2 == "1x1" {print $4}' "$out/runs")
  for name in "${names[@]}"; do
    walls=$(awk -v w="$w" -v n="$name" '$1 == w && $2 == n {print $3}' "$out/runs")
    cpus=$(awk -v w="$w" -v n="$name" '$1 == w && $2 == n {print $4}' "$out/runs")
    ratios=$(paste <(echo "$base") <(echo "$walls") | awk '{printf "%.3f\n", $1 / $2}')
    cpu_ratios=$(paste <(echo "$cpus") <(echo "$base_cpu") | awk '{printf "%.3f\n", $1 / $2}')
    printf '| %s | %s | %.2f | %.2f | %.2f× | %.2f× | %s |\n' "$w" "$name" "$(echo "$walls" | median)" \
      "$(echo "$cpus" | median)" "$(echo "$ratios" | median)" "$(echo "$cpu_ratios" | median)" \
      "$(awk -v w="$w" -v n="$name" '$1 == w && $2 == n {printf "%s ", $5}' "$out/runs")"
  done
done
echo "(every run's JSON identical to the first of its workload, timings aside)"
