#!/usr/bin/env bash
# cli_inputs.sh: every bad input is located. A robot: that cannot be opened
# is reported at the key that names it (sequence, goal, sweep), a directory
# given as input says so, a missing robot: has a line and column, and list
# indices in messages count from 0 as in the reports.
# Usage: bash cli_inputs.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_inputs.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_inputs.sh LOCKPLAN_BINARY SOURCE_DIR}

. "$(dirname "$0")/lib_cli.sh"

# has TEXT: the last run's stderr contains TEXT (fixed string)
has() { grep -qF -- "$1" "$tmp/err"; }

# expect_msg CODE TEXT DESCRIPTION
expect_msg() {
  if [ "$rc" -eq "$1" ] && has "$2"; then pass "$3 (exit $rc)"; else
    fail "$3: exit $rc (want $1), stderr lacks '$2'"; fi
}

cd "$tmp" || exit 1
printf 'robot: nope.yaml\nsteps:\n  - lock: [0]\n    tension: [1, 0, 0]\n' >seq.yaml
run solve seq.yaml
expect_msg 2 "seq.yaml:1:8: robot: cannot open nope.yaml: No such file or directory" \
  "sequence with a robot: that does not exist"

printf 'robot: nope.yaml\ntarget: {tip_direction: [0, 0, 1]}\n' >goal.yaml
if "$LOCKPLAN" help plan >/dev/null 2>&1; then
  run plan goal.yaml
  expect_msg 2 "goal.yaml:1:8: robot: cannot open nope.yaml: No such file or directory" \
    "goal with a robot: that does not exist"
fi

if "$LOCKPLAN" help sweep >/dev/null 2>&1; then
  sed 's|^robot: .*|robot: nope.yaml|' "$SRC/configs/sweeps/fig7.yaml" >sweep.yaml
  line=$(grep -n '^robot:' sweep.yaml | cut -d: -f1)
  run sweep sweep.yaml
  expect_msg 2 "sweep.yaml:$line:8: robot: cannot open nope.yaml: No such file or directory" \
    "sweep with a robot: that does not exist"
fi

# a robot file with an error inside: located there, and the naming key too
printf 'robot:\n  length: x\n' >badrobot.yaml
printf 'robot: badrobot.yaml\nsteps:\n  - lock: [0]\n    tension: [1, 0, 0]\n' >seq2.yaml
run solve seq2.yaml
expect_msg 2 "(robot: of seq2.yaml:1:8)" "an error inside the named robot names the sequence's key"
grep -q "^badrobot.yaml:" "$tmp/err" || fail "the robot's own error is not located in it"

mkdir -p adir
run solve adir
expect_msg 2 "adir: cannot open: Is a directory" "a directory as the sequence"
run solve "$SRC/configs/sequences/case1.yaml" --robot adir
expect_msg 2 "adir: cannot open: Is a directory" "a directory as --robot"

printf 'steps:\n  - lock: [0]\n    tension: [1, 0, 0]\n' >norobot.yaml
run solve norobot.yaml
expect_msg 2 "norobot.yaml:1:1: missing top-level key 'robot'" "a sequence without robot:"

# indices count from 0: the second step is steps[1]
printf 'robot: %s\nsteps:\n  - lock: [0]\n    tension: [1, 0, 0]\n  - lock: [5]\n    tension: [1, 0, 0]\n' \
  "$SRC/configs/robots/paper-a.yaml" >seq3.yaml
run solve seq3.yaml
expect_msg 2 "seq3.yaml:5:12: steps[1]: disk 5 has no locking mechanism" "0-based step index"
printf 'robot: %s\nsteps:\n  - lock: [0]\n    tension: [1, -1, 0]\n' "$SRC/configs/robots/paper-a.yaml" >seq4.yaml
run solve seq4.yaml
expect_msg 2 "seq4.yaml:4:18: steps[0].tension[1]: -1 N is outside the plausible range [0, 10000] N" "0-based list index"

finish
