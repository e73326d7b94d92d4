#!/usr/bin/env bash
# cli_path.sh: drives `lockplan path` end to end on the shipped obstacle
# scene: help and usage, exit codes (0 every transition has a path, 1 one has
# none and nothing is written, 2 bad input), the written sequence (a path:
# in every step, robot: relative to the output) replayed by `lockplan solve`,
# the same file for the same seed (0 is 2^32-1), nothing on stdout when
# writing to a file.
# Usage: bash cli_path.sh LOCKPLAN_BINARY SOURCE_DIR
set -u


LOCKPLAN=${1:?usage: cli_path.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_path.sh LOCKPLAN_BINARY SOURCE_DIR}
SEQ="$SRC/configs/sequences/obstacle-demo.yaml"
ROBOT="$SRC/configs/robots/paper-a.yaml"

. "$(dirname "$0")/lib_cli.sh"

# robot_ok FILE: its robot: names the robot file as seen from FILE's directory
robot_ok() {
  local r
  r=$(sed -n 's/^robot: "\(.*\)"$/\1/p' "$1")
  case "$r" in
    /*) ;;
    "") return 1 ;;
    *) r="$(dirname "$1")/$r" ;;
  esac
  cmp -s "$r" "$ROBOT"
}

if ! "$LOCKPLAN" help path >/dev/null 2>&1; then
  echo "lockplan path is not in this build: nothing to test"
  exit 0
fi

# ---------------------------------------------------------------- help, usage
for args in "help path" "path --help" "path -h"; do
  # shellcheck disable=SC2086
  run $args
  expect 0 "lockplan $args"
  [ -s "$tmp/out" ] || fail "lockplan $args: no help on stdout"
  grep -q -- "--planner" "$tmp/out" || fail "lockplan $args: help does not mention --planner"
  grep -q "RRTConnect" "$tmp/out" || fail "lockplan $args: help does not list the planners"
done
run --help
grep -q "path" "$tmp/out" || fail "top-level help does not list path"

for args in "path" "path $SEQ --planner NoSuch" "path $SEQ --time 0" "path $SEQ --seed -1" \
  "path $SEQ --seed 4294967296" "path $SEQ --quiet=1" \
  "path $SEQ --tension-max x" "path $SEQ --bogus" "path $SEQ $SEQ" "path $SEQ --time"; do
  # shellcheck disable=SC2086
  run $args
  expect 2 "lockplan $args"
  [ -s "$tmp/out" ] && fail "lockplan $args: wrote to stdout"
done

# ---------------------------------------------------------------- a run
run path "$SEQ" -o "$tmp/a.yaml" --seed 3
expect 0 "path obstacle-demo"
[ -s "$tmp/out" ] && fail "path -o: wrote to stdout"
[ -s "$tmp/a.yaml" ] || fail "path -o: no output file"
grep -qF "steps[1]: straight interpolation invalid" "$tmp/err" ||
  fail "path: the summary does not say the straight path of step 2 is invalid"
grep -q "collision with obstacle 1" "$tmp/err" || fail "path: the summary does not name the ball"
n_path=$(grep -c "^    path:" "$tmp/a.yaml")
[ "$n_path" -eq 3 ] || fail "path: $n_path steps with a path, want 3"
robot_ok "$tmp/a.yaml" || fail "path: robot: does not name the robot from the output's directory"
grep -q "^obstacles:" "$tmp/a.yaml" || fail "path: the scene was not kept"

# the same seed gives the same file
run path "$SEQ" -o "$tmp/b.yaml" --seed 3 --quiet
expect 0 "path obstacle-demo again"
[ -s "$tmp/err" ] && fail "path --quiet: wrote to stderr"
cmp -s "$tmp/a.yaml" "$tmp/b.yaml" && pass "same seed, same file" || fail "same seed, different files"

# --seed has plan's range, 0..2^32-1: OMPL takes 1..2^32-1 and counts its
# seeds modulo 2^32-1, so 0 is the seed 2^32-1 (not OMPL's "seed 0 ignored")
run path "$SEQ" -o "$tmp/s0.yaml" --seed 0 --quiet
expect 0 "path --seed 0"
run path "$SEQ" -o "$tmp/smax.yaml" --seed=4294967295 --quiet
expect 0 "path --seed=4294967295"
cmp -s "$tmp/s0.yaml" "$tmp/smax.yaml" && pass "--seed 0 is the seed 4294967295" ||
  fail "--seed 0 and 4294967295 give different paths"

# solve replays the paths
run solve "$tmp/a.yaml" --format json
expect 0 "solve the planned sequence"
"$PY" - "$tmp/out" <<'EOF' || fail "solve: the report has no replayed path in some step"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["converged"]
for s in r["steps"]:
    assert len(s["path"]) >= 2 and all(w["converged"] for w in s["path"])
assert len(r["steps"][1]["path"]) >= 3  # step 2 goes round the ball
EOF

# another planner
run path "$SEQ" -o "$tmp/c.yaml" --planner BITstar --quiet
expect 0 "path --planner BITstar"

# written next to the input, robot: stays relative
cp "$SEQ" "$tmp/seq.yaml"
cp "$ROBOT" "$tmp/robot.yaml"
sed -i "s|^robot: .*|robot: robot.yaml|" "$tmp/seq.yaml"
mkdir -p "$tmp/sub"
run path "$tmp/seq.yaml" -o "$tmp/sub/out.yaml" --quiet
expect 0 "path into a subdirectory"
robot_ok "$tmp/sub/out.yaml" || fail "path into a subdirectory: robot: not usable from there"
grep -q '^robot: "\.\./robot.yaml"' "$tmp/sub/out.yaml" || fail "path into a subdirectory: robot: not relative"
run solve "$tmp/sub/out.yaml" --format json
expect 0 "solve the output from its own directory"

# ---------------------------------------------------------------- no path
# a ball where step 1 ends: the goal state is invalid, nothing is written
sed "s|  - sphere: {center: \[0.055, 0.083, 0.212\], radius: 0.02}|  - sphere: {center: [0.154, 0, 0.161], radius: 0.01}|" \
  "$tmp/seq.yaml" >"$tmp/blocked.yaml"
run path "$tmp/blocked.yaml" -o "$tmp/none.yaml"
expect 1 "path with an unreachable step"
[ -e "$tmp/none.yaml" ] && fail "path with no path: an output file was written"
grep -qF "steps[0]: no tension path into it: the goal state is invalid: collision" "$tmp/err" ||
  fail "path with no path: no reason given"
ls "$tmp"/none.yaml.?????? >/dev/null 2>&1 && fail "path with no path: temporary file left"

# a tension bound below a step's tension is bad input
run path "$SEQ" --tension-max 2 -o "$tmp/d.yaml"
expect 2 "path --tension-max below the steps"
grep -q "above tension_max" "$tmp/err" || fail "path --tension-max: no reason given"

# a bad obstacle is reported at its line and column
sed "s|radius: 0.02}|radius: -0.02}|" "$tmp/seq.yaml" >"$tmp/bad.yaml"
run path "$tmp/bad.yaml"
expect 2 "path with a bad obstacle"
grep -q "bad.yaml:17:[0-9]*: obstacles\[0\].sphere.radius" "$tmp/err" ||
  fail "bad obstacle: no FILE:LINE:COL"

finish
