# The two commands of the README. Both do all set-up on a fresh Debian 12 machine (as root).
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
# make fuzz: libFuzzer targets (fuzz/) built with clang into FUZZ_BUILD_DIR, each run for
# FUZZ_SECONDS; fails on any crash, leak, hang or sanitizer report (scripts/run-fuzz.sh).
FUZZ_BUILD_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
# make test-sanitize: the test suite under ASan + UBSan (g++) in SANITIZE_BUILD_DIR. With
# SANITIZE_SUBSET=1 only the `sanitize` label (fast framework and decoder tests, tests/CMakeLists.txt)
# is built and run: what CI can afford.
SANITIZE_BUILD_DIR ?= build-asan
SANITIZE_SUBSET ?=
# Leaks are reported at exit (detect_leaks=1); rosbag_storage's and the plugins' libraries keep
# process-lifetime singletons, suppressed by name in scripts/lsan.supp.
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1

.PHONY: deps configure build demo test clean fuzz test-sanitize check-format

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	bash scripts/demo.sh $(BUILD_DIR)

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS) --timeout 900

# Every tracked C++ file as .clang-format says (clang-format-14); scripts/check-format.sh --fix applies it.
check-format: deps
	bash scripts/check-format.sh

fuzz: deps
	cmake -S . -B $(FUZZ_BUILD_DIR) -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DRSLAM_FUZZ=ON -DRSLAM_BUILD_TESTS=OFF -DRSLAM_BUILD_BENCHMARKS=OFF $(CMAKE_FLAGS)
	cmake --build $(FUZZ_BUILD_DIR) -j $(JOBS) --target fuzz_all
	bash scripts/run-fuzz.sh $(FUZZ_BUILD_DIR) $(FUZZ_SECONDS)

test-sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRSLAM_SANITIZE=ON \
	  -DRSLAM_BUILD_BENCHMARKS=OFF $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_BUILD_DIR) -j $(JOBS) $(if $(SANITIZE_SUBSET),--target rslam_sanitize_subset)
	$(SANITIZE_ENV) ctest --test-dir $(SANITIZE_BUILD_DIR) --output-on-failure -j $(JOBS) --timeout 1800 \
	  $(if $(SANITIZE_SUBSET),-L sanitize)

clean:
	rm -rf $(BUILD_DIR)
