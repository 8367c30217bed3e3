# The two commands of the README:
#   make run   installs missing Debian packages, builds, runs the default scenario
#   make test  installs missing Debian packages, builds, runs the whole test suite (ctest)
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
DEFAULT_SCENARIO ?= scenarios/files/full_car_accel_brake.yaml
RUN_DIR ?= runs/full_car_accel_brake

.PHONY: all deps configure build run test bench bench-memory format clean test-sanitize test-tsan fuzz

all: build

deps:
	@./scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > $(BUILD).configure.log 2>&1 || \
	  (cat $(BUILD).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

run: build
	@$(BUILD)/bin/vsim run $(DEFAULT_SCENARIO) --out $(RUN_DIR)
	@$(BUILD)/bin/vsim report $(RUN_DIR)
	@echo "Results in $(RUN_DIR)/: timeseries.csv, states.csv, summary.json (passive car; active/ holds"
	@echo "  the same for the active car), pitch_heave.png, speed.png, actuators.png (passive solid,"
	@echo "  active dashed), video.mp4 (passive left | active right, motion x5, camera following),"
	@echo "  report.html (all of it on one self-contained page: open it in a browser)"

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The benchmark table of issue 12 (bench/README.md); BENCH_ARGS e.g. "--repeats 5" or "--quick".
# The older Google-Benchmark programs remain: build/bin/bench_full_car, bench_double_wishbone.
BENCH_ARGS ?=
# Then the parameter-study benchmark of issue 15 (bench_sweep: vsim sweep against a loop of
# vsim run, 2 threads, 2 MPI ranks, the 64-rank estimate; docs/sweeps.md).
bench: build
	@$(BUILD)/bin/bench_vsim $(BENCH_ARGS); s=$$?; $(BUILD)/bin/bench_sweep $(filter --quick,$(BENCH_ARGS)) && ./bench/memory.sh $(BUILD)/bin/vsim && exit $$s

# Max RSS of one shipped scenario of every kind at 1x and LONG x its duration (default 4):
# memory stays flat (docs/reliability.md). Also the last part of `make bench`.
bench-memory: build
	@./bench/memory.sh $(BUILD)/bin/vsim

# docs/reliability.md. The whole suite built with AddressSanitizer and UndefinedBehaviorSanitizer
# in its own folder (LeakSanitizer on; scripts/lsan.supp lists the leaks of system libraries).
SAN_BUILD ?= build-sanitize
# Run without LeakSanitizer: the mpirun test's ranks end with Open MPI's own allocations after
# MPI_Finalize, in components it has already unloaded (frames "<unknown module>", which no
# suppression can name; no vsim frame among them). ASan and UBSan stay on for it. The README
# tour is left out: it renders two videos through OSMesa's uninstrumented llvmpipe and takes
# more than 10 minutes under ASan; its vsim commands are each covered by other tests.
SAN_SEPARATE = SweepCli.OneThreadTwoThreadsAndThreeMpiRanksGiveTheSameResults
# Built with clang and -fsanitize=fuzzer-no-link as well (VSIM_FUZZ), so that this one
# instrumented build also serves `make fuzz` (the fuzz targets link against the same libraries).
SAN_CMAKE = -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DVSIM_SANITIZE=ON -DVSIM_FUZZ=ON -DVSIM_BUILD_BENCH=OFF
test-sanitize: deps
	@./scripts/install-deps.sh fuzz
	@cmake -S . -B $(SAN_BUILD) $(SAN_CMAKE) > $(SAN_BUILD).configure.log 2>&1 || \
	  (cat $(SAN_BUILD).configure.log; exit 1)
	@cmake --build $(SAN_BUILD) -j $(JOBS)
	@cd $(SAN_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan.supp:print_suppressions=0 \
	  ctest --output-on-failure -j $(JOBS) --timeout 600 -E '$(SAN_SEPARATE)|readme.tour'
	@cd $(SAN_BUILD) && ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) --timeout 600 -R '$(SAN_SEPARATE)'

# docs/sweeps.md: the whole suite built with ThreadSanitizer (clang) in its own folder: the
# sweep tests run cases concurrently on threads and through MPI ranks. TSAN_TESTS is a ctest -R
# pattern (default: every test; `make test-tsan TSAN_TESTS='Sweep|Pareto'` for the sweep's
# only). The other libraries the sweep calls (SUNDIALS, yaml-cpp, urdfdom, Open MPI) are not
# instrumented.
TSAN_BUILD ?= build-tsan
TSAN_TESTS ?=
TSAN_CMAKE = -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DVSIM_TSAN=ON -DVSIM_BUILD_BENCH=OFF
test-tsan: deps
	@./scripts/install-deps.sh fuzz
	@cmake -S . -B $(TSAN_BUILD) $(TSAN_CMAKE) > $(TSAN_BUILD).configure.log 2>&1 || \
	  (cat $(TSAN_BUILD).configure.log; exit 1)
	@cmake --build $(TSAN_BUILD) -j $(JOBS)
	@cd $(TSAN_BUILD) && \
	  TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$(CURDIR)/scripts/tsan.supp \
	  ctest --output-on-failure -j $(JOBS) --timeout 1200 $(if $(TSAN_TESTS),-R '$(TSAN_TESTS)')

# libFuzzer targets (fuzz/), FUZZ_TIME seconds each (default 60), seeded from the shipped files.
# A crash fails with its reproducer in $(FUZZ_BUILD)/findings/.
FUZZ_BUILD ?= $(SAN_BUILD)
FUZZ_TIME ?= 60
fuzz:
	@./scripts/install-deps.sh && ./scripts/install-deps.sh fuzz
	@SAN_CMAKE="$(SAN_CMAKE)" FUZZ_BUILD=$(FUZZ_BUILD) FUZZ_TIME=$(FUZZ_TIME) JOBS=$(JOBS) ./scripts/fuzz.sh

format:
	@find core vehicles scenarios app tests bench -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

clean:
	@rm -rf $(BUILD) $(BUILD).configure.log
