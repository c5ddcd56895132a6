# certimesh top-level driver. `make demo` and `make test` each install, build and run.
# `make demo` installs the demo packages and builds only the certimesh binary (the quick first
# result); `make test` installs everything and builds the rest (tests, benchmarks, fuzzers).
BUILD ?= build
JOBS  ?= $(shell nproc)
# CERTIMESH_WERROR: the tree builds warning-free, and CI keeps it so (every warning an error).
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DCERTIMESH_WERROR=ON

FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 15
FUZZ_RUNS ?= 100000
FUZZ_CXX ?= clang++-14

# The sanitizer build: the whole test suite built with ASan + UBSan (-O1, -Werror, every
# finding fatal) in its own build directory. The runtime options (exit code 99 on any finding,
# leak check, the suppressions of tests/sanitizer.supp) are CTest properties set by
# tests/CMakeLists.txt, so `ctest` in $(ASAN_BUILD) needs nothing from here.
ASAN_BUILD ?= build-asan
# The shadow build (verifier/interval/shadow.hpp): every interval endpoint checked against
# MPFR, on one row of Table 3.2 against the committed reference.
SHADOW_BUILD ?= build-shadow
SHADOW_ROW ?= 13

.PHONY: deps deps-demo build demo test bench clean fuzz-build fuzz-smoke asan-build asan-test shadow-build shadow-test

deps:
	bash scripts/install-deps.sh

deps-demo:
	bash scripts/install-deps.sh --demo

# The whole tree: CERTIMESH_TESTS on (GoogleTest suite and benchmarks).
build: deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS) -DCERTIMESH_TESTS=ON
	cmake --build $(BUILD) -j $(JOBS)

# A new build directory is configured without the tests (their packages may be missing);
# one that `make build` or `make test` configured keeps them, and only certimesh is built.
demo: deps-demo
	[ -f $(BUILD)/CMakeCache.txt ] || cmake -S . -B $(BUILD) $(CMAKE_FLAGS) -DCERTIMESH_TESTS=OFF
	cmake --build $(BUILD) -j $(JOBS) --target certimesh
	bash scripts/demo.sh $(BUILD)/app/certimesh

# The Release suite. The sanitized suite (asan-test) is not in it yet: at -O1 its proof
# tests cost about 6x their Release CPU time, so the whole of it does not fit the 45-minute
# budget beside this one (measured figures in README.md, "Tests").
test: build fuzz-smoke shadow-test
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# certimesh-tests depends on every program the tests run (certimesh, certimesh-check,
# certimesh-cert-mutate); certimesh-bench is only compiled (-Werror), never run here.
asan-build: deps
	cmake -S . -B $(ASAN_BUILD) $(CMAKE_FLAGS) -DCERTIMESH_SANITIZE=ON -DCERTIMESH_TESTS=ON
	cmake --build $(ASAN_BUILD) -j $(JOBS) --target certimesh-tests certimesh-bench

# Every test of the suite, sanitized (the same tests as `build`, nothing reduced).
asan-test: asan-build
	cd $(ASAN_BUILD) && ctest --output-on-failure -j $(JOBS)

shadow-build: deps
	cmake -S . -B $(SHADOW_BUILD) -DCMAKE_BUILD_TYPE=Release -DCERTIMESH_WERROR=ON -DCERTIMESH_SHADOW=ON -DCERTIMESH_TESTS=OFF
	cmake --build $(SHADOW_BUILD) -j $(JOBS) --target certimesh

shadow-test: shadow-build
	$(SHADOW_BUILD)/app/certimesh prove table-3.2 --rows $(SHADOW_ROW) --tolerance 1e-5 --check-against reports/table-3.2.json

# The reader fuzzers (fuzz/): clang++ with libFuzzer, ASan and UBSan, in their own build
# directory. fuzz-smoke replays the committed corpus and mutates for FUZZ_SECONDS (at most
# FUZZ_RUNS inputs) per reader; any crash, hang (> 5 s) or huge allocation fails it.
fuzz-build: deps
	cmake -S . -B $(FUZZ_BUILD) -DCERTIMESH_FUZZ=ON -DCERTIMESH_WERROR=ON -DCMAKE_CXX_COMPILER=$(FUZZ_CXX) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(FUZZ_BUILD) -j $(JOBS)

fuzz-smoke: fuzz-build
	bash fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS) $(FUZZ_RUNS)

bench: build
	bash scripts/install-deps.sh --bench
	cmake --build $(BUILD) -j $(JOBS) --target certimesh-refine-vs-peers
	$(BUILD)/bench/certimesh-bench
	$(BUILD)/bench/peers/certimesh-refine-vs-peers $(BUILD)/refinement-vs-peers.md

clean:
	rm -rf $(BUILD) $(FUZZ_BUILD) $(ASAN_BUILD) $(SHADOW_BUILD)
