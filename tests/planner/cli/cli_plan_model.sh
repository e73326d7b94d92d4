#!/usr/bin/env bash
# cli_plan_model.sh: a goal's `model: cosserat` (planner/cli/plan_model.c):
#   - the search runs on PCC, the plan found is re-solved with the Cosserat
#     model: plan.model_form cosserat, one plan.steps entry per step saying
#     model_form: cosserat, the PCC verdict in plan.pcc;
#   - c-shape (2 deg tolerance): reached under PCC, missed under Cosserat (the
#     models' bends differ by more than the tolerance): reached false, exit 4;
#   - the same goal with 10 deg: reached under both, exit 0;
#   - the written plan has model: cosserat and lockplan solve replays it with
#     that model to the plan's tip (1e-9 m);
#   - model: pcc writes what a goal without model: writes (time_s aside);
#   - a bad model: value is an input error at its line (exit 2).
# Usage: bash cli_plan_model.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_plan_model.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_plan_model.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=$(cd "$SRC" && pwd)
LOCKPLAN=$(cd "$(dirname "$LOCKPLAN")" && pwd)/$(basename "$LOCKPLAN")

. "$(dirname "$0")/lib_cli.sh"

mkdir -p "$tmp/a" "$tmp/b" "$tmp/c"
sed 's|^robot: ../robots/|robot: '"$SRC"'/configs/robots/|' "$SRC/configs/goals/c-shape.yaml" >"$tmp/a/g.yaml"
cp "$tmp/a/g.yaml" "$tmp/b/g.yaml"
printf 'model: pcc\n' >>"$tmp/b/g.yaml"
cp "$tmp/a/g.yaml" "$tmp/c/g.yaml"
printf 'model: cosserat\n' >>"$tmp/c/g.yaml"

# model: pcc is the default: the same document (but for the measured time)
(cd "$tmp/a" && "$LOCKPLAN" plan g.yaml -o plan.yaml 2>/dev/null)
ra=$?
(cd "$tmp/b" && "$LOCKPLAN" plan g.yaml -o plan.yaml 2>/dev/null)
rb=$?
if [ $ra -eq 0 ] && [ $rb -eq 0 ] &&
  cmp -s <(grep -v 'time_s:' "$tmp/a/plan.yaml") <(grep -v 'time_s:' "$tmp/b/plan.yaml"); then
  pass "model: pcc writes the plan a goal without model: writes"
else
  fail "model: pcc changed the plan (exit $ra, $rb)"
fi
grep -q 'model' "$tmp/a/plan.yaml" && fail "a plan without model: mentions a model" ||
  pass "a plan without model: has no model keys"

# model: cosserat: reached under PCC, not under Cosserat
(cd "$tmp/c" && "$LOCKPLAN" plan g.yaml -o plan.yaml 2>"$tmp/err")
rc=$?
expect 4 "c-shape with model: cosserat is not reached"
"$PY" - "$tmp/c/plan.yaml" >"$tmp/chk" 2>&1 <<'PYEOF'
import sys, yaml
d = yaml.safe_load(open(sys.argv[1]))
p = d["plan"]
ok = d.get("model") == "cosserat" and p["model_form"] == "cosserat"
ok &= p["reached"] is False and p["pcc"]["reached"] is True and p["pcc"]["model_form"] == "pcc"
ok &= len(p["steps"]) == len(d["steps"]) and all(s["model_form"] == "cosserat" and s["converged"] for s in p["steps"])
ok &= p["shape_error"]["worst_ratio"] > 1.0 >= p["pcc"]["worst_ratio"]
ok &= p["steps"][-1]["tip"] == p["tip"] and p["tip"] != p["pcc"]["tip"]
print("Cosserat worst ratio %.3f, PCC %.3f" % (p["shape_error"]["worst_ratio"], p["pcc"]["worst_ratio"]))
sys.exit(0 if ok else 1)
PYEOF
[ $? -eq 0 ] && pass "the plan's figures are the Cosserat model's ($(cat "$tmp/chk"))" ||
  fail "model: cosserat plan: $(cat "$tmp/chk")"
grep -q "goal not reached" "$tmp/err" && pass "stderr says not reached" || fail "no 'not reached' message"

# the written plan replays with the Cosserat model to the plan's tip
run solve "$tmp/c/plan.yaml" -o "$tmp/c/replay.json"
expect 0 "lockplan solve replays the plan"
"$PY" - "$tmp/c/plan.yaml" "$tmp/c/replay.json" >"$tmp/chk" 2>&1 <<'PYEOF'
import json, sys, yaml
p = yaml.safe_load(open(sys.argv[1]))["plan"]
r = json.load(open(sys.argv[2]))
ok = all(s["model_form"] == "cosserat" for s in r["steps"])
tip = r["steps"][-1]["disks"][-1]["position"]
err = max(abs(a - b) for a, b in zip(tip, p["tip"]))
print("tip difference %.2e m" % err)
sys.exit(0 if ok and err < 1e-9 else 1)
PYEOF
[ $? -eq 0 ] && pass "replayed with model_form cosserat to the plan's tip ($(cat "$tmp/chk"))" ||
  fail "replay: $(cat "$tmp/chk")"

# a looser tolerance: reached under both
sed 's|tolerance_deg: 2.0|tolerance_deg: 10.0|' "$tmp/c/g.yaml" >"$tmp/c/g10.yaml"
(cd "$tmp/c" && "$LOCKPLAN" plan g10.yaml -o plan10.yaml 2>"$tmp/err")
rc=$?
expect 0 "c-shape at 10 deg with model: cosserat is reached"
"$PY" -c 'import sys, yaml
p = yaml.safe_load(open(sys.argv[1]))["plan"]
sys.exit(0 if p["reached"] and p["pcc"]["reached"] and p["model_form"] == "cosserat" else 1)' "$tmp/c/plan10.yaml" &&
  pass "reached under both models" || fail "10 deg: not reached under both"

# a bad value
sed 's|^model: cosserat$|model: rod|' "$tmp/c/g.yaml" >"$tmp/c/bad.yaml"
line=$(grep -n '^model:' "$tmp/c/bad.yaml" | cut -d: -f1)
run plan "$tmp/c/bad.yaml"
expect 2 "model: rod is an input error"
grep -q "bad.yaml:$line:" "$tmp/err" && pass "the message names line $line" || fail "no line $line"

finish
