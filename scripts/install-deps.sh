#!/usr/bin/env bash
# Installs the Debian packages certimesh needs, only those that are missing.
# Usage: scripts/install-deps.sh            (build + test dependencies)
#        scripts/install-deps.sh --bench    (also the peers the benchmarks compare with)
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libboost-dev            # Boost.Interval
  libmpfr-dev libgmp-dev  # correctly rounded transcendentals, exact rationals
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev libtbb-dev libcgal-dev
  libopenmpi-dev openmpi-bin  # Open MPI: `mpirun -np K certimesh prove ...` (optional to build; CI tests 2 ranks)
  zlib1g-dev              # gzip/zlib-compressed NRRD and MetaImage image data
  clang-14 libclang-rt-14-dev  # libFuzzer + ASan/UBSan runtimes for the reader fuzzers (fuzz/)
  libcgal-demo            # test data only: its data.tar.gz holds bunny00, elephant, fandisk, ChineseDragon-10kv
  nodejs                  # test data only: converts the npm package `bunny` (install-test-models.sh)
)
# TetGen: a peer for the lattice-refinement benchmark only (bench/peers), never a test.
[ "${1:-}" = "--bench" ] && packages+=(tetgen)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm: Debian packages it apart from nodejs, other Node.js builds bundle it; ask for the
# package only when the command is missing.
command -v npm >/dev/null 2>&1 || missing+=(npm)
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# Test models downloaded into the (git-ignored) third_party/npm: never committed.
bash "$(dirname "$0")/install-test-models.sh"
