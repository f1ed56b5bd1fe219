# The two set-up commands of the README: `make demo` and `make test`.
# `make` alone builds build/femesh (Release).
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: all deps configure build demo test bench format clean sanitize fuzz sanitize-build

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD)/build.ninja:
	@./scripts/install-deps.sh
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

configure: $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

demo: deps build
	./$(BUILD)/femesh demo -o $(BUILD)/demo

test: deps build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

# `make sanitize`: AddressSanitizer + UndefinedBehaviorSanitizer (clang, -O2,
# its own build folder, through ccache like the Release build), then every
# unit and integration test but the browser ones and Python (SANITIZE_EXCLUDE):
# - the browser tests (the editor page's Web.*, Chromium's Cli.QualityReport);
# - Python.*: an ASan-built module cannot be loaded into Debian's python3
#   (the ASan runtime must come first), so the module is not built here.
# FEMESH_TEST_SANITIZED=1 tells the whole-pipeline tests (the bones pin test,
# the grid method's shapes, the long CLI tests) to run a smaller but real case
# (a coarser size, one row per distinct code path) and to check validity and
# topology rather than the Release figures they pin (tests/support/sanitized_run.hpp,
# tests/support/fe_testing.py). .ci/run runs it after make test. -O2 without
# the libFuzzer instrumentation runs the tests 3.3 times faster than -O1 with
# it (docs/security.md, "The fifth session"; the whole CI on a fresh clone is
# not yet measured).
# The fuzz targets are built in a folder of their own (FUZZ_BUILD): the
# libFuzzer instrumentation (-fsanitize=fuzzer-no-link: a counter on every
# edge, a hook on every comparison) costs the tests time and finds nothing
# there. `make fuzz` builds them, makes their seed corpora from
# ../shared/data and generated files, and runs each for FUZZ_SECONDS.
SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
SANITIZE_EXCLUDE ?= ^Web\.|^Cli\.QualityReport$$|^Python\.
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan.supp
SANITIZE_CMAKE = -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	-DFEMESH_SANITIZE=ON -DFEMESH_BUILD_BENCH=OFF -DFEMESH_BUILD_WEB=OFF -DFEMESH_BUILD_PYTHON=OFF

$(SANITIZE_BUILD)/build.ninja:
	@./scripts/install-deps.sh
	cmake -S . -B $(SANITIZE_BUILD) -G Ninja $(SANITIZE_CMAKE) -DFEMESH_FUZZ=OFF \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG"

sanitize-build: $(SANITIZE_BUILD)/build.ninja
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)

# ctest -j starts the longest tests first, by the costs of the folder's last
# run (Testing/Temporary/CTestCostData.txt); a fresh folder has none, so the
# long tests carry a COST (tests/CMakeLists.txt, tests/cli/CMakeLists.txt).
sanitize: deps sanitize-build
	cd $(SANITIZE_BUILD) && $(SANITIZE_ENV) FEMESH_TEST_SANITIZED=1 \
	  ctest --output-on-failure -j $(JOBS) --timeout 1800 -E '$(SANITIZE_EXCLUDE)'

$(FUZZ_BUILD)/build.ninja:
	@./scripts/install-deps.sh
	cmake -S . -B $(FUZZ_BUILD) -G Ninja $(SANITIZE_CMAKE) -DFEMESH_FUZZ=ON \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG"

fuzz: deps $(FUZZ_BUILD)/build.ninja
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz_targets femesh
	./scripts/fuzz-seeds.sh $(FUZZ_BUILD)
	$(SANITIZE_ENV) ./scripts/fuzz-run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

bench: deps build
	/usr/bin/python3 bench/stage_profile.py --femesh $(BUILD)/femesh
	/usr/bin/python3 bench/quality_vs_vtk.py --femesh $(BUILD)/femesh

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(FUZZ_BUILD)
