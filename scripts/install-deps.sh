#!/usr/bin/env bash
# Installs the Debian packages certimesh needs, only those that are missing.
# Usage: scripts/install-deps.sh            (everything: the demo set and the test set)
#        scripts/install-deps.sh --demo     (only the demo set: what building `certimesh` needs)
#        scripts/install-deps.sh --bench    (everything, and the peers the benchmarks compare with)
set -euo pipefail
mode=${1:-}
# The demo set: the certimesh binary (make demo) needs nothing else.
packages=(
  build-essential cmake pkg-config
  libboost-dev            # Boost.Interval
  libmpfr-dev libgmp-dev  # correctly rounded transcendentals, exact rationals
  libcli11-dev nlohmann-json3-dev libfmt-dev libcgal-dev
  zlib1g-dev              # gzip/zlib-compressed NRRD and MetaImage image data; zlib certificates
  libzstd-dev             # proof certificates: zstd compression (checker/FORMAT.md)
  nettle-dev              # proof certificates: the SHA-256 content hash (prover and certimesh-check)
  libflint-arb-dev        # certimesh-check: Arb ball arithmetic, independent of the prover's intervals
)
# The test set (make test): the test suite, benchmarks, fuzzers and test models.
if [ "$mode" != "--demo" ]; then
  packages+=(
    libgtest-dev libgmock-dev libbenchmark-dev libtbb-dev
    clang-14 libclang-rt-14-dev  # libFuzzer + ASan/UBSan runtimes for the reader fuzzers (fuzz/)
    libcgal-demo            # test data only: its data.tar.gz holds bunny00, elephant, fandisk, ChineseDragon-10kv
    nodejs                  # test data only: converts the npm package `bunny` (install-test-models.sh)
    libopenmpi-dev openmpi-bin  # Open MPI: `mpirun -np K certimesh prove ...` (optional to build; the tests run 2 ranks)
    # The Python module (python/, pip install .) and its tests: pybind11, the build backend
    # (setuptools, pip, venv: all offline), NumPy, pytest; and the real clients the tests
    # open certimesh's files with: meshio, Gmsh, ParaView (pvpython, offscreen).
    python3-dev pybind11-dev python3-pybind11 python3-numpy python3-setuptools python3-pip python3-venv
    python3-pytest python3-meshio gmsh python3-gmsh paraview python3-paraview
    xvfb                    # a virtual X display: Debian's ParaView renders through X, even offscreen
  )
fi
# TetGen: a peer for the lattice-refinement benchmark only (bench/peers), never a test.
[ "$mode" = "--bench" ] && packages+=(tetgen)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm: Debian packages it apart from nodejs, other Node.js builds bundle it; ask for the
# package only when the command is missing.
[ "$mode" = "--demo" ] || command -v npm >/dev/null 2>&1 || missing+=(npm)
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
[ "$mode" = "--demo" ] || bash "$(dirname "$0")/install-test-models.sh"
