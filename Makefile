# Thin wrapper over CMake. Each target installs missing Debian packages (as root, or with
# sudo), configures a Release build in $(BUILD), builds it and runs.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
DEBIAN_PACKAGES := cmake g++ make pkg-config libyaml-cpp-dev libcli11-dev nlohmann-json3-dev \
                   libeigen3-dev libgtest-dev libgmock-dev gnuplot-nox

BENCH_PACKAGES := libbenchmark-dev valgrind bc hyperfine

SANITIZE_BUILD ?= build-sanitize
SANITIZE_FLAGS := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer

.PHONY: deps configure build reproduce test test-sanitize bench clean

deps:
	@./scripts/install-deps.sh $(DEBIAN_PACKAGES)

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

## Reproduce Table 2 and Figures 4-6 of Qiu et al. (2018) into out/paper.
reproduce: build
	./$(BUILD)/trackline reproduce --out out/paper

## Build and run the whole test suite.
test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

## The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (any report fails it).
test-sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$(SANITIZE_FLAGS)" \
	  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j $(JOBS)

## Benchmarks (Release, pinned to core 0), callgrind instruction counts, reproduce end to end.
bench: deps
	@./scripts/install-deps.sh $(BENCH_PACKAGES)
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DTRACKLINE_BUILD_BENCH=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)
	./bench/run.sh $(BUILD)

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD)
