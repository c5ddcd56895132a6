# The runs the mpi_*_identical.sh tests compare, sourced by them once `out` (a temporary
# directory) is set; each sets status=0 first and exits with $status.

# run NAME COMMAND...: COMMAND --json $out/NAME.json (and --certificate $out/NAME.cert when
# `certificates` is set), its stdout and stderr kept in $out/NAME.out and $out/NAME.err. A
# failure prints the command and its stderr and exits 1.
run() {
  local name=$1
  shift
  local outputs=(--json "$out/$name.json")
  [ -z "${certificates:-}" ] || outputs+=(--certificate "$out/$name.cert")
  if ! "$@" "${outputs[@]}" >"$out/$name.out" 2>"$out/$name.err"; then
    echo "FAILED: $*"
    cat "$out/$name.err"
    exit 1
  fi
}

# same_as_one LABEL EXT VARIANT...: each $out/VARIANT.EXT must be the bytes of $out/one.EXT;
# prints one verdict per variant (a difference with its first lines) and sets status=1 on one.
same_as_one() {
  local label=$1 ext=$2
  shift 2
  for v in "$@"; do
    if cmp -s "$out/one.$ext" "$out/$v.$ext"; then
      echo "$label: $v identical to one process ($(stat -c %s "$out/one.$ext") bytes)"
    else
      echo "$label: $v DIFFERS from one process:"
      diff "$out/one.$ext" "$out/$v.$ext" | head -20 || true
      status=1
    fi
  done
}

# printed_once LABEL PATTERN WHAT: the 2-rank run's stdout ($out/ranks.out) has exactly one
# line matching PATTERN (only the root prints); sets status=1 otherwise.
printed_once() {
  local n
  n=$(grep -c "$2" "$out/ranks.out" || true)
  if [ "$n" != 1 ]; then
    echo "$1: 2 ranks printed $n $3, not 1"
    status=1
  fi
}
