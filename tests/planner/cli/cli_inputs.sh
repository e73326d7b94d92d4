#!/usr/bin/env bash
# cli_inputs.sh: every bad input is located, and the command line is one.
# A robot: that cannot be opened is reported at the key that names it
# (sequence, goal, sweep), a directory given as input says so, a missing
# robot: has a line and column, list indices in messages count from 0 as in
# the reports, a sequence longer than --max-steps is refused before any
# solve; version and -v answer, -o FILE.json writes JSON, and YAML numbers
# are the shortest that read back exactly; plan --robot overrides the goal's
# robot, -o - is refused where stdout cannot take the output.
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

# the run cap and a missing robot are located too
if "$LOCKPLAN" help sweep >/dev/null 2>&1; then
  printf 'robot: %s\ngrid:\n  tension_scale: {from: 1, to: 2, count: 1000}\n  youngs_modulus: {from: 40e9, to: 80e9, count: 1000}\n  friction: [0.0, 0.1]\ncases:\n  - name: a\n    steps:\n      - {lock: [0], tension: [1, 0, 0]}\n' \
    "$SRC/configs/robots/ideal-16.yaml" >runs.yaml
  run sweep runs.yaml -o runs.csv
  expect_msg 2 "runs.yaml:3:3: grid: 2000000 runs of up to 16 disks" "a sweep beyond the run cap"
  sed 1d runs.yaml >norobot-sweep.yaml
  run sweep norobot-sweep.yaml -o runs.csv
  expect_msg 2 "norobot-sweep.yaml:1:1: robot: missing" "a sweep without a robot"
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

# the step limit: refused at the first step beyond it, raised by --max-steps
{
  echo "robot: $SRC/configs/robots/paper-a.yaml"
  echo "steps:"
  for i in 1 2 3 4; do printf '  - lock: [0]\n    tension: [0.%d, 0, 0]\n' "$i"; done
} >four.yaml
run solve four.yaml --max-steps 3 -o four.out.yaml
expect_msg 2 "four.yaml:9:5: steps[3]: more than 3 steps (the limit; --max-steps raises it)" \
  "a sequence beyond --max-steps, refused while it is read"
[ -e four.out.yaml ] && fail "--max-steps: output written"
run solve four.yaml --max-steps=4 -o four.out.yaml
expect 0 "--max-steps=4 lets four steps through"
for bad in 0 x -1; do
  run solve four.yaml --max-steps "$bad"
  expect 2 "--max-steps $bad"
done

for v in version -v --version; do
  run $v
  if [ "$rc" -eq 0 ] && grep -q "^lockplan [0-9]" "$tmp/out"; then pass "lockplan $v"; else
    fail "lockplan $v: exit $rc"; fi
done

# the format from the extension; an explicit --format wins
run solve "$SRC/configs/sequences/case1.yaml" -o r.json
"$PY" -c 'import json, sys; json.load(open(sys.argv[1]))' r.json 2>/dev/null ||
  fail "-o r.json is not JSON"
run solve "$SRC/configs/sequences/case1.yaml" -o r.csv
head -1 r.csv | grep -q "^step,disk,converged" || fail "-o r.csv is not CSV"
run solve "$SRC/configs/sequences/case1.yaml" -o r2.json --format yaml
head -1 r2.json | grep -q "^---" || fail "--format yaml does not win over .json"
run evaluate "$SRC/configs/sequences/case1.yaml" -o r.csv
expect 2 "evaluate -o r.csv (no CSV report)"

# shortest round-trip numbers: the robot's 0.240 m is 0.24 in YAML and JSON,
# and every number reads back to the double it was
run solve "$SRC/configs/sequences/case1.yaml" -o r.yaml
grep -q "^  length: 0.24$" r.yaml || fail "YAML length is not printed as 0.24"
grep -q '^    "length": 0.24,$' r.json || fail "JSON length is not printed as 0.24"
# the sequence's gravity comes back in the JSON report as the shortest text
# of the very double the file gave (17 digits where they are needed)
sed 's|^gravity: .*|gravity: [0.30000000000000004, 5e-324, -9.80665]|' \
  "$SRC/configs/sequences/case1.yaml" >grav.yaml
sed -i "s|^robot: .*|robot: $SRC/configs/robots/paper-a.yaml|" grav.yaml
run solve grav.yaml -o grav.json
expect 0 "solve with an odd gravity"
"$PY" - grav.json <<'PYEOF' && pass "JSON gravity: shortest text, the same doubles bit for bit" || fail "JSON gravity numbers"
import json, re, sys
text = open(sys.argv[1]).read()
g = re.search(r'"gravity": \[([^]]*)\]', text).group(1).split(",")
tokens = [t.strip() for t in g]
assert tokens == ["0.30000000000000004", "5e-324", "-9.80665"], tokens
want = [0.30000000000000004, 5e-324, -9.80665]
got = json.loads(text)["sequence"]["gravity"]
assert [x.hex() for x in got] == [x.hex() for x in want]
PYEOF
"$PY" - r.yaml r.json <<'PYEOF' && pass "YAML numbers round-trip to the JSON report's" || fail "YAML numbers differ from JSON"
import json, sys, yaml
y = yaml.safe_load(open(sys.argv[1]))
j = json.load(open(sys.argv[2]))
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k not in ("solve_time_s", "time_s")}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o
assert strip(y["steps"]) == strip(j["steps"])
PYEOF

# a rank-deficient compliance (ideal-16 locked on [1, 16]: the whole robot
# held, tendon 1 pulled) is flagged, and cmi6 and cmi6_mm are both null (as
# the units text says);
# the unlocked robot's is not singular
if "$LOCKPLAN" help evaluate >/dev/null 2>&1; then
  printf 'robot: %s\nsteps:\n  - {lock: [1, 16], tension: [5.3861, 0, 0]}\n  - {lock: [0], tension: [5.3861, 0, 0]}\n' \
    "$SRC/configs/robots/ideal-16.yaml" >sing.yaml
  run solve sing.yaml --compliance -o sing.json
  expect 0 "solve --compliance of a singular compliance"
  "$PY" - sing.json <<'PYEOF' && pass "singular compliance flagged, cmi6 = cmi6_mm = null" || fail "singular compliance"
import json, sys
s = json.load(open(sys.argv[1]))["steps"]
a, b = s[0]["compliance"], s[1]["compliance"]
assert a["singular"] is True and a["rank"] < 6 and a["cmi6"] is None and a["cmi6_mm"] is None
assert a["cmi6_below_floor"] is True
assert a["log10_cmi6"] is None and a["log10_cmi6_mm"] is None
# the units text says what the values are: null, not 0 (issue 23)
u = a["units"]
for k in ("singular", "singular3", "log10_cmi6", "cmi6", "cmi3"):
    assert "= 0" not in u[k] and "null" in u[k], (k, u[k])
assert b["singular"] is False and b["rank"] == 6
assert abs(b["cmi6"] - b["cmi6_mm"]) <= 1e-9 * b["cmi6"]
assert all(t["constraint_within_tolerance"] for t in s)
PYEOF
  # evaluate compares final shapes: one step, the singular one
  head -3 sing.yaml >sing1.yaml
  run evaluate sing1.yaml -o sing-eval.json
  "$PY" - sing-eval.json <<'PYEOF' && pass "evaluate's cmi block says singular, rank 5" || fail "evaluate: singular flag"
import json, sys
c = json.load(open(sys.argv[1]))["cmi"]["sequence"]
assert c["singular"] is True and c["rank"] == 5 and c["cmi6"] is None and c["cmi6_mm"] is None
PYEOF
fi

# plan -o: one summary line; --time and --time-limit on both plan and path
if "$LOCKPLAN" help plan >/dev/null 2>&1; then
  run plan "$SRC/configs/goals/s-shape-stiff.yaml" --time 600 -o plan.yaml
  expect 0 "plan --time (alias of --time-limit)"
  if [ "$(wc -l <"$tmp/err")" -eq 1 ] && has "goal reached:" && has "written to plan.yaml"; then
    pass "plan -o prints a one-line summary"
  else fail "plan -o summary"; fi
  grep -q "^    time_limit_s: 600.0$" plan.yaml || fail "plan --time not in the plan's search block"
  # plan --robot overrides the goal's robot: (here one that does not exist),
  # and the plan names the robot it used, as seen from its directory
  sed 's|^robot: .*|robot: nope.yaml|' "$SRC/configs/goals/s-shape-stiff.yaml" >goal-nope.yaml
  mkdir -p sub
  run plan goal-nope.yaml --robot "$SRC/configs/robots/paper-a.yaml" -o sub/plan-r.yaml
  expect 0 "plan --robot over a goal whose robot: does not exist"
  r=$(sed -n 's/^robot: "\(.*\)"$/\1/p' sub/plan-r.yaml)
  case "$r" in /*) ;; *) r="sub/$r" ;; esac
  cmp -s "$r" "$SRC/configs/robots/paper-a.yaml" && pass "plan --robot: the plan names that robot" ||
    fail "plan --robot: robot: is '$r'"
  run solve sub/plan-r.yaml -o /dev/null
  expect 0 "the plan made with --robot replays"
  run plan "$SRC/configs/goals/s-shape-stiff.yaml" --robot nope.yaml
  expect_msg 2 "nope.yaml" "plan --robot with a robot that does not exist"
  # a target beyond the backbone's length: said to be out of reach
  run plan "$SRC/configs/goals/unreachable.yaml" -o unreached.yaml
  expect_msg 4 "the target of disk 16 lies beyond the robot's reach (0.255 m from the base" \
    "an out-of-reach target is said to be one"
  run path "$SRC/configs/sequences/obstacle-demo.yaml" --time-limit 600 -o path.yaml
  expect 0 "path --time-limit (alias of --time)"
  # solve does not check a scene: it says so for steps without a path
  run solve "$SRC/configs/sequences/obstacle-demo.yaml" -o od.yaml
  expect_msg 0 "note: 3 obstacles and the workspace are not checked by solve" \
    "solve notes the scene it does not check"
  run solve path.yaml -o od2.yaml
  if [ "$rc" -eq 0 ] && ! has "note:"; then pass "no note when every step has its path"; else
    fail "solve of a path-planned sequence: exit $rc or a note"; fi
fi

# -o - where stdout cannot take it: calibrate's report is on stdout unless
# --report, study's results need a file for --resume
run calibrate "$SRC/configs/measurements/synthetic-60.yaml" -o -
expect_msg 2 "the report is on stdout too" "calibrate -o - without --report"
run study "$SRC/configs/studies/placement-3-small.yaml" -o -
expect_msg 2 "the results need a file" "study -o -"
[ -e ./-.part ] && fail "study -o -: wrote -.part"

# no path within the budget although start and goal are valid: the demo's
# step 1 -> 2 goes round a ball, which one validity check cannot find
if "$LOCKPLAN" help path >/dev/null 2>&1; then
  run path "$SRC/configs/sequences/obstacle-demo.yaml" --max-checks 1 -o nopath.yaml
  expect_msg 1 "steps[1]: no tension path into it: no valid path within 5 s or 1 checks" \
    "a transition without a path within the check budget"
  has "state is invalid" && fail "no-path case: start or goal reported invalid"
  [ -e nopath.yaml ] && fail "no-path case: output written"
  no_stray nopath.yaml
fi

finish
