# Thin driver around CMake. `make demo` and `make test` do all the set-up on
# a fresh Debian 12 machine: missing Debian packages are installed with
# apt-get (as root, or through sudo), then CMake configures and builds.
DEB_PACKAGES := build-essential cmake pkg-config libgsl-dev libyaml-dev \
                libjansson-dev libcairo2-dev libnlopt-dev libompl-dev \
                clang-format python3 python3-yaml \
                libopenmpi-dev openmpi-bin
JOBS ?= 2

.PHONY: all deps build demo test test-debug test-release bench format clean

all: build

deps:
	@bash .ci/deps.sh $(DEB_PACKAGES)

build: deps
	cmake --preset release >/dev/null
	cmake --build --preset release -j $(JOBS)

# The main job: plan a stiffness-aware S-shape on the paper's first
# prototype, then replay the plan with the model and its compliance.
demo: build
	@echo "== lockplan plan configs/goals/s-shape-stiff.yaml"
	./build/release/lockplan plan configs/goals/s-shape-stiff.yaml -o build/demo-plan.yaml
	@cat build/demo-plan.yaml
	@echo "== lockplan solve build/demo-plan.yaml --compliance (last step, tip)"
	./build/release/lockplan solve build/demo-plan.yaml --compliance --format json -o build/demo-solve.json
	@python3 -c "import json; s = json.load(open('build/demo-solve.json'))['steps'][-1]; print('converged:', s['converged'], ' tip (m):', s['disks'][-1]['position'], ' cmi3 (m^3/N^3):', s['compliance']['cmi3'])" 2>/dev/null || true

test-debug: deps
	cmake --preset debug >/dev/null
	cmake --build --preset debug -j $(JOBS)
	ctest --preset debug -j $(JOBS)

test-release: build
	ctest --preset release -j $(JOBS)

test: format test-debug test-release

# Speed against error of the model's options; table on stdout, CSV in
# build/bench/bench_model.csv.
bench: deps
	cmake --preset bench >/dev/null
	cmake --build --preset bench -j $(JOBS)
	cd build/bench && ./bench_bench_model

# Formatting is part of the tests (.clang-format at the root).
format: deps
	clang-format --dry-run --Werror $$(git ls-files '*.c' '*.h' '*.cpp')

clean:
	rm -rf build
