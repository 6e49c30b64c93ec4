# The whole workspace in a few commands; see README.md.
# Every target installs what is missing first (tools/setup.sh), so a fresh clone needs only these.
SHELL := /bin/bash
.SHELLFLAGS := -eo pipefail -c
# Debian's ROS lives in /usr; a pyenv python3 earlier on PATH lacks the ROS modules.
export PATH := /usr/bin:/bin:/usr/sbin:/sbin:$(PATH)
export ROS_HOME := $(CURDIR)/catkin_ws/build/ros_home
export ROS_LOG_DIR := $(ROS_HOME)/log

WS := catkin_ws
JOBS ?= $(shell nproc)
CATKIN_ARGS := -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release
CATKIN_MAKE := cd $(WS) && catkin_make $(CATKIN_ARGS) -j$(JOBS)
DEVEL := source $(WS)/devel/setup.bash

.PHONY: setup build test run bench bench-scale table ode-table calibrate fidelity lint format clean fuzz fuzz-merge sanitize screenshot

setup:
	@tools/setup.sh

build: setup
	@$(CATKIN_MAKE)

test: build
	@tools/run_tests.sh

run: build
	@$(DEVEL) && tools/run.sh

bench: build
	@$(CATKIN_MAKE) benchmarks > $(CURDIR)/$(WS)/build/benchmarks.log 2>&1 || { cat $(CURDIR)/$(WS)/build/benchmarks.log; exit 1; }
	@$(DEVEL) && tools/run_benchmarks.sh

# The fleet grown until its map saturates (long, about an hour: not in make bench): per fleet size throughput,
# latency, waiting, wall time per simulated hour, peak memory and the control loop's costs; docs/scale_mapd.svg.
bench-scale: build
	@$(CATKIN_MAKE) scale_benchmark > $(CURDIR)/$(WS)/build/benchmarks.log 2>&1 || { cat $(CURDIR)/$(WS)/build/benchmarks.log; exit 1; }
	@$(DEVEL) && $(WS)/devel/lib/warehousim/scale_benchmark docs/scale_mapd.svg docs/scale_xl.svg

table: build
	@tools/table3.py

ode-table: build
	@$(DEVEL) && tools/ode_table.py

# warehousim's parameters for predicting the ODE run, measured from an ODE S1 run (config/ode_calibrated.yaml).
calibrate: build
	@$(DEVEL) && tools/calibrate.py

# S1-S3 in ODE (FIDELITY_RUNS each, default 3) beside warehousim calibrated and not: the README's fidelity table.
fidelity: build
	@$(DEVEL) && tools/fidelity.py

# libFuzzer harnesses of the cores, FUZZ_SECONDS (300) each, two at a time; see README.md.
fuzz: setup
	@tools/fuzz.sh run

# Minimises what fuzz runs found into the committed corpora (fuzz/corpus/ of each package).
fuzz-merge: setup
	@tools/fuzz.sh build && tools/fuzz.sh merge

# The cores' unit tests under ASan and UBSan, in catkin_ws/build_sanitize (long: not in make test).
sanitize: setup
	@tools/sanitize.sh

# rviz on a running DES S1 in a virtual display (Xvfb), saved as docs/rviz.png.
screenshot: build
	@tools/screenshot.sh docs/rviz.png

lint: setup
	@tools/lint.sh

format: setup
	@find $(WS)/src \( -name '*.cpp' -o -name '*.h' \) -print0 | xargs -0 clang-format -i

clean:
	rm -rf $(WS)/build $(WS)/devel $(WS)/install $(WS)/build_fuzz $(WS)/build_sanitize
