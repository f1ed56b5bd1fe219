# The two set-up commands of the README: `make demo` and `make test`.
# `make` alone builds build/femesh (Release).
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: all deps configure build demo test bench format clean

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

bench: deps build
	/usr/bin/python3 bench/stage_profile.py --femesh $(BUILD)/femesh
	/usr/bin/python3 bench/quality_vs_vtk.py --femesh $(BUILD)/femesh

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD)
