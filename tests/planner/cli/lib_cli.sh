# lib_cli.sh: what every CLI test script (cli_*.sh) shares; sourced after it has set
# LOCKPLAN and SRC. Gives PY (a python3 with PyYAML), a temporary directory
# $tmp removed at exit, the counters and checks pass/fail/run/expect/no_stray,
# and finish (prints the summary and sets the exit status).

# a python3 with PyYAML: the one on PATH, else Debian's (python3-yaml, from make deps)
PY=python3
"$PY" -c 'import yaml' 2>/dev/null || PY=/usr/bin/python3

tmp=$(mktemp -d)
# u+w first: some checks make directories read-only
trap 'chmod -R u+w "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT
fails=0

fail() {
  echo "FAIL: $*"
  echo "  stderr: $(head -c 600 "$tmp/err" 2>/dev/null)"
  fails=$((fails + 1))
}
pass() { echo "ok: $*"; }

# run ARGS...: runs lockplan; rc, $tmp/out and $tmp/err hold the result
run() {
  "$LOCKPLAN" "$@" >"$tmp/out" 2>"$tmp/err"
  rc=$?
}

# expect CODE DESCRIPTION: checks the exit code of the last run
expect() {
  if [ "$rc" -eq "$1" ]; then pass "$2 (exit $rc)"; else fail "$2: exit $rc, want $1"; fi
}

# no temporary file FILE.XXXXXX may survive any run
no_stray() {
  if ls "$1".?????? >/dev/null 2>&1; then fail "temporary file left next to $1"; fi
}

# the last line: the summary, and a non-zero status on any failure
finish() {
  if [ "$fails" -ne 0 ]; then
    echo "$fails check(s) failed"
    exit 1
  fi
  echo "all checks passed"
  exit 0
}

# noconv_fixture DIR: DIR/noconv-robot.yaml and DIR/noconv.yaml, a sequence
# whose second step the solver cannot solve (tests/fixtures/)
noconv_fixture() {
  cp "$SRC/tests/fixtures/noconv-robot.yaml" "$SRC/tests/fixtures/noconv.yaml" "$1/"
}
