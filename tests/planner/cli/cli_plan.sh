#!/usr/bin/env bash
# cli_plan.sh: drives `lockplan plan` end to end: help and usage, exit codes
# (0 reached, 4 not reached with the closest plan written, 2 bad input),
# FILE:LINE:COL messages for bad goals (also a robot that cannot be loaded,
# at the goal's robot: key), the plan file as a sequence that `lockplan
# solve` replays to the shape the plan reports (also from another
# directory), its plan: block (YAML and JSON), determinism, atomic -o.
# Usage: bash cli_plan.sh LOCKPLAN_BINARY SOURCE_DIR
set -u


LOCKPLAN=${1:?usage: cli_plan.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_plan.sh LOCKPLAN_BINARY SOURCE_DIR}
GOAL="$SRC/configs/goals/s-shape-stiff.yaml"
LOCKPLAN=$(readlink -f "$LOCKPLAN") # the replay runs from another directory

. "$(dirname "$0")/lib_cli.sh"

# ---------------------------------------------------------------- help, usage
for args in "plan --help" "plan -h" "help plan"; do
  # shellcheck disable=SC2086
  run $args
  expect 0 "lockplan $args"
  grep -q -- "--format" "$tmp/out" || fail "lockplan $args: no help on stdout"
done
run --help
grep -q "plan .*(not available" "$tmp/out" && fail "top-level help: plan not available"

for args in "plan" "plan --bogus $GOAL" "plan $GOAL --format csv" "plan $GOAL --format" \
  "plan $GOAL $GOAL"; do
  # shellcheck disable=SC2086
  run $args
  expect 2 "bad arguments: $args"
  [ -s "$tmp/out" ] && fail "bad arguments: $args: wrote to stdout"
done

# ---------------------------------------------------------------- bad goals
printf 'robot: %s\ntarget:\n  disks: [{disk: 8, position: [0, 0]}]\n' \
  "$SRC/configs/robots/paper-a.yaml" >"$tmp/bad.yaml"
run plan "$tmp/bad.yaml" -o "$tmp/never.yaml"
expect 2 "malformed goal"
grep -Eq "^$tmp/bad.yaml:3:[0-9]+: " "$tmp/err" && pass "malformed goal: FILE:LINE:COL" ||
  fail "malformed goal: no FILE:LINE:COL message"
[ -e "$tmp/never.yaml" ] && fail "malformed goal: an output file was written"
no_stray "$tmp/never.yaml"

printf 'robot: %s\ntarget:\n  disks: [{disk: 17, position: [0, 0, 0.2]}]\n' \
  "$SRC/configs/robots/paper-a.yaml" >"$tmp/bad_disk.yaml"
echo keep >"$tmp/keep.yaml"
run plan "$tmp/bad_disk.yaml" -o "$tmp/keep.yaml"
expect 2 "disk beyond the robot"
grep -Eq "^$tmp/bad_disk.yaml:3:[0-9]+: .*1\.\.16" "$tmp/err" || fail "disk beyond the robot: message"
[ "$(cat "$tmp/keep.yaml")" = keep ] || fail "bad goal changed an existing output file"

printf 'robot: nowhere.yaml\ntarget: {tip_direction: [0, 0, 1]}\n' >"$tmp/no_robot.yaml"
run plan "$tmp/no_robot.yaml"
expect 2 "missing robot file"
grep -Eq "^$tmp/no_robot.yaml:1:8: robot: " "$tmp/err" || fail "missing robot: not at robot: key"

# a goal without robot: takes --robot's; without either it is an input error
printf 'target: {tip_direction: [0, 0, 1]}\nlimits: {steps: 1}\n' >"$tmp/robotless.yaml"
run plan "$tmp/robotless.yaml"
expect 2 "goal without robot: and no --robot"
grep -Eq "^$tmp/robotless.yaml:1:1: robot: missing" "$tmp/err" || fail "robotless goal: message"
run plan "$tmp/robotless.yaml" --robot "$SRC/configs/robots/paper-a.yaml" -o "$tmp/robotless-plan.yaml"
expect 0 "goal without robot:, with --robot"
grep -q "paper-a.yaml" "$tmp/robotless-plan.yaml" || fail "robotless goal: the plan does not name --robot's file"

printf 'robot: %s\ntarget: {tip_direction: [0, 0, 1]}\nlimits: {mechanisms: [0, 5]}\n' \
  "$SRC/configs/robots/paper-a.yaml" >"$tmp/bad_mech.yaml"
run plan "$tmp/bad_mech.yaml"
expect 2 "mechanism not on the robot"
grep -Eq "^$tmp/bad_mech.yaml:3:[0-9]+: .*no locking mechanism" "$tmp/err" ||
  fail "mechanism not on the robot: message"

run plan "$tmp/does-not-exist.yaml"
expect 2 "missing goal file"

if [ ! -f "$GOAL" ]; then
  echo "FAIL: $GOAL is missing; the remaining checks need the shipped goals"
  exit 1
fi

# ---------------------------------------------------------------- a reached goal
mkdir -p "$tmp/sub/dir"
run plan "$GOAL" -o "$tmp/sub/dir/plan.yaml"
expect 0 "plan s-shape-stiff -o"
[ -s "$tmp/out" ] && fail "-o: plan also went to stdout"
no_stray "$tmp/sub/dir/plan.yaml"
# solve replays it, from another working directory too (robot: is relative to the plan)
(cd "$tmp" && "$LOCKPLAN" solve sub/dir/plan.yaml --format json >"$tmp/replay.json" 2>"$tmp/err")
rc=$?
expect 0 "solve replays the plan"
if "$PY" - "$tmp/sub/dir/plan.yaml" "$tmp/replay.json" <<'EOF'; then pass "replay matches the plan's shape"; else fail "replay vs plan"; fi
import json, sys, yaml
plan = yaml.safe_load(open(sys.argv[1]))
rep = json.load(open(sys.argv[2]))
p = plan["plan"]
assert p["reached"] is True
assert p["shape_error"]["within_tolerance"] is True and p["shape_error"]["worst_ratio"] <= 1.0
assert p["objective"]["kind"] == "min_cmi" and p["objective"]["measure"] == "cmi3"
assert p["objective"]["unit"] == "m^3/N^3"
assert p["cmi"]["cmi6_unit"] == "rad^3/N^6" and p["cmi"]["cmi3_unit"] == "m^3/N^3"
assert p["solves"] > 0 and p["time_s"] > 0
assert len(plan["steps"]) == len(rep["steps"]) <= 2
last = rep["steps"][-1]["disks"]
for t in p["shape_error"]["terms"]:
    assert t["term"] == "disk"
    got = last[t["disk"]]["position"]
    assert max(abs(a - b) for a, b in zip(got, t["position"])) < 1e-9, (got, t)
    assert t["error"] <= t["tolerance"] and t["within"] is True
alts = p["alternatives"]
assert [a["rank"] for a in alts] == list(range(1, len(alts) + 1))
assert alts[0]["structure"] == p["structure"]
# the reversed-order pair is in the table, linked both ways
pairs = [a for a in alts if a["origin"] == "counterpart"]
assert pairs, "no counterpart in the table"
for a in pairs:
    b = alts[a["pair_rank"] - 1]
    assert b["pair_rank"] == a["rank"]
reached = [a for a in alts if a["reached"]]
assert all(x["cmi3"] <= y["cmi3"] for x, y in zip(reached, reached[1:]))
for a in alts:
    for t in a["tensions"]:
        assert all(0.0 <= x <= 8.0 for x in t)
    for l in a["locks"]:
        assert set(l) <= {0, 8, 16}
EOF

# JSON, to stdout; deterministic apart from the time (the goal's 10 s cap
# can end a search on a loaded machine under the sanitizers, so a cap that
# is never reached: the search ends by itself, after about 1100 model solves)
run plan "$GOAL" --format json --time-limit 600
expect 0 "plan --format json"
cp "$tmp/out" "$tmp/a.json"
run plan "$GOAL" --format=json --time-limit=600
cp "$tmp/out" "$tmp/b.json"
if "$PY" - "$tmp/a.json" "$tmp/b.json" <<'EOF'; then pass "same plan twice (JSON)"; else fail "determinism"; fi
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for d in (a, b):
    d["plan"].pop("time_s")
assert a == b
assert set(a) == {"name", "description", "robot", "gravity", "steps", "plan"}
EOF

# identical alternatives are one row (issue 23): the baseline pass and the
# min_cmi pass refine some structures from the same start to the same
# tensions; the table lists those once, with both passes in found_for
if "$PY" - "$tmp/a.json" <<'EOF'; then pass "no alternative listed twice; found_for lists its passes"; else fail "duplicate alternatives"; fi
import json, sys
alts = json.load(open(sys.argv[1]))["plan"]["alternatives"]
seen = {}
for a in alts:
    key = (a["origin"], json.dumps(a["locks"]), json.dumps(a["tensions"]))
    assert key not in seen, "ranks %d and %d are the same sequence" % (seen[key], a["rank"])
    seen[key] = a["rank"]
    order = ["none", "min_cmi", "max_cmi", "range"]
    ff = a["found_for"]
    assert isinstance(ff, list) and ff and ff == sorted(ff, key=order.index), ff
for a in alts:  # pairs point both ways after the merge
    if a["pair_rank"] is not None:
        assert alts[a["pair_rank"] - 1]["pair_rank"] == a["rank"], (a["rank"], a["pair_rank"])
# this goal's table had such twins (ranks 2 and 3, 5 and 6 of
# examples/s-shape-plan.yaml before the merge)
assert any(a["found_for"] == ["none", "min_cmi"] for a in alts)
EOF

# ---------------------------------------------------------------- range, full_lock
# the S-shape's stiffness range with the whole lock excluded: rank 1 is the
# stiffest, range names the most compliant, ratio = their cmi3 ratio
run plan "$SRC/configs/goals/s-shape-range.yaml" --format json
expect 0 "plan s-shape-range (objective range)"
"$PY" - "$tmp/out" <<'EOF' && pass "range: stiffest, most compliant, ratio; no whole lock" ||
import json, sys
p = json.load(open(sys.argv[1]))["plan"]
rg, alts = p["range"], p["alternatives"]
assert p["objective"]["kind"] == "range" and rg["stiffest_rank"] == 1
lo, hi = alts[0], alts[rg["compliant_rank"] - 1]
assert lo["reached"] and hi["reached"] and lo["cmi3"] == rg["stiffest_value"]
assert abs(rg["ratio"] - hi["cmi3"] / lo["cmi3"]) <= 1e-9 * rg["ratio"] and rg["ratio"] > 1
assert all(a["cmi3"] >= lo["cmi3"] and a["cmi3"] <= hi["cmi3"] for a in alts if a["reached"])
assert not p["whole_backbone_locked"] and not any(a["whole_backbone_locked"] for a in alts)
assert set().union(*(a["found_for"] for a in alts)) >= {"none", "min_cmi", "max_cmi"}
EOF
  fail "range plan"

# ---------------------------------------------------------------- unreachable
run plan "$SRC/configs/goals/unreachable.yaml" -o "$tmp/unreached.yaml"
expect 4 "unreachable goal"
grep -q "not reached" "$tmp/err" || fail "unreachable: no message on stderr"
"$PY" - "$tmp/unreached.yaml" <<'EOF' && pass "unreachable: closest plan, reached: false" ||
import sys, yaml
p = yaml.safe_load(open(sys.argv[1]))["plan"]
assert p["reached"] is False and p["shape_error"]["within_tolerance"] is False
assert p["shape_error"]["worst_ratio"] > 1 and not p["alternatives"][0]["reached"]
EOF
  fail "unreachable plan file"
run solve "$tmp/unreached.yaml"
expect 0 "solve replays the closest plan"

# ---------------------------------------------------------------- --seed, --time-limit
run plan "$GOAL" --seed 7 --time-limit 30 -o "$tmp/seeded.yaml"
expect 0 "plan with --seed and --time-limit"
if grep -q "^    seed: 7$" "$tmp/seeded.yaml" && grep -q "^    time_limit_s: 30" "$tmp/seeded.yaml"; then
  pass "--seed and --time-limit override the goal's search settings"
else
  fail "--seed/--time-limit not in the plan's search block"
fi
for bad in "--seed -1" "--seed x" "--time-limit 0" "--time-limit nan"; do
  # shellcheck disable=SC2086
  run plan "$GOAL" $bad
  expect 2 "plan $bad is bad input"
done

finish
