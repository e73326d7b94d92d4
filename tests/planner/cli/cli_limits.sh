#!/usr/bin/env bash
# cli_limits.sh: the total work of a run is checked before it starts, every
# output path before any work, and a long report is streamed whole.
#  - a sweep beyond --max-runs or --max-work (fig7's cases over disks
#    500..512; 976,000 runs) is refused with exit 2 at the grid's
#    line:column, with the estimated runs, work, time and memory and the
#    option that raises it, and nothing is written;
#  - a plan whose search may score more than --max-structures lock-sequence
#    structures, or whose search.max_solves exceeds --max-solves, likewise;
#  - an output option (-o, --chart, --draw, --report, --summary) naming a
#    directory, or a file in a directory that does not exist or is a file,
#    is exit 3 with the option and the path, before the inputs are read (a
#    goal whose robot does not exist still gives 3, not 2) and before any
#    solve (no summary line on stderr);
#  - solve streams a 2,000-step report: YAML, JSON and CSV parse back with
#    every step (and the same numbers), and a write failure (/dev/full) is
#    exit 3 with no file left.
# Usage: bash cli_limits.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_limits.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_limits.sh LOCKPLAN_BINARY SOURCE_DIR}

. "$(dirname "$0")/lib_cli.sh"

has() { grep -qF -- "$1" "$tmp/err"; }
expect_msg() {
  if [ "$rc" -eq "$1" ] && has "$2"; then pass "$3 (exit $rc)"; else
    fail "$3: exit $rc (want $1), stderr lacks '$2'"; fi
}
lines() { wc -l <"$tmp/err" | tr -d ' '; }

cd "$tmp" || exit 1
ROBOT=$SRC/configs/robots/ideal-16.yaml

# ---------------------------------------------------------------- sweep limits
# fig7's four locked cases run for d = 1..n-1 and the unlocked one once, so
# disks 500..512 make sum (4 (n - 1) + 1) = 26273 runs; each step of an
# n-disk run weighs n^2: 1.35e10 disk^2-steps, beyond the default 1e9
sed "s|^robot: .*|robot: $ROBOT|; s|^  d: {from: 1, to: n-1}.*|  disks: {from: 500, to: 512}\n  d: {from: 1, to: n-1}|" \
  "$SRC/configs/sweeps/fig7.yaml" >big.yaml
line=$(grep -n '^  disks:' big.yaml | cut -d: -f1)
run sweep big.yaml -o big.csv --chart big.png
expect_msg 2 "big.yaml:$line:3: grid: 26273 runs of up to 512 disks, 1.35e+10 disk^2-steps of work (estimated: about" \
  "a sweep over disks 500..512"
has "exceed the limit of 1e+09 disk^2-steps; --max-work 1.35e+10 raises it" ||
  fail "disks 500..512: the limit and the option that raises it"
has "MB of memory)" || fail "disks 500..512: no memory estimate"
[ -e big.csv ] || [ -e big.png ] && fail "a refused sweep wrote output"

# 1000 x 976 grid points of one case: 976,000 runs, beyond the default 100,000
printf 'robot: %s\ngrid:\n  tension_scale: {from: 1, to: 2, count: 1000}\n  youngs_modulus: {from: 40e9, to: 80e9, count: 976}\ncases:\n  - name: a\n    steps:\n      - {lock: [0], tension: [1, 0, 0]}\n' \
  "$ROBOT" >many.yaml
run sweep many.yaml -o many.csv
expect_msg 2 "many.yaml:3:3: grid: 976000 runs of up to 16 disks" "a sweep of 976,000 runs"
has "exceed the limit of 100000 runs; --max-runs 976000 raises it" ||
  fail "976,000 runs: the limit and the option that raises it"
[ -e many.csv ] && fail "a refused sweep wrote its CSV"

# the flags: fig7 has 61 runs and (60 x 2 + 1) x 16^2 = 30976 disk^2-steps
run sweep "$SRC/configs/sweeps/fig7.yaml" --max-runs 60 -o f.csv
expect_msg 2 "grid: 61 runs of up to 16 disks, 3.1e+04 disk^2-steps" "fig7 beyond --max-runs 60"
has "exceed the limit of 60 runs; --max-runs 61 raises it" || fail "--max-runs 60: message"
run sweep "$SRC/configs/sweeps/fig7.yaml" --max-work 30975 -o f.csv
expect_msg 2 "exceed the limit of 3.1e+04 disk^2-steps; --max-work 3.1e+04 raises it" \
  "fig7 beyond --max-work 30975"
run sweep "$SRC/configs/sweeps/fig7.yaml" --max-runs 61 --max-work=30976 -o f.csv
expect 0 "fig7 at exactly --max-runs 61 --max-work 30976"
for bad in "--max-runs 0" "--max-runs x" "--max-runs 2000000" "--max-work -1"; do
  run sweep "$SRC/configs/sweeps/fig7.yaml" $bad -o f.csv
  expect 2 "sweep $bad"
done

# ---------------------------------------------------------------- plan limits
# the oracle over ideal-16's 17 mechanisms for 4 steps scores every chain of
# lock sets: 7.295e6 structures (tests/planner/search/test_plan_size.c checks the
# count), beyond the default 100,000; a solve budget beyond 1,000,000 too
printf 'robot: %s\ntarget: {tip_direction: [0.3, 0, 1]}\nlimits: {steps: 4}\nsearch: {exhaustive: true}\n' \
  "$ROBOT" >oracle.yaml
run plan oracle.yaml -o oracle.out.yaml
expect_msg 2 "oracle.yaml:3:17: limits.steps: 7.295e+06 lock-sequence structures of up to 4 steps over 17 mechanisms (estimated:" \
  "an oracle search of 7.3e6 structures"
has "exceed the limit of 100000; fewer steps or mechanisms, the beam instead of the oracle, or --max-structures 7.3e+06, allow it" ||
  fail "oracle: the limit and what allows it"
[ -e oracle.out.yaml ] && fail "a refused plan wrote its output"
printf 'robot: %s\ntarget: {tip_direction: [0.3, 0, 1]}\nsearch: {max_solves: 2000000000}\n' "$ROBOT" >budget.yaml
run plan budget.yaml -o budget.out.yaml
expect_msg 2 "budget.yaml:3:22: search.max_solves: 2000000000 model solves exceed the limit of 1000000; --max-solves 2000000000 raises it" \
  "a solve budget beyond the limit"
# s-shape-stiff: mechanisms 0, 8, 16 and 2 steps: 1 + C(3,2) + C(3,3) = 5 structures
GOAL=$SRC/configs/goals/s-shape-stiff.yaml
run plan "$GOAL" --max-structures 4 -o s.yaml
expect_msg 2 "limits.steps: 5 lock-sequence structures of up to 2 steps over 3 mechanisms" \
  "s-shape-stiff beyond --max-structures 4"
run plan "$GOAL" --max-structures 5 --max-solves=20000 -o s.yaml
expect 0 "s-shape-stiff at exactly --max-structures 5, --max-solves 20000"
for bad in "--max-solves 0" "--max-structures x"; do
  run plan "$GOAL" $bad -o s.yaml
  expect 2 "plan $bad"
done

# ---------------------------------------------------------------- output paths
SEQ=$SRC/configs/sequences/case1.yaml
mkdir adir d.png
: >afile
# out_fault CODE-TEXT DESCRIPTION ARGS...: exit 3, one line naming option and path
out_fault() {
  local text=$1 what=$2
  shift 2
  run "$@"
  if [ "$rc" -eq 3 ] && has "$text" && [ "$(lines)" -eq 1 ]; then pass "$what (exit 3)"; else
    fail "$what: exit $rc (want 3), or stderr lacks '$text' or has more than one line"
  fi
}
out_fault "lockplan solve: -o /nonexistent/x.yaml: directory /nonexistent does not exist" \
  "solve -o in a directory that does not exist" solve "$SEQ" -o /nonexistent/x.yaml
out_fault "lockplan solve: -o adir: is a directory" "solve -o a directory" solve "$SEQ" -o adir
out_fault "lockplan evaluate: -o afile/x.yaml: afile is not a directory" \
  "evaluate -o under a file" evaluate "$SEQ" -o afile/x.yaml
out_fault "lockplan sweep: --chart /nonexistent/c.png: directory /nonexistent does not exist" \
  "sweep --chart" sweep "$SRC/configs/sweeps/fig7.yaml" -o s.csv --chart /nonexistent/c.png
[ -e s.csv ] && fail "sweep wrote its CSV although a chart cannot be written"
out_fault "lockplan path: --draw d.png: is a directory" "path --draw a directory" \
  path "$SRC/configs/sequences/obstacle-demo.yaml" -o p.yaml --draw d.png
out_fault "lockplan draw: -o /nonexistent/d.svg" "draw -o" draw "$SEQ" -o /nonexistent/d.svg
out_fault "lockplan calibrate: --report /nonexistent/r.yaml" "calibrate --report" \
  calibrate "$SRC/configs/measurements/synthetic-60.yaml" --report /nonexistent/r.yaml
# plan: no solve happens (the one line is the refusal, not "goal reached"),
# and the check comes before the goal is read: a goal whose robot does not
# exist still gives exit 3
out_fault "lockplan plan: -o /nonexistent/x.yaml: directory /nonexistent does not exist" \
  "plan -o /nonexistent/x.yaml" plan "$GOAL" -o /nonexistent/x.yaml
has "goal reached" && fail "plan -o /nonexistent: a plan was made"
out_fault "lockplan plan: --draw /nonexistent/p.png" "plan --draw /nonexistent" \
  plan "$GOAL" -o plan.yaml --draw /nonexistent/p.png
[ -e plan.yaml ] && fail "plan wrote its plan although --draw cannot be written"
printf 'robot: nope.yaml\ntarget: {tip_direction: [0, 0, 1]}\n' >nogoal.yaml
out_fault "lockplan plan: -o /nonexistent/x.yaml" "the output is checked before the goal is read" \
  plan nogoal.yaml -o /nonexistent/x.yaml
if [ "$(id -u)" -ne 0 ]; then
  mkdir ro && chmod a-w ro
  out_fault "lockplan solve: -o ro/x.yaml: directory ro is not writable" \
    "solve -o in a read-only directory" solve "$SEQ" -o ro/x.yaml
fi
run solve "$SEQ" -o -
expect 0 "solve -o - (stdout) passes the check"

# ---------------------------------------------------------------- streamed reports
# 2,000 steps of the unlocked robot under a tension that cycles through
# 0.0..2.9 N on tendon 1: every step converges (the same equilibria as the
# solver's own tests), and the three formats hold all of them
{
  echo "robot: $SRC/configs/robots/paper-a.yaml"
  echo "steps:"
  for i in $(seq 0 1999); do printf '  - lock: [0]\n    tension: [%d.%d, 0, 0]\n' $((i % 3)) $((i % 10)); done
} >seq-long.yaml
for f in yaml json csv; do
  run solve seq-long.yaml -o "long.$f"
  expect 0 "solve of 2,000 steps into long.$f"
done
"$PY" - <<'PYEOF' && pass "YAML, JSON and CSV reports agree step by step" || fail "streamed reports differ"
import csv, json, yaml
y = yaml.safe_load(open("long.yaml"))
j = json.load(open("long.json"))
for r in (y, j):
    assert r["converged"] is True and r["sequence"]["n_step"] == 2000
    assert len(r["steps"]) == 2000
    assert [s["index"] for s in r["steps"]] == list(range(2000))
    assert all(s["converged"] and len(s["disks"]) == 17 for s in r["steps"])
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k not in ("solve_time_s", "time_s")}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o
assert strip(y) == strip(j)
rows = list(csv.reader(open("long.csv")))
assert rows[0][0] == "step" and len(rows) == 1 + 2000 * 17
last = j["steps"][-1]["disks"][-1]["position"]
assert rows[-1][:3] == ["2000", "16", "1"] and [float(x) for x in rows[-1][3:6]] == last
PYEOF

# a write that fails while streaming: exit 3, and nothing else is left
if [ -w /dev/full ]; then
  run solve seq-long.yaml -o /dev/full
  expect_msg 3 "lockplan solve: report not written: No space left on device" \
    "a report streamed into a full device"
fi
run solve seq-long.yaml --format json -o adir/long.json
expect 0 "solve into a file in a subdirectory"
ls adir | grep -qv '^long.json$' && fail "a temporary file is left next to adir/long.json"

finish
