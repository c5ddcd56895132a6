#!/usr/bin/env bash
# Proves and checks the certificates of reports/trust.md: the whole Table 3.2 (all 13 rows),
# the whole graded Table 3.2 and Theorem 14; prints the Markdown rows of its "Sizes and
# times" table (wall and user CPU seconds, whole process; the checker on --threads 2).
# Usage: scripts/bench-certificates.sh [BUILD_DIR] [table-3.2|table-3.2-graded|theorem-14 ...]
set -euo pipefail
command -v /usr/bin/time >/dev/null || { echo "bench-certificates: needs /usr/bin/time (Debian package time)"; exit 1; }
build=${1:-build}
shift || true
proofs=("$@")
[ ${#proofs[@]} -gt 0 ] || proofs=(table-3.2 table-3.2-graded theorem-14)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| certificate | size (bytes) | prove wall / user s | check wall / user s | checker's summary |"
echo "| --- | --- | --- | --- | --- |"
for p in "${proofs[@]}"; do
  cert="$work/$p.cert"
  /usr/bin/time -o "$work/prove.time" -f "%e / %U" "$build/app/certimesh" prove "$p" --certificate "$cert" >/dev/null
  rc=0
  /usr/bin/time -o "$work/check.time" -f "%e / %U" "$build/checker/certimesh-check" "$cert" --threads 2 >"$work/check.out" || rc=$?
  verdict=$(grep -E '^(ACCEPTED|REJECTED)' "$work/check.out" | head -1)
  checked=$(grep -E '^  checked:' "$work/check.out" | sed 's/^  checked: //')
  echo "| $p | $(stat -c %s "$cert") | $(cat "$work/prove.time") | $(cat "$work/check.time") | $verdict (exit $rc): $checked |"
done
