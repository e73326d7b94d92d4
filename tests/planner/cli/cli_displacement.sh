#!/usr/bin/env bash
# cli_displacement.sh: `lockplan solve` on a displacement-driven sequence
# (configs/sequences/case3-displacement.yaml, docs/displacement.md): it
# converges, each step says it was displacement-driven, reports tensions and
# displacements, and its displacements are the ones given (1e-11 m); the
# tension-driven case 3 on the same (elastic) robot reports displacements
# that, replayed, give its tensions back (1e-6 relative) and its shape (1e-9
# m; each step's friction_directions pinned in the replay); the steps CSV
# carries the displacement columns; `lockplan path` plans a displacement
# sequence and `lockplan plan` lists displacements; a bad displacement is a
# located input error (exit 2).
# Usage: bash cli_displacement.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_displacement.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_displacement.sh LOCKPLAN_BINARY SOURCE_DIR}
SEQ="$SRC/configs/sequences/case3-displacement.yaml"

. "$(dirname "$0")/lib_cli.sh"

# ------------------------------------------------- the example sequence
run solve "$SEQ" --format json --steps-csv "$tmp/steps.csv"
expect 0 "solve case3-displacement.yaml"
cp "$tmp/out" "$tmp/disp.json"
if "$PY" - "$tmp/disp.json" "$SEQ" <<'EOF'; then pass "displacement report"; else fail "displacement report"; fi
import json, sys, yaml
rep = json.load(open(sys.argv[1]))
seq = yaml.safe_load(open(sys.argv[2]))
assert len(rep["steps"]) == 3
for st, given in zip(rep["steps"], seq["steps"]):
    assert st["converged"] is True and st["input"] == "displacement", st
    want = [x * 1e-3 for x in given["displacement_mm"]]
    assert all(abs(a - b) <= 1e-12 for a, b in zip(st["displacement_input"], want))
    assert all(abs(a - b) <= 1e-11 for a, b in zip(st["displacements"], want)), st["displacements"]
    assert all(t > 0.1 for t in st["tensions"]), st["tensions"]  # all taut, pulling
EOF
head -1 "$tmp/steps.csv" | grep -q "tension_3_N,displacement_1_m,displacement_2_m,displacement_3_m" ||
  fail "steps CSV: no displacement columns"
[ "$(wc -l <"$tmp/steps.csv")" -eq 4 ] || fail "steps CSV: want a header and 3 rows"

# ------------------------------- round trip through the files and the CLI
# case 3 by tensions on the elastic robot, then its displacements replayed
sed "s#\.\./robots/paper-b.yaml#$SRC/configs/robots/paper-b-elastic.yaml#" \
  "$SRC/configs/sequences/case3.yaml" >"$tmp/c3t.yaml"
run solve "$tmp/c3t.yaml" --format json
expect 0 "solve case 3 by tensions (elastic tendons)"
cp "$tmp/out" "$tmp/c3t.json"
"$PY" - "$tmp/c3t.json" "$tmp/c3t.yaml" "$tmp/c3d.yaml" <<'EOF' || fail "writing the replay"
import json, sys, yaml
rep = json.load(open(sys.argv[1]))
seq = yaml.safe_load(open(sys.argv[2]))
for st, rs in zip(seq["steps"], rep["steps"]):
    assert rs["input"] == "tension"
    del st["tension_g"]
    st["displacement"] = rs["displacements"]  # shortest reals: they read back exactly
    st["friction_direction"] = rs["friction_directions"]  # the same friction branch
yaml.safe_dump(seq, open(sys.argv[3], "w"))
EOF
run solve "$tmp/c3d.yaml" --format json
expect 0 "solve the replay by displacements"
cp "$tmp/out" "$tmp/c3d.json"
if "$PY" - "$tmp/c3t.json" "$tmp/c3d.json" <<'EOF'; then pass "round trip: shape 1e-9 m, tensions 1e-6"; else fail "round trip"; fi
import json, math, sys
a = json.load(open(sys.argv[1]))["steps"]
b = json.load(open(sys.argv[2]))["steps"]
ws = wt = 0.0
for sa, sb in zip(a, b):
    assert sb["input"] == "displacement"
    for da, db in zip(sa["disks"], sb["disks"]):
        ws = max(ws, math.dist(da["position"], db["position"]))
    for ta, tb in zip(sa["tensions"], sb["tensions"]):
        wt = max(wt, abs(ta - tb) / ta)
print(f"  round trip: shape {ws:.2e} m, tensions {wt:.2e} relative")
assert ws <= 1e-9 and wt <= 1e-6
EOF

# ------------------------------------------------ lockplan path on it
# the path planner takes each displacement-driven step as the tension-driven
# step it solves to, and writes it so; replayed, the end shape is the
# displacement-driven one. Both solves stop at 1e-10 N*m: a curvature error
# ~1e-10 / EI ~ 3e-8 1/m, ~7e-9 rad over the robot, i.e. ~3e-11 m of path
# length at r_d and ~1e-9 m of shape; the bounds are those.
run path "$tmp/c3d.yaml" -o "$tmp/c3p.yaml" --quiet
expect 0 "lockplan path on the displacement replay"
run solve "$tmp/c3p.yaml" --format json
expect 0 "solve the planned paths"
cp "$tmp/out" "$tmp/c3p.json"
if "$PY" - "$tmp/c3d.json" "$tmp/c3p.json" "$tmp/c3p.yaml" <<'EOF'; then pass "path: the same equilibria"; else fail "path of a displacement-driven sequence"; fi
import json, math, sys, yaml
a = json.load(open(sys.argv[1]))["steps"]
b = json.load(open(sys.argv[2]))["steps"]
seq = yaml.safe_load(open(sys.argv[3]))
assert all("displacement" not in st and "tension" in st and "path" in st for st in seq["steps"])
ws = max(math.dist(x["position"], y["position"])
         for sa, sb in zip(a, b) for x, y in zip(sa["disks"], sb["disks"]))
wd = max(abs(x - y) for sa, sb in zip(a, b) for x, y in zip(sa["displacements"], sb["displacements"]))
print(f"  path replay: shape {ws:.2e} m, displacements {wd:.2e} m")
assert ws <= 1e-9 and wd <= 5e-11
EOF

# ------------------------------------------------ lockplan plan
# a plan lists each alternative's step displacements beside its tensions;
# the first alternative's are those of its replay
printf 'target: {tip_direction: [0.3, 0, 0.954]}\nlimits: {steps: 2}\n' >"$tmp/goal.yaml"
run plan "$tmp/goal.yaml" --robot "$SRC/configs/robots/paper-b-elastic.yaml" -o "$tmp/plan.yaml"
expect 0 "plan on the elastic robot"
run solve "$tmp/plan.yaml" --format json
expect 0 "solve the plan"
cp "$tmp/out" "$tmp/plan.json"
if "$PY" - "$tmp/plan.yaml" "$tmp/plan.json" <<'EOF'; then pass "plan: displacements"; else fail "plan displacements"; fi
import json, sys, yaml
alt = yaml.safe_load(open(sys.argv[1]))["plan"]["alternatives"][0]
rep = json.load(open(sys.argv[2]))["steps"]
assert len(alt["displacements"]) == len(alt["tensions"]) == len(rep)
for d, st in zip(alt["displacements"], rep):
    assert max(abs(a - b) for a, b in zip(d, st["displacements"])) <= 1e-12, (d, st["displacements"])
EOF

# ------------------------------------------------ lockplan evaluate
# the reversed-order counterpart moves tensions between steps: a
# displacement-driven sequence has none, and says why
run evaluate "$SEQ" --format json
expect 0 "evaluate case3-displacement.yaml"
if "$PY" - "$tmp/out" <<'EOF'; then pass "evaluate: no counterpart, with the reason"; else fail "evaluate"; fi
import json, sys
r = json.load(open(sys.argv[1]))
assert r["counterpart_found"] is False and "displacements" in r["counterpart_reason"], r
EOF

# ------------------------------------------------------- input errors
printf 'robot: %s\nsteps:\n  - lock: [0]\n    displacement: [0.002, 4, 0]\n' \
  "$SRC/configs/robots/paper-b-elastic.yaml" >"$tmp/bad.yaml"
run solve "$tmp/bad.yaml"
expect 2 "a displacement in mm under the metre key"
grep -q "bad.yaml:4:27: steps\[0\].displacement\[1\]: 4 m is outside the plausible range" "$tmp/err" ||
  fail "bad displacement: no located message"
grep -q "looks like a value in mm" "$tmp/err" || fail "bad displacement: no unit hint"

finish
