# The two commands of the README:
#   make run   installs missing Debian packages, builds, runs the default scenario
#   make test  installs missing Debian packages, builds, runs the whole test suite (ctest)
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
DEFAULT_SCENARIO ?= scenarios/files/full_car_accel_brake.yaml
RUN_DIR ?= runs/full_car_accel_brake

.PHONY: all deps configure build run test bench format clean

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
	@echo "Results in $(RUN_DIR)/: timeseries.csv, states.csv, summary.json (passive car; active/ holds"
	@echo "  the same for the active car), pitch_heave.png, speed.png, actuators.png (passive solid,"
	@echo "  active dashed), video.mp4 (passive left | active right, motion x5, camera following)"

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The benchmark table of issue 12 (bench/README.md); BENCH_ARGS e.g. "--repeats 5" or "--quick".
# The older Google-Benchmark programs remain: build/bin/bench_full_car, bench_double_wishbone.
BENCH_ARGS ?=
bench: build
	@$(BUILD)/bin/bench_vsim $(BENCH_ARGS)

format:
	@find core vehicles scenarios app tests bench -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

clean:
	@rm -rf $(BUILD) $(BUILD).configure.log
