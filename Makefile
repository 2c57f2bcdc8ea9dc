# Thin wrapper over CMake. Each target installs missing Debian packages (as root, or with
# sudo), configures a Release build in $(BUILD), builds it and runs.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
# What the library and the CLI need to build and run `make reproduce` (figures: gnuplot). Nothing
# more, so that a fresh machine's first command installs and builds only that (issue 25 item 4).
DEBIAN_PACKAGES := cmake ninja-build g++ make pkg-config libyaml-cpp-dev libcli11-dev nlohmann-json3-dev \
                   libeigen3-dev gnuplot-nox libssl-dev libmatio-dev libnlopt-dev libgeographiclib-dev \
                   libpugixml-dev libsleef-dev

# New build trees use Ninja (an existing tree keeps the generator it was made with): it starts a
# target's compiles before the libraries it links are linked, where Make's generator waits for
# them, so the two cores are kept busy across the targets (docs/reliability.md section 7).
export CMAKE_GENERATOR ?= Ninja

# What the test suite needs beyond that: GoogleTest, the Python module and its tests (pybind11,
# numpy, pytest, matplotlib), headless Chromium (the HTML report's tests), GNU parallel and GNU
# time (the cluster and memory-bound tests).
TEST_PACKAGES := libgtest-dev libgmock-dev time pybind11-dev python3-dev python3-numpy python3-pytest \
                 python3-matplotlib chromium parallel

BENCH_PACKAGES := libbenchmark-dev valgrind bc hyperfine

# Only the tests need these: GNU Octave reads trackline's MAT files back (tests/io/test_mat.cpp,
# tests/cli/mat_tests.cmake; issue 21 item 4). Installed without Debian's recommendations
# (docs, fonts, a GUI), which are most of octave's 358 MB.
# fonts-freefont-otf: Octave's figures (the MAT tests plot what they read) need its FreeSans,
# which octave only recommends; without it `plot` fails ("ft_text_renderer: invalid bounding box").
# gpsbabel and gdal-bin (ogr2ogr, ogrinfo): the geographic route tests write routes with them
# and read trackline's GeoJSON and GPX back (tests/cli/geo_tests.cmake).
TEST_PACKAGES_NO_RECOMMENDS := octave fonts-freefont-otf gpsbabel gdal-bin

SLURM_PACKAGES := munge slurmctld slurmd slurm-client

SANITIZE_BUILD ?= build-sanitize
SANITIZE_FLAGS := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer
# The sanitizer builds optimise at -O1 with line tables only (-g1): what ASan's and TSan's
# documentation recommend for speed with usable reports (file:line in every stack frame), and
# they compile much faster than RelWithDebInfo's -O2 -g, which is most of CI's time
# (docs/reliability.md section 7).
SANITIZER_OPT := -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
SANITIZE_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

.PHONY: deps test-deps configure build reproduce test configure-sanitize test-sanitize bench clean test-determinism test-tsan fuzz test-slurm

deps:
	@./scripts/install-deps.sh $(DEBIAN_PACKAGES)

test-deps: deps
	@./scripts/install-deps.sh $(TEST_PACKAGES)
	@NO_RECOMMENDS=1 ./scripts/install-deps.sh $(TEST_PACKAGES_NO_RECOMMENDS)

## The whole build: library, CLI, Python module, tests, examples (the options said explicitly, so
## that a tree `make reproduce` configured without tests gains them).
configure: test-deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DTRACKLINE_BUILD_TESTS=ON -DTRACKLINE_BUILD_PYTHON=ON $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

## Reproduce Table 2 and Figures 4-6 of Qiu et al. (2018) into out/paper. Only the library and
## the CLI: a build tree that does not exist yet is configured without tests and Python (their
## packages are not installed); one that exists (`make test` ran) is kept as it is.
reproduce: deps
	@[ -f $(BUILD)/CMakeCache.txt ] || cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release \
	  -DTRACKLINE_BUILD_TESTS=OFF -DTRACKLINE_BUILD_PYTHON=OFF $(CMAKE_FLAGS)
	cmake --build $(BUILD) --target trackline_cli -j $(JOBS)
	./$(BUILD)/trackline reproduce --out out/paper

## Build and run the whole test suite (test-deps first: CMake looks for octave-cli when it configures).
test: test-deps build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

## The ASan + UBSan build tree (configured, nothing built): the sanitizer suite's, and the second
## build of the determinism check.
configure-sanitize: test-deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo $(SANITIZER_OPT) -DTRACKLINE_BUILD_PYTHON=OFF \
	  -DTRACKLINE_BUILD_TEST_PARTS=OFF -DCMAKE_CXX_FLAGS="$(SANITIZE_FLAGS)" \
	  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" $(CMAKE_FLAGS)

## The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (any report fails it),
## but for the test-only parts' second build of the core (tests/parts: the same library code,
## run by the Release suite) and the derived-gains battery (tests/property/test_derived_gains.cpp,
## 36 tests, 216 runs of controller code that the other property tests run sanitized too:
## half of the sanitized property tests' time, docs/reliability.md section 7; `make test` runs it),
## and two tests of numbers and meaning that run every shipped route or scenario again and again:
## the metrics' step independence (0.01 s against 0.001 s, 29 s under the sanitizers) and
## `check`'s printed scenario read back (every shipped scenario run four times, 65 s); the code
## they run is run sanitized by the other tests, and `make test` runs them.
SANITIZE_SKIP := '^Battery/DerivedGains\.|^ShippedRoutes\.EveryMetricIsStepIndependent$$|^cli\.sense_check_roundtrip$$'
test-sanitize: configure-sanitize
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	$(SANITIZE_ENV) ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j $(JOBS) -E $(SANITIZE_SKIP)

## Byte-identical CSV/JSON across runs, builds and thread counts: the CLI of the Release build
## in $(BUILD) (-O3) against the CLI of the ASan + UBSan build in $(SANITIZE_BUILD) (-O1, other
## code throughout; any sanitizer report fails the run), scripts/check-determinism.sh. CI runs it
## before test-sanitize, which then builds only the rest of that tree.
test-determinism: configure-sanitize
	cmake --build $(SANITIZE_BUILD) --target trackline_cli -j $(JOBS)
	JOBS=$(JOBS) $(SANITIZE_ENV) ./scripts/check-determinism.sh $(BUILD) $(SANITIZE_BUILD)

## A multi-threaded sweep (40 cases x 3 controllers, --jobs 2 and 4) and reproduce --jobs 4
## under ThreadSanitizer; any report fails it (exit 97), and the outputs must match byte for byte.
# In unity batches like the other builds (CMakeLists.txt): compiled source by source it took 454 CPU s
# and 381 s of CI's wall time (docs/reliability.md section 7). A source missing an include is caught
# by `cmake -DTRACKLINE_UNITY_BUILD=OFF` (each source alone), no longer by CI.
TSAN_BUILD ?= build-tsan
TSAN_FLAGS := -fsanitize=thread -fno-omit-frame-pointer
TSAN_RUN := TSAN_OPTIONS=halt_on_error=1:exitcode=97:second_deadlock_stack=1 ./$(TSAN_BUILD)/trackline
test-tsan: deps
	cmake -S . -B $(TSAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo $(SANITIZER_OPT) -DTRACKLINE_BUILD_TESTS=OFF -DTRACKLINE_BUILD_PYTHON=OFF \
	  -DCMAKE_CXX_FLAGS="$(TSAN_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" $(CMAKE_FLAGS)
	cmake --build $(TSAN_BUILD) --target trackline_cli -j $(JOBS)
	rm -rf $(TSAN_BUILD)/tsan-out
	$(TSAN_RUN) sweep tests/cli/fixtures/sweep_tsan.yaml --jobs 2 --no-figures --out $(TSAN_BUILD)/tsan-out/sweep-jobs2
	$(TSAN_RUN) sweep tests/cli/fixtures/sweep_tsan.yaml --jobs 4 --no-figures --out $(TSAN_BUILD)/tsan-out/sweep-jobs4
	$(TSAN_RUN) reproduce --jobs 4 --no-figures --out $(TSAN_BUILD)/tsan-out/reproduce-jobs4
	cmp $(TSAN_BUILD)/tsan-out/sweep-jobs2/cases.csv $(TSAN_BUILD)/tsan-out/sweep-jobs4/cases.csv
	cmp $(TSAN_BUILD)/tsan-out/sweep-jobs2/summary.json $(TSAN_BUILD)/tsan-out/sweep-jobs4/summary.json
	@echo "test-tsan: no ThreadSanitizer report; --jobs 2 and 4 outputs identical"

## A single-node Slurm cluster on this machine (as root): the examples/slurm job array of sweep
## shards and its dependent merge, byte-identical to the unsharded sweep (scripts/test-slurm.sh).
test-slurm: configure
	@./scripts/install-deps.sh $(SLURM_PACKAGES)
	cmake --build $(BUILD) --target trackline_cli -j $(JOBS)
	./scripts/test-slurm.sh $(BUILD)

## Benchmarks (Release, pinned to core 0), callgrind instruction counts, reproduce end to end.
bench: test-deps
	@./scripts/install-deps.sh $(BENCH_PACKAGES)
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DTRACKLINE_BUILD_BENCH=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)
	./bench/run.sh $(BUILD)

## libFuzzer (clang-14, ASan + UBSan): each target in fuzz/ for FUZZ_SECONDS on a working copy
## of its committed corpus under $(FUZZ_BUILD)/fuzz-work (fuzz/README.md; fuzz/run.sh).
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 600
FUZZ_PACKAGES := clang-14 libclang-rt-14-dev
fuzz: test-deps
	@./scripts/install-deps.sh $(FUZZ_PACKAGES)
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
	  -DTRACKLINE_FUZZ=ON $(CMAKE_FLAGS)
	cmake --build $(FUZZ_BUILD) --target trackline_fuzz_scenario_parser trackline_fuzz_controller_step \
	  trackline_fuzz_sweep_spec trackline_fuzz_merge_input trackline_fuzz_json_reader -j $(JOBS)
	./fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(TSAN_BUILD) $(FUZZ_BUILD)
