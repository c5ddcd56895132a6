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

# The sanitizer build: the whole tree and test suite built with ASan + UBSan (ASAN_OPT,
# -Werror, every finding fatal) in its own build directory. The runtime options (exit code 99
# on any finding, leak check, the suppressions of tests/sanitizer.supp) are CTest properties
# set by tests/CMakeLists.txt, so `ctest` in $(ASAN_BUILD) needs nothing from here. -O2: the
# sanitized checker runs 15% faster than at -O1 (measured, README.md "Tests"), for about 20%
# more compile time an object; at -O1 a Table 3.2 row proof costs about 6x its Release CPU.
# The test sources compile at ASAN_TESTS_OPT (-O1: a third less compile CPU than -O2).
ASAN_BUILD ?= build-asan
ASAN_OPT ?= -O2
ASAN_TESTS_OPT ?= -O1
# The shadow build (verifier/interval/shadow.hpp): Release with every interval endpoint
# checked against MPFR. It proves one row of Table 3.2 against the committed reference
# (shadow-test); in test-sanitized it also runs the two tests the sanitizer build cannot hold
# (release-test: the Python suite, whose module Debian's uninstrumented python3 loads, and the
# example built against the installed package), so that one Release build serves both. It
# builds only SHADOW_TARGETS (release-test adds the module).
SHADOW_BUILD ?= build-shadow
SHADOW_ROW ?= 13
SHADOW_TARGETS ?= certimesh
RELEASE_TESTS ?= ^(python|examples)\.

.PHONY: deps deps-demo build demo test bench clean fuzz-build fuzz-smoke asan-configure asan-build asan-core-test asan-test release-test test-sanitized shadow-build shadow-test

deps:
	bash scripts/install-deps.sh

deps-demo:
	bash scripts/install-deps.sh --demo

# The whole tree in Release: CERTIMESH_TESTS on (GoogleTest suite and benchmarks); `ctest` in
# $(BUILD) runs the suite unsanitized (the edit-test loop: `ctest -L fast`).
build: deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS) -DCERTIMESH_TESTS=ON
	cmake --build $(BUILD) -j $(JOBS)

# A new build directory is configured without the tests (their packages may be missing);
# one that `make build` or `make test` configured keeps them, and only certimesh is built.
demo: deps-demo
	[ -f $(BUILD)/CMakeCache.txt ] || cmake -S . -B $(BUILD) $(CMAKE_FLAGS) -DCERTIMESH_TESTS=OFF
	cmake --build $(BUILD) -j $(JOBS) --target certimesh
	bash scripts/demo.sh $(BUILD)/app/certimesh

# What CI runs (.ci/run), in this order: the Release build (every target, -Werror), the
# fuzzers (clang, ASan + UBSan, the readers), the shadow row, the sanitized core
# (asan-core-test: the independent checker and the MPI layer with ASan + UBSan), then the
# Release suite (all tests). What runs sanitized here: the readers (fuzz-smoke), certimesh-check
# on the whole Table 3.2 certificate, and the 7 MPI round and stop tests. The rest of the suite
# sanitized (every GoogleTest test, the CLI, the libraries they run, the 3 MPI *_identical_*
# tests) is only in test-sanitized / asan-test: its build alone is ~54 CPU-min, ~27 min on 2
# cores, and `make test` must hold 45 min on 2 cores (README.md "Tests" has the prediction).
test: build fuzz-smoke shadow-test asan-core-test
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Every test once: the whole suite sanitized (asan-test: every GoogleTest test and the MPI
# tests); the shadow build runs the two tests the sanitizer build cannot hold (release-test)
# and the shadow row; then the fuzzers. The sanitized build carries -Werror, so the tree, the
# tests and the benchmarks are compiled warning-free; the shadow build compiles the libraries,
# the CLI and the module at -O3 -Werror.
test-sanitized: SHADOW_TARGETS = certimesh _certimesh
test-sanitized: asan-test release-test shadow-test fuzz-smoke

# The whole tree sanitized (`all`: the CLI, the checker, the test programs, the benchmarks;
# certimesh-bench is only compiled, never run here).
asan-build: asan-configure
	cmake --build $(ASAN_BUILD) -j $(JOBS)

asan-configure: deps
	cmake -S . -B $(ASAN_BUILD) $(CMAKE_FLAGS) -DCERTIMESH_SANITIZE=ON -DCERTIMESH_SANITIZE_OPT=$(ASAN_OPT) -DCERTIMESH_SANITIZE_TESTS_OPT=$(ASAN_TESTS_OPT) -DCERTIMESH_TESTS=ON

# The sanitized core of `make test`: in $(ASAN_BUILD) (asan-build's flags) only certimesh-check
# (its own small code: the case re-enumeration, Arb balls) and the MPI layer's test program, a
# few CPU-minutes; the MPI round and stop tests sanitized (a rank that crashes, fails or reads
# past a heap block among them), then the whole Table 3.2 certificate, proved by the Release
# CLI, re-checked by the sanitized checker with the CTest sanitizer options (exit 99 on any
# finding: tests/CMakeLists.txt writes them to tests/sanitizer_env.sh).
ASAN_CORE_CERT ?= $(ASAN_BUILD)/table-3.2.cert
asan-core-test: build asan-configure
	cmake --build $(ASAN_BUILD) -j $(JOBS) --target certimesh-check certimesh-mpi-tests
	cd $(ASAN_BUILD) && ctest --output-on-failure -j $(JOBS) -L mpi -E _identical_
	$(BUILD)/app/certimesh prove table-3.2 --threads $(JOBS) --certificate $(ASAN_CORE_CERT)
	. $(ASAN_BUILD)/tests/sanitizer_env.sh && $(ASAN_BUILD)/checker/certimesh-check $(ASAN_CORE_CERT) --threads $(JOBS)

# Every test of the suite, sanitized (the same tests as `build`; those that repeat the same work
# on more data run it on less, every check kept: tests/support_sanitized_scale.hpp, each use
# says what it still covers; the sanitizer build has no Python module and no installed-package
# example: release-test runs those).
asan-test: asan-build
	cd $(ASAN_BUILD) && ctest --output-on-failure -j $(JOBS)

# CERTIMESH_TESTS on for the two tests' definitions; only SHADOW_TARGETS are built.
shadow-build: deps
	cmake -S . -B $(SHADOW_BUILD) $(CMAKE_FLAGS) -DCERTIMESH_SHADOW=ON -DCERTIMESH_TESTS=ON
	cmake --build $(SHADOW_BUILD) -j $(JOBS) --target $(SHADOW_TARGETS)

release-test: SHADOW_TARGETS = certimesh _certimesh
release-test: shadow-build
	cd $(SHADOW_BUILD) && ctest --output-on-failure -j $(JOBS) -R '$(RELEASE_TESTS)'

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
