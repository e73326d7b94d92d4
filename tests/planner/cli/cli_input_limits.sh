#!/usr/bin/env bash
# cli_input_limits.sh: what an input file may hold is checked while it is
# read (issue 23, item 2; docs/limits.md): a scene's obstacles, a tension
# path's waypoints and a measurements file's readings are refused at the
# first item past their limit with its FILE:LINE:COL, each limit has an
# option that raises it, and a time limit covers reading the input.
# Small versions of the issue's cases (tests/bench/big_inputs.sh measures the
# large ones).
# Usage: bash cli_input_limits.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_input_limits.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_input_limits.sh LOCKPLAN_BINARY SOURCE_DIR}

. "$(dirname "$0")/lib_cli.sh"

has() { grep -qF -- "$1" "$tmp/err"; }
expect_msg() {
  if [ "$rc" -eq "$1" ] && has "$2"; then pass "$3"; else fail "$3: exit $rc, want $1 and '$2'"; fi
}
cd "$tmp" || exit 1
robot="$SRC/configs/robots/paper-a.yaml"

# 1,200 obstacles: refused at obstacles[1000] (line 1003), by solve and path
"$PY" "$SRC/tests/bench/gen_big_inputs.py" --dir "$tmp/big" --robot "$robot" --n 1200 \
  --readings 1100 >/dev/null || fail "generator"
run solve big/obstacles.yaml -o o.yaml
expect_msg 2 "big/obstacles.yaml:1003:5: obstacles[1000]: more than 1000 obstacles (the limit; --max-obstacles raises it)" \
  "solve: obstacles beyond the limit"
[ -e o.yaml ] && fail "obstacles: output written"
run path big/obstacles.yaml -o o.yaml
expect_msg 2 "big/obstacles.yaml:1003:5: obstacles[1000]" "path: obstacles beyond the limit"
run solve big/obstacles.yaml --max-obstacles 1200 -o o.yaml
expect 0 "--max-obstacles 1200 lets them in"
# steps, loads, waypoints
run solve big/steps.yaml --max-steps 1000 -o o.yaml
expect_msg 2 "big/steps.yaml:1003:5: steps[1000]: more than 1000 steps (the limit; --max-steps raises it)" \
  "steps beyond --max-steps"
run solve big/loads.yaml -o o.yaml
expect_msg 2 "big/loads.yaml:14:9: steps[0].loads[8]: more than 8 loads in a step (the limit)" \
  "loads beyond the limit of a step"
run solve big/waypoints.yaml --max-waypoints 1000 -o o.yaml
expect_msg 2 "big/waypoints.yaml:1007:9: steps[1].path[1000]: more than 1000 waypoints in a path (the limit; --max-waypoints raises it)" \
  "waypoints beyond --max-waypoints"
# readings: calibrate and draw
run calibrate big/readings.yaml -o r.yaml
expect_msg 2 "big/readings.yaml:4003:5: readings[1000]: more than 1000 readings (the limit; --max-readings raises it)" \
  "calibrate: readings beyond the limit"
run draw big/readings.yaml -o r.svg
expect_msg 2 "big/readings.yaml:4003:5: readings[1000]" "draw: readings beyond the limit"
# the tree's budget
run solve big/steps.yaml --max-input-mb 1 -o o.yaml
expect_msg 2 "the file's YAML tree exceeds 1 MB (the limit; --max-input-mb raises it)" "--max-input-mb 1"
for bad in 0 x -1 1e7; do
  run solve big/steps.yaml --max-input-mb "$bad"
  expect 2 "--max-input-mb $bad"
done
for opt in --max-obstacles --max-waypoints; do
  run solve big/steps.yaml "$opt" 0
  expect 2 "$opt 0"
done
run calibrate big/readings.yaml --max-readings x
expect 2 "--max-readings x"
# --help lists them with their defaults
run solve --help
grep -qF -- "--max-obstacles N" "$tmp/out" && grep -qF "(default: 1000)" "$tmp/out" &&
  pass "solve --help lists --max-obstacles" || fail "solve --help: --max-obstacles"
run calibrate --help
grep -qF -- "--max-readings N" "$tmp/out" && pass "calibrate --help lists --max-readings" ||
  fail "calibrate --help: --max-readings"

finish
