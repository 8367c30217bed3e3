# The two commands of the README:
#   make run   installs missing Debian packages, builds, runs the default scenario
#   make test  installs missing Debian packages, builds, runs the whole test suite (ctest)
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
DEFAULT_SCENARIO ?= scenarios/files/full_car_braking.yaml
RUN_DIR ?= runs/full_car_braking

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
	@$(BUILD)/bin/vsim render $(RUN_DIR) --exaggerate 5 --size 960x540 --fps 25 \
	  --signals ztheta,zs -o $(RUN_DIR)/video_default_x5.mp4
	@echo "Results in $(RUN_DIR)/: timeseries.csv, states.csv, summary.json (and soft_springs/"
	@echo "  for the comparison run), pitch_heave.png, roll_warp.png, video.mp4 (default |"
	@echo "  soft springs, motion x5), video_default_x5.mp4 (default car alone, motion x5)"

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	@$(BUILD)/bin/bench_full_car
	@$(BUILD)/bin/bench_double_wishbone

format:
	@find core vehicles scenarios app tests bench -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

clean:
	@rm -rf $(BUILD) $(BUILD).configure.log
