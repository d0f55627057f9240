# SPDX-License-Identifier: GPL-2.0-or-later
# Top-level wrapper around CMake. `make test` and `make demo` work on a fresh
# Debian 12 machine: they install the missing packages first.

# bash with pipefail: a failing command piped into tee still fails the target.
SHELL := /bin/bash
.SHELLFLAGS := -o pipefail -c

BUILD_DIR ?= build
OUT_DIR   ?= out
JOBS      ?= $(shell nproc)
SHARED    ?= ../shared/data
PYTHON    := /usr/bin/python3
VSERVO    := $(BUILD_DIR)/src/apps/vservo

# xvfb: the tests of the --display window run it on a display of their own.
DEB_PACKAGES := cmake g++ make libvisp-dev visp-images-data libopencv-dev libeigen3-dev \
                libapriltag-dev libgtest-dev libbenchmark-dev zlib1g-dev python3-matplotlib python3-numpy xvfb \
                pybind11-dev python3-dev python3-pytest

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all deps build test test-sanitize fuzz reliability demo sweep servo-matrix sensitivity run-synth run-sensitivity bench readme \
        report report-data report-write report-detection report-tracking report-loop clean

all: build

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed$$' || echo $$p; \
	  done); \
	if [ -n "$$missing" ]; then \
	  echo "installing missing packages:" $$missing; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	else \
	  echo "all Debian packages present"; \
	fi

# Shared libraries here and static ones in test-sanitize: CI builds and tests both linkages, and
# the ctest package_shared installs this build rather than compiling the libraries a third time.
$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON -DVSERVO_PYTHON=ON

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The course's motions are used when ../shared is there; the project's own always.
MOTIONS := $(wildcard $(SHARED)/motions/MarkerMotionSlow.txt $(SHARED)/motions/MarkerMotionMedium.txt \
             $(SHARED)/motions/MarkerMotionFast.txt) data/motions/slow.txt data/motions/medium.txt data/motions/fast.txt

# The whole suite built with -fsanitize=address,undefined (its own build directory), except the
# tests labelled sanitize-skip (tests/CMakeLists.txt says which and why). -O1 -g1: the optimisation
# AddressSanitizer's documentation advises, and line tables, all a report's stack needs; against
# RelWithDebInfo's -O2 -g they halve the compile time of the instrumented build, CI's longest step.
test-sanitize: deps
	cmake -S . -B $(BUILD_DIR)-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
	  -DVSERVO_SANITIZE=ON -DVSERVO_BENCHMARKS=OFF -DVSERVO_PYTHON=OFF
	cmake --build $(BUILD_DIR)-sanitize -j $(JOBS)
	cd $(BUILD_DIR)-sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/cmake/lsan_suppressions.txt:print_suppressions=0 \
	  ctest --output-on-failure -j $(JOBS) -LE sanitize-skip

# libFuzzer with clang: each target of tests/fuzz/targets.txt for FUZZ_SECONDS, starting from the
# committed corpus (new inputs it finds go to $(BUILD_DIR)-fuzz/corpus-<target>/, not into the repository).
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := $(shell awk '!/^#/ && NF { print $$1 }' tests/fuzz/targets.txt)
fuzz: deps
	@command -v clang++ >/dev/null || { $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq clang libclang-rt-14-dev; }
	cmake -S . -B $(BUILD_DIR)-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DVSERVO_FUZZ=ON -DVSERVO_BENCHMARKS=OFF
	cmake --build $(BUILD_DIR)-fuzz -j $(JOBS) $(addprefix --target fuzz_,$(FUZZ_TARGETS))
	mkdir -p $(OUT_DIR) && rm -f $(OUT_DIR)/fuzz.txt.partial
	set -e; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(BUILD_DIR)-fuzz/corpus-$$t; \
	  echo "fuzzing $$t for $(FUZZ_SECONDS) s"; \
	  $(BUILD_DIR)-fuzz/tests/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -max_len=8192 \
	    -artifact_prefix=$(BUILD_DIR)-fuzz/artifact-$$t- $(BUILD_DIR)-fuzz/corpus-$$t tests/fuzz/corpus/$$t > $(BUILD_DIR)-fuzz/fuzz_$$t.log 2>&1 \
	    || { tail -40 $(BUILD_DIR)-fuzz/fuzz_$$t.log; exit 1; }; \
	  grep -E '^Done' $(BUILD_DIR)-fuzz/fuzz_$$t.log; \
	  echo "libFuzzer $$t: $$(grep -E '^Done' $(BUILD_DIR)-fuzz/fuzz_$$t.log), no crash" >> $(OUT_DIR)/fuzz.txt.partial; \
	done; mv $(OUT_DIR)/fuzz.txt.partial $(OUT_DIR)/fuzz.txt

# The figures of docs/reliability.md: what the property tests and the reliability
# tests (bad inputs per command and reader, foreign outputs, killed runs) checked, and a longer
# replay of every fuzz target. The tests are those labelled reliability (tests/CMakeLists.txt),
# run one at a time so that their "checked" lines come in the suite's order.
RELIABILITY_RUNS ?= 20000
reliability: build
	mkdir -p $(OUT_DIR)
	{ ctest --test-dir $(BUILD_DIR) -L reliability --parallel 1 --verbose | sed -n 's/^[0-9]*: \(checked \)/\1/p'; \
	  for t in $(FUZZ_TARGETS); do \
	    $(BUILD_DIR)/tests/fuzz/replay_$$t --runs $(RELIABILITY_RUNS) --max-len 8192 tests/fuzz/corpus/$$t; \
	  done; } | tee $(OUT_DIR)/reliability.txt

demo: build
	$(VSERVO) sweep --motion data/motions/fast.txt --points 1,3 --out $(OUT_DIR)/sweep-fast
	$(VSERVO) track --motion data/motions/fast.txt --points 1 --dt 1 --out $(OUT_DIR)/track-fast-1pt
	$(VSERVO) track --motion data/motions/fast.txt --points 3 --dt 0.1 --out $(OUT_DIR)/track-fast-3pt
	$(BUILD_DIR)/src/apps/vservo-demo-color --out $(OUT_DIR)/demo-color

sweep: build
	$(VSERVO) sweep $(addprefix --motion ,$(MOTIONS)) --points 1,3 --out $(OUT_DIR)/sweep-all

# How a servo run is invoked and named, for servo-matrix and report-loop alike: a recipe line that
# starts with $(SERVO_RUN); can call the shell functions
#   servo_run DIR OPTION...     `vservo servo OPTION... --out DIR`, announced as "servo: DIR" (with the
#                               shell variable progress set: "servo [PROGRESS]: DIR"), its output in
#                               $(OUT_DIR)/logs/<DIR below $(OUT_DIR)>.log, shown when it fails;
#   compare_runs DIR MOTION     the delay compensations compared: the colour marker at dt 0.05 s and
#                               tau 3 ms without prediction and with each one (pose with the pose's
#                               depth), into DIR/<motion>-none, -ff, -pose (tools/report/servo_compare.py).
SERVO_RUN = servo_run() { dir=$$1; shift; log=$(OUT_DIR)/logs/$${dir\#$(OUT_DIR)/}.log; \
    echo "servo$${progress:+ [$$progress]}: $$dir"; mkdir -p $$(dirname $$log); \
    $(VSERVO) servo "$$@" --out $$dir > $$log 2>&1 || { cat $$log; return 1; }; }; \
  compare_runs() { for p in none ff pose; do depth=; [ $$p = pose ] && depth="--depth pose"; \
    servo_run $$1/$$(basename $$2 .txt)-$$p --marker color --motion $$2 --dt 0.05 --tau 0.003 --predict $$p $$depth; \
  done; }
# The markers: the binary's own list (every registered detector), never one of ours. In a recipe
# line under set -e, `markers=$$($(LIST_MARKERS))` stops the recipe when the binary fails.
LIST_MARKERS = $(VSERVO) sensitivity --list-markers

# Closed loop (docs/closed_loop.md): every marker on every motion with both robots, with the
# defaults (`vservo servo --marker M --motion F --dt auto --robot R`) and with --predict none; the
# colour marker on the smooth motion on ViSP's simulated arms at dt 0.05 s, tau 3 ms
# (out/servo, tabled against the ideal loops by tools/report/servo_table.py); the colour marker with
# each compensation at the same dt and tau, and with 3 and 4 points at several dampings
# (out/servo-compare); the ideal loops for its points (out/servo-bound.csv).
SERVO_MOTIONS := $(MOTIONS) data/motions/smooth.txt data/motions/smooth_fast.txt
SERVO_ROBOTS  := pa10 camera
# ViSP's simulated arms step in real time: the colour marker on the smooth motion only.
SERVO_VISP_ARMS := viper850 afma6
servo-matrix: build
	rm -rf $(OUT_DIR)/servo $(OUT_DIR)/servo-compare $(OUT_DIR)/logs/servo $(OUT_DIR)/logs/servo-compare
	mkdir -p $(OUT_DIR)/servo $(OUT_DIR)/servo-compare
	@set -e; $(SERVO_RUN); markers=$$($(LIST_MARKERS)); \
	total=$$(( $$(echo $$markers | wc -w) * $(words $(SERVO_MOTIONS)) * $(words $(SERVO_ROBOTS)) * 2 )); n=0; \
	for m in $$markers; do for f in $(SERVO_MOTIONS); do for r in $(SERVO_ROBOTS); do for p in default none; do \
	  n=$$((n + 1)); progress=$$n/$$total; predict=; [ $$p = none ] && predict="--predict none"; \
	  servo_run $(OUT_DIR)/servo/$$m-$$(basename $$f .txt)-$$r-$$p --marker $$m --motion $$f --dt auto --robot $$r $$predict; \
	done; done; done; done
	@set -e; $(SERVO_RUN); for r in $(SERVO_VISP_ARMS); do for p in default none; do \
	  predict=; [ $$p = none ] && predict="--predict none"; \
	  servo_run $(OUT_DIR)/servo/color-smooth-$$r-$$p --marker color --motion data/motions/smooth.txt \
	    --dt 0.05 --tau 0.003 --robot $$r $$predict; \
	done; done
	@set -e; $(SERVO_RUN); for f in $(SERVO_MOTIONS); do compare_runs $(OUT_DIR)/servo-compare $$f; done
	@set -e; $(SERVO_RUN); for n in 3 4; do for d in 0.5 1 3 10; do for f in data/motions/slow.txt data/motions/fast.txt; do \
	  servo_run $(OUT_DIR)/servo-compare/points$$n-damping$$d-$$(basename $$f .txt) \
	    --marker color --motion $$f --dt 0.05 --tau 0.003 --points $$n --damping $$d; \
	done; done; done
	$(PYTHON) tools/report/ff_bound.py --vservo $(VSERVO) --run $(OUT_DIR)/servo-compare/fast-ff \
	  --out $(OUT_DIR)/servo-bound.csv $(SERVO_MOTIONS)
	$(PYTHON) tools/report/servo_table.py --vservo $(VSERVO) $(OUT_DIR)/servo/* | tail -1
	set -e; markers=$$($(LIST_MARKERS)); for m in $$markers; do cp $(OUT_DIR)/servo/$$m-fast-pa10-default/error.png docs/figures/closed_loop_$${m}_fast_error.png; done
	for p in none ff pose; do cp $(OUT_DIR)/servo-compare/fast-$$p/error.png docs/figures/closed_loop_color_fast_$${p}_error.png; done
	cp $(OUT_DIR)/servo-compare/fast-ff/joints.png docs/figures/closed_loop_color_fast_ff_joints.png
	cp $(OUT_DIR)/servo-compare/fast-ff/velocities.png docs/figures/closed_loop_color_fast_ff_velocities.png

# Synthetic sequences: every spec of data/sequences rendered, then detected and evaluated
# when its marker has a detector; then the sensitivity sweep of every detector.
SEQUENCE_SPECS := $(sort $(wildcard data/sequences/*_easy.yml data/sequences/*_hard.yml))
# One hard condition each, rendered for every marker (<marker>_<condition>).
CONDITION_SPECS := $(sort $(wildcard data/sequences/conditions/*.yml))
sensitivity: build
	$(MAKE) --no-print-directory run-synth run-sensitivity

# The two halves without the build step (make report runs them beside other experiments).
run-synth:
	@set -e; detectors=" $$($(LIST_MARKERS) | tr '\n' ' ')"; \
	for spec in $(SEQUENCE_SPECS); do \
	  name=$$(basename $$spec .yml); marker=$${name%_*}; dir=$(OUT_DIR)/synth/$$name; \
	  echo "== $$name"; \
	  $(VSERVO) synth --marker $$marker --spec $$spec --out $$dir/frames; \
	  case "$$detectors" in \
	    *" $$marker "*) \
	      $(VSERVO) detect --marker $$marker --out $$dir/detections.csv $$dir/frames; \
	      $(VSERVO) eval --detections $$dir/detections.csv --gt $$dir/frames/ground_truth.csv --out $$dir/eval;; \
	    *) echo "no '$$marker' detector: $$name rendered, not evaluated";; \
	  esac; \
	done; \
	for spec in $(CONDITION_SPECS); do for marker in $$detectors; do \
	  name=$${marker}_$$(basename $$spec .yml); dir=$(OUT_DIR)/synth/$$name; \
	  echo "== $$name"; \
	  $(VSERVO) synth --marker $$marker --spec $$spec --out $$dir/frames; \
	  $(VSERVO) detect --marker $$marker --out $$dir/detections.csv $$dir/frames; \
	  $(VSERVO) eval --detections $$dir/detections.csv --gt $$dir/frames/ground_truth.csv --out $$dir/eval; \
	done; done

run-sensitivity:
	$(VSERVO) sensitivity --marker all $(SENSITIVITY_OPTIONS) --out $(OUT_DIR)/sensitivity

bench: build sensitivity
	mkdir -p $(OUT_DIR)
	$(BUILD_DIR)/bench/vservo_microbench --benchmark_min_time=0.2 | tee $(OUT_DIR)/microbench.txt
	$(BUILD_DIR)/bench/vservo_bench $(addprefix --loop-motion ,$(SERVO_MOTIONS)) --repeats 3 | tee $(OUT_DIR)/bench_loop_views.md
	@if [ -d $(SHARED)/real ]; then \
	  $(BUILD_DIR)/bench/vservo_bench --real $(SHARED)/real --csv $(OUT_DIR)/bench-real | tee $(OUT_DIR)/bench_real.md; \
	else echo "$(SHARED)/real not found: vservo_bench skipped"; fi

# Re-runs what the tables of README.md and docs/*.md are made from, then refreshes the generated
# blocks of every page that has some (a page whose block fails is named, and the target fails).
DOC_PAGES := README.md $(sort $(wildcard docs/*.md))
readme: sweep bench servo-matrix reliability
	$(VSERVO) track --motion data/motions/fast.txt --points 3 --dt 0.1 --out $(OUT_DIR)/track-fast-3pt
	cp $(OUT_DIR)/sweep-all/sweep.png docs/figures/sweep.png
	cp $(OUT_DIR)/track-fast-3pt/joints.png docs/figures/track_fast_3pt_joints.png
	cp $(OUT_DIR)/track-fast-3pt/tool_pose.png docs/figures/track_fast_3pt_tool_pose.png
	cp $(OUT_DIR)/sensitivity/overview.png docs/figures/sensitivity_overview.png
	cp $(OUT_DIR)/sensitivity/tilt_x_deg.png docs/figures/sensitivity_tilt_x_deg.png
	@status=0; for page in $(DOC_PAGES); do \
	  grep -q '^<!-- generated by: ' $$page || continue; \
	  echo "refreshing $$page"; $(PYTHON) tools/report/update_readme.py $$page || status=1; \
	done; exit $$status

# The report: every experiment into $(REPORT_DATA) (report-data), then docs/report/*.md filled from
# what the run wrote (tools/report/make_report.py) and checked (tools/report/check_report.py)
# (report-write; ctest report_smoke runs both on a small run). The four experiment groups are
# independent and run two at a time, one per core. detection/detection.csv is the one output the run
# may leave out (report-detection writes it only with the course data): the only path an {{if}} may test.
REPORT_DIR  ?= $(OUT_DIR)/report
REPORT_DATA := $(REPORT_DIR)/data
REPORT_MAKE := $(MAKE) --no-print-directory OUT_DIR=$(REPORT_DATA)
REPORT_SENSITIVITY ?= --samples 3
report: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS) --target vservo vservo_bench vservo_verification
	$(MAKE) --no-print-directory report-data
	$(MAKE) --no-print-directory report-write

report-data:
	rm -rf $(REPORT_DIR) && mkdir -p $(REPORT_DATA)
	$(REPORT_MAKE) -j2 run-sensitivity run-synth report-detection report-loop report-tracking \
	  SENSITIVITY_OPTIONS="$(REPORT_SENSITIVITY)"

report-write:
	$(PYTHON) tools/report/synthetic_table.py $(REPORT_DATA)/synth > $(REPORT_DATA)/synth/table.md
	tail -n +2 docs/FILES.md > $(REPORT_DATA)/FILES.md
	$(PYTHON) tools/report/make_report.py --data $(REPORT_DATA) --templates docs/report --out $(REPORT_DIR)/REPORT.md \
	  --optional detection/detection.csv --words 2000-4000
	$(PYTHON) tools/report/check_report.py $(REPORT_DIR)/REPORT.md

# Real sequences when $(SHARED)/real exists: the benchmark's tables and per-frame evaluations (CSV)
# and the per-frame error plot. Without them the report's detection section uses the synthetic sequences.
report-detection:
	@set -e; if [ -d $(SHARED)/real ]; then \
	  $(BUILD_DIR)/bench/vservo_bench --real $(SHARED)/real --repeats 3 --csv $(OUT_DIR)/detection \
	    > $(OUT_DIR)/bench.md; \
	  $(PYTHON) tools/report/plot_frame_errors.py $(OUT_DIR)/detection $(OUT_DIR)/detection/frame_errors.png; \
	else echo "$(SHARED)/real not found: the report's detection section uses the synthetic sequences"; fi

# Image-Jacobian tracking: the dt sweep over every motion, two runs for the joint and pose plots, and
# the checks of the kinematics and the servo law from the test suite.
report-tracking:
	$(VSERVO) sweep $(addprefix --motion ,$(MOTIONS)) --points 1,3 --out $(OUT_DIR)/sweep
	$(PYTHON) tools/report/sweep_table.py $(OUT_DIR)/sweep/sweep.csv > $(OUT_DIR)/sweep/table.md
	$(VSERVO) track --motion data/motions/fast.txt --points 1 --dt 1 --out $(OUT_DIR)/track-fast-1pt
	$(VSERVO) track --motion data/motions/fast.txt --points 3 --dt 0.1 --out $(OUT_DIR)/track-fast-3pt
	$(BUILD_DIR)/tests/vservo_verification --gtest_brief=1 --gtest_output=json:$(OUT_DIR)/verification.json \
	  > /dev/null
	$(PYTHON) tools/report/gtest_table.py $(OUT_DIR)/verification.json $(OUT_DIR)/verification.csv

# Closed loop: every marker on the fast motions and the colour marker on every motion, with the
# defaults (dt and tau measured), and without prediction against the two predictions at the same dt
# and tau on the fast motions; the ideal loops for the colour marker's servoed points.
FAST_MOTIONS := $(filter %Fast.txt %fast.txt,$(MOTIONS))
report-loop:
	@set -e; $(SERVO_RUN); markers=$$($(LIST_MARKERS)); for m in $$markers; do for f in $(FAST_MOTIONS); do \
	  servo_run $(OUT_DIR)/loop/$$m-$$(basename $$f .txt) --marker $$m --motion $$f --dt auto; \
	done; done; \
	for f in $(filter-out $(FAST_MOTIONS),$(SERVO_MOTIONS)); do \
	  servo_run $(OUT_DIR)/loop/color-$$(basename $$f .txt) --marker color --motion $$f --dt auto; \
	done
	@set -e; $(SERVO_RUN); for f in $(FAST_MOTIONS); do compare_runs $(OUT_DIR)/compare $$f; done
	$(PYTHON) tools/report/collect_runs.py $(OUT_DIR)/loop/runs.csv $(OUT_DIR)/loop/*/
	$(PYTHON) tools/report/collect_runs.py --compare $(OUT_DIR)/compare/runs.csv $(OUT_DIR)/compare/*/
	$(PYTHON) tools/report/ff_bound.py --vservo $(VSERVO) --run $(OUT_DIR)/loop/color-fast \
	  --out $(OUT_DIR)/compare/bound.csv $(SERVO_MOTIONS) > /dev/null

# The Dockerfile's Debian 12 image: packages (make deps), build and `make test`, for other systems.
.PHONY: docker
docker:
	docker build -t vservo:$$(sed -n 's/^project(vservo VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt) -t vservo .

clean:
	rm -rf $(BUILD_DIR) $(OUT_DIR)
