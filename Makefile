# Thin driver around CMake. `make demo` and `make test` do all the set-up on
# a fresh Debian 12 machine: missing Debian packages are installed with
# apt-get (as root, or through sudo; `make deps`), then CMake configures and
# builds. `make build` only builds (no apt-get); `make install PREFIX=DIR`
# installs the libraries, headers, CMake and pkg-config files, the CLI, the
# configs and the Python package under DIR (default /usr/local).
DEB_PACKAGES := build-essential curl cmake pkg-config libgsl-dev libyaml-dev \
                libjansson-dev libcairo2-dev libnlopt-dev libompl-dev \
                clang-format python3 python3-yaml \
                python3-numpy python3-pytest chromium chromium-driver zlib1g-dev \
                libmicrohttpd-dev \
                libopenmpi-dev openmpi-bin
JOBS ?= 2
PREFIX ?= /usr/local

.PHONY: all deps build install demo test test-debug test-release test-tsan bench bench-calibrate measurements format clean pictures

all: build

deps:
	@bash .ci/deps.sh $(DEB_PACKAGES)

build:
	cmake --preset release >/dev/null
	cmake --build --preset release -j $(JOBS)

install: build
	cmake --install build/release --prefix $(PREFIX)

# The main job: plan a stiffness-aware S-shape on the paper's first
# prototype, then replay the plan with the model and its compliance.
demo: deps build
	@echo "== lockplan plan configs/goals/s-shape-stiff.yaml"
	./build/release/lockplan plan configs/goals/s-shape-stiff.yaml -o build/demo-plan.yaml
	@cat build/demo-plan.yaml
	@echo "== lockplan solve build/demo-plan.yaml --compliance (last step, tip)"
	./build/release/lockplan solve build/demo-plan.yaml --compliance --format json -o build/demo-solve.json
	@python3 -c "import json; s = json.load(open('build/demo-solve.json'))['steps'][-1]; print('converged:', s['converged'], ' tip (m):', s['disks'][-1]['position'], ' cmi3 (m^3/N^3):', s['compliance']['cmi3'])" 2>/dev/null || true
	@echo "== picture: the planned S-shape beside its reversed-order counterpart"
	./build/release/lockplan plan configs/goals/s-shape-stiff.yaml -o build/demo-plan.yaml --draw build/demo-plan.png
	@echo "wrote build/demo-plan.png"

test-debug: deps
	cmake --preset debug >/dev/null
	cmake --build --preset debug -j $(JOBS)
	ctest --preset debug -j $(JOBS)

test-release: deps build
	ctest --preset release -j $(JOBS)

test: format test-debug test-release

# lockplan serve's tests under ThreadSanitizer (a build of its own; not part
# of `test`: docs/serve.md)
test-tsan: deps
	cmake --preset tsan >/dev/null
	cmake --build --preset tsan -j $(JOBS) --target lockplan
	ctest --preset tsan -R 'planner_serve_(api|load)'

# Speed against error of the model's options; table on stdout, CSV in
# build/bench/bench_model.csv.
bench: deps
	cmake --preset bench >/dev/null
	cmake --build --preset bench -j $(JOBS)
	cd build/bench && ./bench_bench_model

# The pictures shipped in examples/ (docs/pictures.md), and Fig. 7's table
# and charts (docs/stiffness.md; cli_results.sh compares a fresh run with
# examples/fig7.csv).
pictures: build
	./build/release/lockplan sweep configs/sweeps/fig7.yaml -o examples/fig7.csv --chart examples/fig7.png --chart examples/fig7.svg
	./build/release/lockplan draw configs/sequences/case3.yaml -o examples/case3.png --step each
	./build/release/lockplan draw configs/sequences/case3.yaml -o examples/case3.html
	./build/release/lockplan path configs/sequences/obstacle-demo.yaml -o examples/obstacle-demo-paths.yaml --quiet
	./build/release/lockplan draw examples/obstacle-demo-paths.yaml -o examples/obstacle-demo.png
	./build/release/lockplan draw examples/obstacle-demo-paths.yaml -o examples/obstacle-demo.html
	./build/release/lockplan plan configs/goals/s-shape-stiff.yaml -o examples/s-shape-plan.yaml --draw examples/s-shape-plan.png
	./build/release/lockplan draw examples/s-shape-plan.yaml -o examples/s-shape-plan-grid.svg --view grid

# Regenerate the shipped synthetic measurements from the current model
# (after any change of the model's equations): 60 readings on paper-a and
# paper-b, E = 52 GPa, base rotation (1.5, -2, 3) deg, 0.3 mm noise, seed 1.
measurements: build
	./build/release/example_gen_measurements -o configs/measurements/synthetic-60.yaml \
	    configs/robots/paper-a.yaml configs/robots/paper-b.yaml

# Time of lockplan calibrate's fits on the shipped synthetic measurements.
bench-calibrate: deps
	cmake --preset bench >/dev/null
	cmake --build --preset bench -j $(JOBS)
	./build/bench/bench_bench_calibrate configs/measurements/synthetic-60.yaml

# Formatting is part of the tests (.clang-format at the root).
format: deps
	clang-format --dry-run --Werror $$(git ls-files '*.c' '*.h' '*.cpp')

clean:
	rm -rf build
