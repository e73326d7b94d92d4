#!/usr/bin/env bash
# cli_signals.sh: no temporary output file survives a signal. A report is
# written into an unnamed O_TMPFILE file (nothing to leave behind, even on
# kill -9) or, where the file system lacks O_TMPFILE (forced here with
# LOCKPLAN_NO_TMPFILE=1), into FILE.XXXXXX, which the SIGINT/SIGTERM handler
# removes before exiting with 130/143. The signals are sent while the report
# is being written: the script waits until the temporary file exists. The
# old output file stays as it was in every case.
# Usage: bash cli_signals.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_signals.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_signals.sh LOCKPLAN_BINARY SOURCE_DIR}

. "$(dirname "$0")/lib_cli.sh"

# a sequence whose report takes a while to write (1500 steps, about 9 MB)
{
  echo "robot: $SRC/configs/robots/paper-a.yaml"
  echo "steps:"
  for i in $(seq 0 1499); do
    echo "  - lock: [0]"
    echo "    tension: [0.$((5 + i % 5)), 0, 0]"
  done
} >"$tmp/big.yaml"
OUT="$tmp/out.yaml"

# wait_for PID TEST...: polls every 10 ms until the test holds (0) or the
# process ended (1); at most 10 minutes
wait_for() {
  local pid=$1 n=0
  shift
  while ! "$@"; do
    kill -0 "$pid" 2>/dev/null || return 1
    n=$((n + 1))
    [ $n -gt 60000 ] && return 1
    sleep 0.01
  done
  return 0
}

named_tmp() { ls "$OUT".?????? >/dev/null 2>&1; }
# the process holds an unnamed (O_TMPFILE) file open in $tmp
unnamed_tmp() { ls -l "/proc/$pid/fd" 2>/dev/null | grep -q "$tmp/#.*(deleted)"; }
leftovers() { ls "$OUT".* 2>/dev/null; }

# one run: MODE (named|unnamed) SIGNAL WANT_RC
signal_run() {
  local mode=$1 sig=$2 want=$3 env=""
  [ "$mode" = named ] && env="LOCKPLAN_NO_TMPFILE=1"
  echo old >"$OUT"
  # job control on: a background job of a script otherwise ignores SIGINT
  set -m
  env $env "$LOCKPLAN" solve "$tmp/big.yaml" -o "$OUT" 2>"$tmp/err" &
  pid=$!
  set +m
  local probe=named_tmp
  [ "$mode" = unnamed ] && probe=unnamed_tmp
  if ! wait_for "$pid" "$probe"; then
    wait "$pid"
    fail "$mode, SIG$sig: never saw the temporary file (the run ended first)"
    return
  fi
  if [ "$mode" = unnamed ] && [ -n "$(leftovers)" ]; then
    fail "unnamed: the temporary file has a name while written: $(leftovers)"
  fi
  kill -s "$sig" "$pid"
  wait "$pid" 2>/dev/null
  local rc=$?
  if [ "$rc" -eq "$want" ]; then pass "$mode, SIG$sig while writing: exit $rc"; else
    fail "$mode, SIG$sig while writing: exit $rc, want $want"; fi
  if [ -n "$(leftovers)" ]; then fail "$mode, SIG$sig: left $(leftovers)"; else
    pass "$mode, SIG$sig: no temporary file left"; fi
  if [ "$(cat "$OUT")" = old ]; then pass "$mode, SIG$sig: old output intact"; else
    fail "$mode, SIG$sig: old output changed"; fi
}

signal_run named INT 130
signal_run named TERM 143
signal_run unnamed INT 130
signal_run unnamed TERM 143
# kill -9 cannot be handled: only an unnamed file leaves nothing behind
signal_run unnamed KILL 137

# a signal before any output exists: the same exit codes, nothing written
rm -f "$OUT"
"$LOCKPLAN" solve "$tmp/big.yaml" -o "$OUT" 2>"$tmp/err" &
pid=$!
sleep 0.2
kill -s TERM "$pid"
wait "$pid"
rc=$?
if [ "$rc" -eq 143 ] || [ "$rc" -eq 0 ]; then pass "SIGTERM early: exit $rc"; else
  fail "SIGTERM early: exit $rc"; fi
if [ "$rc" -eq 143 ] && [ -e "$OUT" ]; then fail "SIGTERM early: output written"; fi
[ -n "$(leftovers)" ] && fail "SIGTERM early: left $(leftovers)"

# an uninterrupted run still writes its report, and leaves no name behind
run solve "$SRC/configs/sequences/case1.yaml" -o "$OUT"
expect 0 "solve -o after the signal runs"
[ -n "$(leftovers)" ] && fail "left $(leftovers)"
LOCKPLAN_NO_TMPFILE=1 "$LOCKPLAN" solve "$SRC/configs/sequences/case1.yaml" -o "$tmp/named.yaml"
rc=$?
expect 0 "solve -o without O_TMPFILE"
[ -s "$tmp/named.yaml" ] || fail "solve -o without O_TMPFILE: no report"
no_stray "$tmp/named.yaml"

finish
