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

# `make sanitize`: AddressSanitizer + UndefinedBehaviorSanitizer (clang, its own
# build folder, through ccache like the Release build), then the unit and
# integration tests but these (SANITIZE_EXCLUDE). .ci/run does not run it:
# even without them the sanitized test run takes longer than the CI's 60
# minutes leave after make test (the figures: docs/security.md):
# - the browser tests (the editor page's Web.*, Chromium's Cli.QualityReport);
# - Python.*: an ASan-built module cannot be loaded into Debian's python3
#   (the ASan runtime must come first), so the module is not built here;
# - the ten longest integration tests (in the Release run: Cli.Grid 91 s,
#   Cli.CommandLine 68 s, BlockMethod.ReportsTheLostHoleOfATorus 35 s,
#   Cli.ProjectMaterials 33 s, Cli.Batch 19 s, FemurCt.* 34 s, Cli.BatchSlurm
#   16 s, Cli.Project 13 s, Cli.ProjectModel 10 s: 320 of the 448 s the
#   non-browser tests take), which run the whole pipeline on real bones whose
#   readers, stages and writers the unit tests and the shorter CLI tests
#   (Cli.Hardening, Cli.Options, Cli.Materials, Cli.LabelMaps, ...) reach too;
#   under ASan they would take 15 to 25 minutes more;
# - the bones pin test's 25 rows (Bones/*): 54 to 145 s each under ASan + UBSan
#   at -j2 on an idle machine (the phalanx rows; the femurs' are longer), and
#   the stages they run are the ones the shorter tests above reach; the grid
#   method's shape rows (Shapes/GridMethod.*: 108 s, 135 s, and the double
#   torus over its 300 s timeout).
# The same build, instrumented for libFuzzer too, holds the fuzz targets:
# `make fuzz` builds them, makes their seed corpora from ../shared/data and
# generated files, and runs each for FUZZ_SECONDS (docs/security.md).
SANITIZE_BUILD ?= build-sanitize
FUZZ_SECONDS ?= 60
SANITIZE_EXCLUDE ?= ^Web\.|^Cli\.QualityReport$$|^Python\.|^FemurCt\.|^BlockMethod\.ReportsTheLostHoleOfATorus$$|^Cli\.(Grid|CommandLine|ProjectMaterials|Batch|BatchSlurm|Project|ProjectModel)$$|^Bones/|^Shapes/GridMethod\.
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan.supp

$(SANITIZE_BUILD)/build.ninja:
	@./scripts/install-deps.sh
	cmake -S . -B $(SANITIZE_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
	  -DFEMESH_SANITIZE=ON -DFEMESH_FUZZ=ON -DFEMESH_BUILD_BENCH=OFF -DFEMESH_BUILD_WEB=OFF \
	  -DFEMESH_BUILD_PYTHON=OFF

sanitize-build: $(SANITIZE_BUILD)/build.ninja
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)

sanitize: deps sanitize-build
	cd $(SANITIZE_BUILD) && $(SANITIZE_ENV) ctest --output-on-failure -j $(JOBS) --timeout 1800 \
	  -E '$(SANITIZE_EXCLUDE)'

fuzz: deps $(SANITIZE_BUILD)/build.ninja
	cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target fuzz_targets femesh
	./scripts/fuzz-seeds.sh $(SANITIZE_BUILD)
	$(SANITIZE_ENV) ./scripts/fuzz-run.sh $(SANITIZE_BUILD) $(FUZZ_SECONDS)

bench: deps build
	/usr/bin/python3 bench/stage_profile.py --femesh $(BUILD)/femesh
	/usr/bin/python3 bench/quality_vs_vtk.py --femesh $(BUILD)/femesh

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD)
