# A thin wrapper over CMake. The two commands a new user needs:
#   make demo   install what is missing, build Release, run the main job
#   make test   install what is missing, build, run the whole suite
JOBS ?= $(shell nproc)
RELEASE := build/release
ASAN := build/asan

.PHONY: all deps build asan test test-release test-asan test-nightly demo bench install clean

all: build

deps:
	@scripts/install-deps.sh

# BENCH=ON also builds the benchmarks (make bench); the test and demo builds
# leave them out, which keeps make test well inside its time budget.
BENCH ?= OFF
# Warnings are errors in nvis's own Release targets (make test is what CI
# runs); WERROR=OFF builds through them. The sanitizer tree compiles the
# same sources at -O0, where GCC's flow-based warnings do not run, so it
# adds no check and keeps the flag off.
WERROR ?= ON
# Seconds each test may take in make test-nightly (the sanitizer tree's
# [slow] tests get it as their ctest timeout).
NIGHTLY_TIMEOUT ?= 3600

build: deps
	@mkdir -p build
	@cmake -S . -B $(RELEASE) -DCMAKE_BUILD_TYPE=Release -DNVIS_BUILD_BENCH=$(BENCH) -DNVIS_WERROR=$(WERROR) > $(RELEASE).configure.log 2>&1 || (cat $(RELEASE).configure.log; exit 1)
	@cmake --build $(RELEASE) -j$(JOBS)

# The Python module stays out: a sanitized module cannot load into the
# unsanitized interpreter, and the sanitizer run (-L fast) has no Python test.
# Line tables only (-g1): sanitizer reports keep file:line, and the second
# build of the suite costs less than with full debug information.
asan: deps
	@mkdir -p build
	@cmake -S . -B $(ASAN) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O0 -g1" -DNVIS_SANITIZE=ON -DNVIS_BUILD_BENCH=OFF -DNVIS_BUILD_PYTHON=OFF -DNVIS_WERROR=OFF -DNVIS_SLOW_TEST_TIMEOUT=$(NIGHTLY_TIMEOUT) > $(ASAN).configure.log 2>&1 || (cat $(ASAN).configure.log; exit 1)
	@cmake --build $(ASAN) -j$(JOBS)

test-release: build
	@cd $(RELEASE) && ctest --output-on-failure -j$(JOBS)

# The sanitizer run covers the fast part of the suite.
test-asan: asan
	@cd $(ASAN) && ctest --output-on-failure -j$(JOBS) -L fast

test: test-release test-asan

# A nightly job, not part of make test: the sanitizer tree's whole suite,
# the [slow] tests (each under NIGHTLY_TIMEOUT seconds) and the
# per-dimension nvis-fuzz runs (under their own 300 s) included. At -O0
# under ASan+UBSan the slowest run for tens of minutes (docs/fuzzing.md,
# "Sanitizers on the slow part").
test-nightly: asan
	@cd $(ASAN) && ctest --output-on-failure -j$(JOBS) --timeout $(NIGHTLY_TIMEOUT)

# The demo builds only what it runs: the CLI and the scenes' meshes.
demo: deps
	@mkdir -p build
	@cmake -S . -B $(RELEASE) -DCMAKE_BUILD_TYPE=Release -DNVIS_BUILD_BENCH=$(BENCH) -DNVIS_WERROR=$(WERROR) > $(RELEASE).configure.log 2>&1 || (cat $(RELEASE).configure.log; exit 1)
	@cmake --build $(RELEASE) -j$(JOBS) --target nvis_cli nvis_scenes nvis_demo_meshes
	@scripts/demo.sh $(RELEASE)

bench: deps
	@$(MAKE) build BENCH=ON
	@scripts/bench.sh $(RELEASE)

clean:
	rm -rf build
