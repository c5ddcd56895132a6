#!/usr/bin/env bash
# Runs every reader fuzzer over its committed seed corpus (fuzz/corpus/<format>/), then
# mutates for a fixed budget. New inputs go to a scratch directory, never into the corpus.
# Usage: fuzz/run.sh BUILD_DIR [SECONDS_PER_FUZZER] [MAX_RUNS]   (defaults: 15 s, 20000 runs; -1: no limit)
# Exit status: non-zero if any fuzzer found a crash, a leak, a hang (-timeout) or an
# allocation beyond -rss_limit_mb; the reproducer is left in BUILD_DIR/fuzz-artifacts/.
set -euo pipefail
build=${1:?usage: fuzz/run.sh BUILD_DIR [SECONDS] [RUNS]}
seconds=${2:-15}
runs=${3:-20000}
here=$(cd "$(dirname "$0")" && pwd)
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
status=0
for format in obj stl off ply nrrd metaimage vtu gmsh medit tetgen; do
  scratch=$(mktemp -d)
  log="$build/fuzz-$format.log"
  if "$build/fuzz/fuzz-$format" -runs="$runs" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix="$artifacts/$format-" -print_final_stats=1 "$scratch" "$here/corpus/$format" >"$log" 2>&1; then
    echo "fuzz $format: ok, $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$') runs, $(grep -o 'cov: [0-9]*' "$log" | tail -1)"
  else
    echo "fuzz $format: FAILED (see $log and $artifacts/)"
    grep -m5 -E 'ERROR|SUMMARY|Test unit written' "$log" || tail -20 "$log"
    status=1
  fi
  rm -rf "$scratch"
done
exit $status
