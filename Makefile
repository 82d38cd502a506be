# LION-C++: `make demo` and `make test` set everything up on a fresh Debian 12 machine.
# Debian's ROS1 CMake configs need /usr/bin/python3 (with ament_package) first on PATH.
export PATH := /usr/bin:$(PATH)
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build build-demo node demo test bench clean sanitize fuzz

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS) > $(BUILD_DIR).configure.log 2>&1 \
	  || (cat $(BUILD_DIR).configure.log; exit 1)

# Everything: the libraries, the lion command, the ROS node, the tests and the benchmarks.
build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) -- --no-print-directory

# The demo runs the lion command only: its first build compiles the libraries and the CLI,
# not the tests, the benchmarks or the ROS node (make test and make node build those).
build-demo: configure
	@bash scripts/timed-build.sh $(BUILD_DIR) $(JOBS) lion

# lion_node, for the ROS quick start in the README.
node: configure
	@bash scripts/timed-build.sh $(BUILD_DIR) $(JOBS) lion lion_node

demo: build-demo
	@bash scripts/demo.sh $(BUILD_DIR)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	@bash scripts/bench.sh $(BUILD_DIR)

sanitize:
	@$(MAKE) test BUILD_DIR=build-asan BUILD_TYPE=RelWithDebInfo CMAKE_FLAGS=-DLION_SANITIZE=ON

# Coverage-guided fuzzing (docs/fuzzing.md): the fuzz targets built with clang, libFuzzer,
# ASan and UBSan in build-fuzz, each run for FUZZ_SECONDS from its seed corpus.
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
fuzz: deps
	@CC=clang-14 CXX=clang++-14 cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLION_FUZZ=ON \
	  -DLION_BUILD_TESTS=OFF -DLION_BUILD_BENCH=OFF -DLION_BUILD_ROS_NODE=OFF -DLION_WERROR=OFF \
	  > $(FUZZ_DIR).configure.log 2>&1 || (cat $(FUZZ_DIR).configure.log; exit 1)
	@cmake --build $(FUZZ_DIR) -j $(JOBS) --target fuzz_bag_framing fuzz_pointcloud2 fuzz_config -- --no-print-directory
	@bash scripts/fuzz.sh $(FUZZ_DIR) $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log
