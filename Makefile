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

.PHONY: deps deps-demo build demo test bench clean fuzz-build fuzz-smoke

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

test: build fuzz-smoke
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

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
	rm -rf $(BUILD) $(FUZZ_BUILD)
