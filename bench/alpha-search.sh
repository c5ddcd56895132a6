#!/usr/bin/env bash
# The α search's throughput: candidates proven per minute at 1e-5° (prove table-3.2's code
# path, 2 threads; wall and per CPU minute), screens per minute, and a small global run —
# bench/bench_alpha_search.cpp, with the load average before and after (the machine is shared:
# compare the CPU-minute figure, or ratios measured in the same run).
# Under an address-space cap of 6 GB (prlimit), as every search on the shared machine.
# Usage: bench/alpha-search.sh [BUILD]   (builds certimesh-bench in BUILD, default build/;
#        ALPHA_BENCH_FILTER=REGEX runs a subset, e.g. 'BM_(Candidates|Screens)' without the
#        global run, which takes a few minutes on a loaded machine)
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
cmake --build "$build" -j 2 --target certimesh-bench >/dev/null
echo "load average before: $(uptime | sed 's/.*load average: //')"
prlimit --as=6000000000 -- "$build/bench/certimesh-bench" --benchmark_filter="${ALPHA_BENCH_FILTER:-BM_(CandidatesProvenPerMinute|ScreensPerMinute|GlobalRunAroundRow4)}" --benchmark_counters_tabular=true
echo "load average after: $(uptime | sed 's/.*load average: //')"
