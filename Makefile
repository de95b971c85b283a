# tava: every target installs what is missing (scripts/setup) and builds what it needs, so
# each works alone on a fresh machine.
BUILD       ?= build
ASAN_BUILD  ?= build-asan
FUZZ_BUILD  ?= build-fuzz
LINT_BUILD  ?= build-lint
JOBS        ?= $(shell nproc)
GENERATOR   := -G Ninja
PYTHON      := /usr/bin/python3
DEMO_OUT    ?= out
SOURCES      = $(shell git ls-files '*.cpp' '*.hpp' 2>/dev/null || find include src apps bench fuzz -name '*.[ch]pp')

.PHONY: all setup build build-asan test test-release test-asan demo bench format format-check \
        lint fuzz validate clean

all: build

setup:
	@scripts/setup

# Release build with warnings as errors, as CI builds it.
build: setup
	@cmake -S . -B $(BUILD) $(GENERATOR) -DCMAKE_BUILD_TYPE=Release -DTAVA_WERROR=ON >/dev/null
	@cmake --build $(BUILD) -j$(JOBS)

# The test suites again under AddressSanitizer and UndefinedBehaviorSanitizer (-O1: quick to
# build, quick enough to run).
build-asan: setup
	@cmake -S . -B $(ASAN_BUILD) $(GENERATOR) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
	  -DTAVA_SANITIZE=ON -DTAVA_WERROR=ON -DTAVA_BUILD_BENCH=OFF >/dev/null
	@cmake --build $(ASAN_BUILD) -j$(JOBS)

test-release: build
	@cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

test-asan: build-asan
	@cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j$(JOBS)

# What CI runs: every suite in the release build. The same suites under the sanitizers are
# `make test-asan`: together the two builds passed 15 minutes on 2 cores once the tethered
# motion suite landed (README, "Tests").
test: test-release

# The indoor mission of the paper in the simulator: the autonomous mission (each task's
# viewpoint of best utility), then the same tasks flown to their viewpoints of highest reward,
# as the paper flew them (docs/validation.md, "The assist mission"); each with its figure.
demo: build
	@mkdir -p $(DEMO_OUT)
	@$(BUILD)/tava map info --scenario scenarios/indoor-mockup.yaml --out $(DEMO_OUT)/indoor-mockup-info.json
	@$(BUILD)/tava map render --scenario scenarios/indoor-mockup.yaml --out $(DEMO_OUT)/indoor-mockup.svg
	@$(PYTHON) scripts/demo_summary.py $(DEMO_OUT)/indoor-mockup-info.json
	@$(BUILD)/tava assist --scenario scenarios/indoor-mockup.yaml --task pass-gap --task grasp-sensor \
	  --out $(DEMO_OUT)/indoor-mission.json --figure $(DEMO_OUT)/indoor-mission.svg 2>$(DEMO_OUT)/indoor-mission.log
	@$(PYTHON) scripts/mission_summary.py $(DEMO_OUT)/indoor-mission.json
	@$(BUILD)/tava assist --scenario scenarios/indoor-mockup.yaml --task pass-gap --task grasp-sensor \
	  --viewpoint pass-gap=3.35,1.95,1.05 --viewpoint grasp-sensor=4.95,2.25,1.55 \
	  --out $(DEMO_OUT)/indoor-mission-paper.json --figure $(DEMO_OUT)/indoor-mission-paper.svg \
	  2>$(DEMO_OUT)/indoor-mission-paper.log
	@$(PYTHON) scripts/mission_summary.py $(DEMO_OUT)/indoor-mission-paper.json
	@echo "The map's picture:           $(DEMO_OUT)/indoor-mockup.svg"
	@echo "The mission's figure:        $(DEMO_OUT)/indoor-mission.svg"
	@echo "Flown as the paper flew it:  $(DEMO_OUT)/indoor-mission-paper.svg"
	@echo "Reports (JSON) and logs:     $(DEMO_OUT)/indoor-mission*.json, *.log"

# Benchmarks (not tests): writes docs/performance.md, each kernel beside its reference.
bench: build
	@cmake --build $(BUILD) -j$(JOBS) --target tava_bench
	@mkdir -p $(DEMO_OUT)
	@TAVA_BENCH_EDT_GRID=$(DEMO_OUT)/edt-grid.npy \
	  TAVA_BENCH_LINKAGE_SAMPLES=$(DEMO_OUT)/linkage-samples.npy $(BUILD)/tava_bench \
	  --benchmark_out=$(DEMO_OUT)/bench.json --benchmark_out_format=json
	@$(PYTHON) scripts/bench_report.py --bench $(DEMO_OUT)/bench.json \
	  --edt-grid $(DEMO_OUT)/edt-grid.npy --linkage-samples $(DEMO_OUT)/linkage-samples.npy \
	  --tava $(BUILD)/tava --scenarios scenarios --out docs/performance.md
	@echo "wrote docs/performance.md"

# The tethered-motion experiments in the simulator, the risk-aware planner against its
# baselines, the assist missions, then 200 sampled manual viewpoints x 3 seeds (each clean or
# refused): each rewrites its own section of docs/validation.md.
validate: build
	@$(PYTHON) scripts/validate_tether.py --tava $(BUILD)/tava --work $(DEMO_OUT)/validation
	@$(PYTHON) scripts/validate_planning.py --tava $(BUILD)/tava --work $(DEMO_OUT)/validation
	@$(PYTHON) scripts/validate_missions.py --tava $(BUILD)/tava --work $(DEMO_OUT)/validation
	@$(PYTHON) scripts/validate_viewpoints.py --tava $(BUILD)/tava --work $(DEMO_OUT)/validation \
	  --count 200 --seeds 1 2 3 --jobs $(JOBS)

format: setup
	@clang-format -i $(SOURCES)

format-check: setup
	@clang-format --dry-run --Werror $(SOURCES)

# clang-tidy reads each unit as written, so its compile commands come from a build without
# batches (configured only, never built).
lint: setup
	@cmake -S . -B $(LINT_BUILD) $(GENERATOR) -DCMAKE_BUILD_TYPE=Release -DTAVA_UNITY_BUILD=OFF >/dev/null
	@run-clang-tidy -quiet -p $(LINT_BUILD) -j$(JOBS) '$(CURDIR)/(src|apps|bench)/.*\.cpp$$'

# Each libFuzzer target for FUZZ_SECONDS (default 30) over its seed corpus.
fuzz: setup
	@FUZZ_BUILD=$(FUZZ_BUILD) scripts/fuzz

clean:
	@rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD) $(LINT_BUILD) $(DEMO_OUT)
