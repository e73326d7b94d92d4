# Thin driver around CMake. `make demo` and `make test` do all the set-up on
# a fresh Debian 12 machine: missing Debian packages are installed with
# apt-get (as root, or through sudo), then CMake configures and builds.
DEB_PACKAGES := build-essential cmake pkg-config libgsl-dev libyaml-dev \
                libjansson-dev libcairo2-dev libnlopt-dev libompl-dev
JOBS ?= 2

.PHONY: all deps build demo test test-debug test-release bench format clean

all: build

deps:
	@bash .ci/deps.sh $(DEB_PACKAGES)

build: deps
	cmake --preset release >/dev/null
	cmake --build --preset release -j $(JOBS)

demo: build
	@echo "== lockplan solve configs/sequences/case3.yaml"
	./build/release/lockplan solve configs/sequences/case3.yaml --format yaml

test-debug: deps
	cmake --preset debug >/dev/null
	cmake --build --preset debug -j $(JOBS)
	ctest --preset debug -j $(JOBS)

test-release: build
	ctest --preset release -j $(JOBS)

test: test-debug test-release

# Speed against error of the model's options; table on stdout, CSV in
# build/bench/bench_model.csv.
bench: deps
	cmake --preset bench >/dev/null
	cmake --build --preset bench -j $(JOBS)
	cd build/bench && ./bench_bench_model

format:
	clang-format --dry-run --Werror $$(git ls-files '*.c' '*.h' '*.cpp')

clean:
	rm -rf build
