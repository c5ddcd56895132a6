# certimesh top-level driver. `make demo` and `make test` each install, build and run.
BUILD ?= build
JOBS  ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: deps build demo test bench clean

deps:
	bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	bash scripts/demo.sh $(BUILD)/app/certimesh

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	bash scripts/install-deps.sh --bench
	cmake --build $(BUILD) -j $(JOBS) --target certimesh-refine-vs-peers
	$(BUILD)/bench/certimesh-bench
	$(BUILD)/bench/peers/certimesh-refine-vs-peers $(BUILD)/refinement-vs-peers.md

clean:
	rm -rf $(BUILD)
