#!/usr/bin/env bash
# install_test.sh BUILD_DIR SOURCE_DIR [C_FLAGS]: install the build into a
# temporary prefix, then use it as an outside project would:
#   1. the installed tree has the SONAME'd shared and the static libraries,
#      the headers under include/lockplan/, the CMake and pkg-config files,
#      the CLI and the shipped configs;
#   2. examples/ (the installed copy) configures with find_package(lockplan)
#      and builds; its example solves the installed case1 sequence;
#   3. the same example compiles with `pkg-config --cflags --libs lockplan`
#      and prints the same tip as the CMake build;
#   4. the installed CLI runs from its prefix (RPATH $ORIGIN/../lib) and
#      reports the version of project(VERSION); its man page and bash
#      completion are installed;
#   5. the installed Python package imports from the prefix (when the build
#      is not a sanitizer build: ASan libraries need an instrumented python).
# C_FLAGS are the build's (the sanitizer flags must reach the outside
# programs that link the instrumented libraries).
set -uo pipefail
BUILD=$1
SRC=$2
CFLAGS_BUILD=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
pass() { echo "ok: $*"; }
fail() {
  echo "FAIL: $*"
  fails=$((fails + 1))
}
check() { # check DESCRIPTION COMMAND...
  local what=$1
  shift
  if "$@" >"$tmp/log" 2>&1; then pass "$what"; else
    fail "$what"
    tail -20 "$tmp/log"
  fi
}

P=$tmp/prefix
check "cmake --install to a temporary prefix" cmake --install "$BUILD" --prefix "$P"
LIBDIR=$(cd "$P" && ls -d lib*/ 2>/dev/null | head -1)
LIBDIR=${LIBDIR%/}
for m in model stiffness paths planner calibrate study draw ffi; do
  check "libtdcr_$m.so links to its SONAME" test -L "$P/$LIBDIR/libtdcr_$m.so"
  soname=$(readelf -d "$P/$LIBDIR/libtdcr_$m.so" 2>/dev/null | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
  check "libtdcr_$m.so has SONAME $soname (major.minor)" test -e "$P/$LIBDIR/$soname"
done
for m in model stiffness paths planner calibrate study draw; do
  check "static libtdcr_$m.a" test -f "$P/$LIBDIR/libtdcr_$m.a"
done
for h in tdcr_model.h tdcr_yaml.h tdcr_math.h tdcr_clock.h tdcr_version.h tdcr_stiffness.h \
  tdcr_planner.h tdcr_paths.h tdcr_calibrate.h tdcr_study.h tdcr_draw.h tdcr_ffi.h; do
  check "include/lockplan/$h" test -f "$P/include/lockplan/$h"
done
check "no internal header installed" bash -c "! ls '$P/include/lockplan/' | grep -q internal"
check "lockplanConfig.cmake and lockplanConfigVersion.cmake" \
  test -f "$P/$LIBDIR/cmake/lockplan/lockplanConfig.cmake" -a \
  -f "$P/$LIBDIR/cmake/lockplan/lockplanConfigVersion.cmake"
check "lockplan.pc" test -f "$P/$LIBDIR/pkgconfig/lockplan.pc"
check "configs in share/lockplan/configs" test -f "$P/share/lockplan/configs/sequences/case1.yaml"
check "stiffness library does not need cairo" \
  bash -c "! readelf -d '$P/$LIBDIR/libtdcr_stiffness.so' | grep -q cairo"
check "shared libraries export only tdcr_* symbols" \
  bash -c "! nm -D --defined-only '$P/$LIBDIR/libtdcr_model.so' | awk '{print \$3}' | grep -v '^tdcr_' | grep -q ."

# --- 2. find_package
SEQ=$P/share/lockplan/configs/sequences/case1.yaml
check "examples/ configures with find_package(lockplan)" \
  cmake -S "$P/share/lockplan/examples" -B "$tmp/ex" -DCMAKE_PREFIX_PATH="$P" \
  -DCMAKE_C_FLAGS="$CFLAGS_BUILD" -DCMAKE_EXE_LINKER_FLAGS="$CFLAGS_BUILD"
check "examples/ builds" cmake --build "$tmp/ex"
# the build tree is not on the loader path: only the RPATH CMake set
check "example_solve_sequence (find_package) solves case1" \
  bash -c "'$tmp/ex/example_solve_sequence' '$SEQ' > '$tmp/cmake.out'"
grep -q "step 2: tip" "$tmp/cmake.out" && pass "example printed both steps" ||
  fail "example output: $(cat "$tmp/cmake.out")"
check "the build tree is not used by the installed example" \
  bash -c "! ldd '$tmp/ex/example_solve_sequence' | grep -q '$BUILD'"

# --- 3. pkg-config
export PKG_CONFIG_PATH=$P/$LIBDIR/pkgconfig
check "pkg-config knows lockplan $(pkg-config --modversion lockplan 2>/dev/null)" \
  pkg-config --exists lockplan
# shellcheck disable=SC2046,SC2086
check "example compiles with pkg-config" \
  cc -std=c11 $CFLAGS_BUILD "$P/share/lockplan/examples/solve_sequence.c" -o "$tmp/ex_pc" \
  $(pkg-config --cflags --libs lockplan) -Wl,-rpath,"$P/$LIBDIR"
check "example (pkg-config) solves case1" bash -c "'$tmp/ex_pc' '$SEQ' > '$tmp/pc.out'"
check "both builds print the same tips" cmp "$tmp/cmake.out" "$tmp/pc.out"

# --- 4. the CLI
want=$(sed -n 's/^project(lockplan VERSION \([0-9.]*\).*/\1/p' "$SRC/CMakeLists.txt")
check "installed CLI prints version $want" bash -c "'$P/bin/lockplan' --version | grep -qx 'lockplan $want'"
check "man page share/man/man1/lockplan.1 (made by the build from the command tables)" \
  grep -q '^\.SS "lockplan solve"' "$P/share/man/man1/lockplan.1"
check "bash completion share/bash-completion/completions/lockplan" \
  bash -c ". '$P/share/bash-completion/completions/lockplan' && complete -p lockplan"
check "installed CLI solves an installed config" \
  "$P/bin/lockplan" solve "$SEQ" --format json -o "$tmp/solve.json"

# --- 5. Python
if [[ "$CFLAGS_BUILD" != *sanitize* ]]; then
  PYDIR=$(find "$P" -type d -name lockplan -path '*dist-packages*' | head -1)
  check "Python package installed ($PYDIR)" test -f "$PYDIR/__init__.py"
  check "installed Python package imports and solves" \
    env PYTHONPATH="$(dirname "$PYDIR")" /usr/bin/python3 -c "
import lockplan, sys
assert lockplan.__version__ == '$want', lockplan.__version__
r = lockplan.Robot.load('$P/share/lockplan/configs/robots/paper-a.yaml')
sol = lockplan.Model(r).solve(lockplan.Sequence.load('$SEQ', r))
assert sol.all_converged
assert '$P' in lockplan._lib._DIR, lockplan._lib._DIR
"
fi

if [ "$fails" -ne 0 ]; then
  echo "$fails check(s) failed"
  exit 1
fi
echo "all checks passed"
