#!/usr/bin/env bash
# cli_messages.sh: messages that say what to type instead (issue 23, item 7).
#   - a misspelt command or option gets the nearest name ("did you mean
#     'solve'?"), and so does an unknown key in every file kind (robot,
#     sequence, goal, sweep, measurements, study: one place,
#     tdcr_ymap_check_keys); nothing near gets no guess;
#   - an option before the command says that options follow it and shows
#     the corrected line, quoted for the shell;
#   - an input of another command's kind (a goal given to solve, ...) names
#     its kind and the command that reads it;
#   - --tol below the robot's rounding floor 2^-52 EI/L is refused with the
#     floor (EI/L recomputed here from the robot file's numbers);
#   - --version, help texts and every command's --help to /dev/full exit 3;
#   - a pipe whose reader closed: exit 141, silent, no temporary file left
#     (LOCKPLAN_NO_TMPFILE, the named temporary file); with SIGPIPE ignored,
#     "Broken pipe" and exit 3; --help and the man page say so.
# Usage: bash cli_messages.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_messages.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_messages.sh LOCKPLAN_BINARY SOURCE_DIR}
LOCKPLAN=$(readlink -f "$LOCKPLAN")

. "$(dirname "$0")/lib_cli.sh"

has() { grep -qF -- "$1" "$tmp/err"; }
expect_msg() {
  if [ "$rc" -eq "$1" ] && has "$2"; then pass "$3 (exit $rc)"; else
    fail "$3: exit $rc (want $1), stderr lacks '$2'"; fi
}
CFG=$SRC/configs
cd "$tmp" || exit 1

# ---------------------------------------------------------------- commands and options
run slove x.yaml
expect_msg 2 "lockplan: unknown command 'slove'; did you mean 'solve'?" "slove -> solve"
run calibrat x.yaml
expect_msg 2 "did you mean 'calibrate'?" "calibrat -> calibrate"
run help slove
expect_msg 2 "lockplan help: unknown command 'slove'; did you mean 'solve'?" "help slove"
run frobnicate x.yaml
expect_msg 2 "unknown command 'frobnicate'" "a command near nothing"
has "did you mean" && fail "frobnicate: a guess for a word near nothing"
run solve --fromat json x.yaml
expect_msg 2 "lockplan solve: unknown option '--fromat'; did you mean '--format'?" \
  "--fromat -> --format"
run solve -format json x.yaml
expect_msg 2 "unknown option '-format'; did you mean '--format'?" "-format -> --format"
run plan --sede 3 x.yaml
expect_msg 2 "lockplan plan: unknown option '--sede'; did you mean '--seed'?" "--sede -> --seed"
run solve --frobnicate x.yaml
expect_msg 2 "unknown option '--frobnicate'" "an option near nothing"
has "did you mean" && fail "--frobnicate: a guess for a word near nothing"
run --verison
expect_msg 2 "unknown option '--verison'; did you mean '--version'?" "--verison -> --version"

# ---------------------------------------------------------------- options before the command
run --format json solve x.yaml
expect_msg 2 "options follow the command" "--format before solve"
has "  lockplan solve --format json x.yaml" || fail "--format before solve: no corrected line"
run --format=json -o "my out.json" plan "it's.yaml"
expect_msg 2 "options follow the command" "options before plan"
has "  lockplan plan --format=json -o 'my out.json' 'it'\\''s.yaml'" ||
  fail "options before plan: corrected line not quoted for the shell: $(cat "$tmp/err")"
run --format json
expect_msg 2 "the options of a command follow it" "an option and no command"

# ---------------------------------------------------------------- unknown keys, every file kind
# kind_key FILE COMMAND KEY TYPO DESCRIPTION: FILE with its top-level or
# nested KEY misspelt as TYPO is refused by COMMAND with the nearest key
kind_key() {
  local f=$tmp/cfg/$1
  sed "s/^\\([[:space:]]*\\)$3:/\\1$4:/" "$CFG/$1" >"$f"
  cmp -s "$CFG/$1" "$f" && { fail "$5: $3 not found in $1"; return; }
  case $2 in
    robot) run solve "$CFG/sequences/case3.yaml" --robot "$f" ;;
    study) run study "$f" -o "$tmp/s.csv" --limit 1 ;;
    *) run "$2" "$f" -o "$tmp/o.out" ;;
  esac
  cp "$CFG/$1" "$f"
  expect_msg 2 "unknown" "$5: refused"
  has "did you mean '$3'?" || fail "$5: no 'did you mean '$3'?': $(head -c 400 "$tmp/err")"
}
# a copy of configs/, so that the files' relative robot: paths resolve
cp -r "$CFG" "$tmp/cfg"
kind_key "robots/paper-b.yaml" robot length lenght "robot file, robot.lenght"
kind_key "sequences/case3.yaml" solve steps stpes "sequence, stpes"
kind_key "sequences/case3.yaml" solve tension_g tension_gg "sequence, steps[0].tension_gg"
kind_key "goals/c-shape.yaml" plan target targte "goal, targte"
kind_key "sweeps/fig7.yaml" sweep cases csaes "sweep, csaes"
kind_key "measurements/synthetic-60.yaml" calibrate readings readngs "measurements, readngs"
kind_key "studies/placement-3-small.yaml" study objectives objetcives "study, objetcives"

# ---------------------------------------------------------------- a file of another kind
# wrong_kind COMMAND FILE TEXT: COMMAND refuses FILE and names its kind and command
wrong_kind() {
  case $1 in
    study) run study "$2" -o "$tmp/s.csv" ;;
    draw) run draw "$2" -o "$tmp/d.svg" ;;
    *) run "$1" "$2" ;;
  esac
  expect_msg 2 "$3" "$(basename "$2") given to $1"
}
wrong_kind solve "$CFG/goals/c-shape.yaml" "this is a goal file (top-level key 'target'), not an input of 'lockplan solve': run 'lockplan plan $CFG/goals/c-shape.yaml'"
wrong_kind evaluate "$CFG/goals/c-shape.yaml" "run 'lockplan plan "
wrong_kind draw "$CFG/goals/c-shape.yaml" "run 'lockplan plan "
wrong_kind plan "$CFG/sequences/case3.yaml" "this is a sequence file (top-level key 'steps'), not an input of 'lockplan plan': run 'lockplan solve "
wrong_kind sweep "$CFG/measurements/synthetic-60.yaml" "this is a measurements file (top-level key 'readings')"
wrong_kind calibrate "$CFG/sweeps/fig7.yaml" "this is a sweep file (top-level key 'grid'), not an input of 'lockplan calibrate': run 'lockplan sweep "
wrong_kind plan "$CFG/studies/placement-3-small.yaml" "this is a study file (top-level key 'designs')"
wrong_kind study "$CFG/goals/c-shape.yaml" "this is a goal file"
wrong_kind solve "$CFG/robots/paper-b.yaml" "this is a robot file (top-level key 'robot'), not an input of 'lockplan solve': give it with --robot"
"$LOCKPLAN" solve "$CFG/sequences/case3.yaml" --format json -o report.json 2>/dev/null
wrong_kind solve report.json "this is a report written by lockplan (top-level key 'tool')"
# a file of the command's own kind with a real error gets no such line
printf 'robot: %s\nstpes: []\n' "$CFG/robots/paper-b.yaml" >own.yaml
run solve own.yaml
expect_msg 2 "did you mean 'steps'?" "a sequence with a misspelt key"
has "this is a" && fail "a sequence with a misspelt key is called another kind"

# ---------------------------------------------------------------- --tol floor
# paper-b: E 60 GPa, central rod r 0.5 mm, three passive rods r 0.25 mm, L 0.24 m
floor=$("$PY" -c 'import math
E, rc, rb, L = 60e9, 0.5e-3, 0.25e-3, 0.240
EI = E * math.pi / 4 * (rc**4 + 3 * rb**4)
print("%.2g" % (2.0**-52 * EI / L))')
run solve "$CFG/sequences/case3.yaml" --tol 1e-25
expect_msg 2 "the floor is $floor N*m = 2^-52 x EI/L" "--tol 1e-25 refused with the floor"
[ -s "$tmp/out" ] && fail "--tol 1e-25: something written to stdout"
above=$("$PY" -c "print(2 * $floor)")
run solve "$CFG/sequences/case3.yaml" --tol "$above"
if [ "$rc" -eq 2 ]; then fail "--tol $above (twice the floor) refused"; else
  pass "--tol twice the floor is tried (exit $rc)"; fi
run solve "$CFG/sequences/case3.yaml" --tol 1e-12
expect 0 "--tol 1e-12 converges"

# ---------------------------------------------------------------- stdout that cannot be written
full() {
  "$LOCKPLAN" "$@" >/dev/full 2>"$tmp/err"
  rc=$?
  expect_msg 3 "write failed" "$* > /dev/full"
}
full --version
full -v
full version
full --help
full help
full help solve
for c in solve evaluate sweep plan path draw calibrate study; do full "$c" --help; done
run --version
expect 0 "--version to a file"

# ---------------------------------------------------------------- a pipe's reader closes early
# closed_pipe RESTORE ARGS...: run lockplan with stdout a pipe whose read end
# is closed; RESTORE 1: SIGPIPE at its default (as a shell starts it), 0:
# ignored. Prints the exit code.
closed_pipe() {
  local restore=$1
  shift
  "$PY" - "$restore" "$LOCKPLAN" "$@" 2>"$tmp/err" <<'EOF'
import os, subprocess, sys
r, w = os.pipe()
os.close(r)
p = subprocess.run(sys.argv[2:], stdout=w, restore_signals=sys.argv[1] == "1")
print(p.returncode)
EOF
}
export LOCKPLAN_NO_TMPFILE=1
rc=$(closed_pipe 1 solve "$CFG/sequences/case3.yaml" -o piped.yaml --steps-csv -)
expect 141 "--steps-csv - into a closed pipe: SIGPIPE"
[ -s "$tmp/err" ] && fail "SIGPIPE: a message on stderr: $(cat "$tmp/err")"
no_stray piped.yaml
[ -e piped.yaml ] && fail "SIGPIPE before the report was complete: piped.yaml written"
rc=$(closed_pipe 0 solve "$CFG/sequences/case3.yaml" -o piped.yaml --steps-csv -)
expect_msg 3 "write failed: Broken pipe" "closed pipe with SIGPIPE ignored"
no_stray piped.yaml
rc=$(closed_pipe 1 solve "$CFG/sequences/case3.yaml")
expect 141 "a report into a closed pipe"
unset LOCKPLAN_NO_TMPFILE
"$LOCKPLAN" --help >help.txt
grep -q "141 *the reader of a pipe closed early" help.txt || fail "--help: no exit code 141"
grep -q "Pipes: when the reader of a pipe closes early" help.txt || fail "--help: no pipe rule"
"$LOCKPLAN" --dump-man lockplan.1
grep -q "Pipes: when the reader of a pipe closes early" lockplan.1 || fail "man page: no pipe rule"

finish
