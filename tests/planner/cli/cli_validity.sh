#!/usr/bin/env bash
# cli_validity.sh: results that break the model's assumptions are flagged
# (docs/validity.md). 250 N on paper-a's tendon 1 (grams written as
# newtons) converges but bends the central backbone past nitinol's 4 % and
# curls the robot below its base: exit 0 with the warnings on stderr (the
# figures, and the hint to use tension_g), the same texts in the step's
# warnings list of the JSON and YAML reports with the validity figures;
# --strict makes it exit 2. 2.5 N (the same number in its likely unit)
# stays inside the model: no warning, warnings: [], and --strict exit 0.
# The bending strain of the central backbone is checked against r_c |kappa|
# recomputed here from the reported disk frames (constant curvature per
# subsegment: the angle between disk frames j-1 and j over l/n), and a
# robot file with material: spring_steel (0.5 %) flags a bend that nitinol
# accepts. A plan on the unreachable goal never ranks a shape outside the
# model first.
# Usage: bash cli_validity.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_validity.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_validity.sh LOCKPLAN_BINARY SOURCE_DIR}
LOCKPLAN=$(readlink -f "$LOCKPLAN")
SRC=$(readlink -f "$SRC")

. "$(dirname "$0")/lib_cli.sh"

seq_with() { # FILE TENSION [ROBOT]
  cat >"$1" <<YAML
robot: ${3:-$SRC/configs/robots/paper-a.yaml}
gravity: [0, 0, -9.81]
steps:
  - {lock: [0], tension: [$2, 0, 0]}
YAML
}

# ---------------------------------------------------------------- 250 N
seq_with "$tmp/n250.yaml" 250
run solve "$tmp/n250.yaml" --format json
expect 0 "250 N: converged, warned, exit 0"
grep -q "n250.yaml:4:5: steps\[0\]: warning: bending strain 4.58 % of the central backbone at subsegment 1 exceeds the elastic limit 4 % (material nitinol)" "$tmp/err" ||
  fail "250 N: no strain warning with its figure"
grep -q "steps\[0\]: warning: 7 disks are below the base plane: disk 16 at z = -17.7" "$tmp/err" ||
  fail "250 N: no below-the-base warning"
grep -q "steps\[0\]: hint: 250 N per tendon is 46 times the tension that bends this robot by 90 degrees (5.39 N): tensions in grams? use tension_g" "$tmp/err" ||
  fail "250 N: no hint"
"$PY" - "$tmp/out" "$SRC/configs/robots/paper-a.yaml" <<'PYEOF' || fail "250 N: the JSON step does not carry the warnings and figures"
import json, math, sys, yaml
rep = json.load(open(sys.argv[1]))
robot = yaml.safe_load(open(sys.argv[2]))["robot"]
s = rep["steps"][0]
assert s["converged"]
w = s["warnings"]
assert len(w) == 2 and w[0].startswith("bending strain 4.58 %") and "below the base plane" in w[1], w
v = s["validity"]
assert v["valid"] is False and v["disks_below_base"] == 7 and v["lowest_disk"] == 16
assert v["bending_strain"]["limit"] == 0.04 and v["bending_strain"]["material"] == "nitinol"
# r_c |kappa| from the frames: the angle between the z axes of disks j-1, j over l/n
n, l, rc = robot["disks"], robot["length"], robot["central_backbone"]["radius"]
disks = s["disks"]
def z(j):
    R = disks[j]["rotation"]
    return [R[0][2], R[1][2], R[2][2]]
strain = 0.0
for j in range(1, n + 1):
    a, b = z(j - 1), z(j)
    c = max(-1.0, min(1.0, sum(x * y for x, y in zip(a, b))))
    strain = max(strain, rc * math.acos(c) / (l / n))
got = v["bending_strain"]["central"]
# acos loses about sqrt(eps) near 1; 1e-6 relative is far above that and far below the 0.58 % margin
assert abs(got - strain) <= 1e-6 * strain, (got, strain)
assert abs(v["bending_strain"]["max"] - max([got] + v["bending_strain"]["passive"])) == 0
assert min(d["position"][2] for d in disks[1:]) == v["lowest_z"] < 0
PYEOF
run solve "$tmp/n250.yaml" --strict -o "$tmp/strict.yaml"
expect 2 "250 N --strict"
grep -q "steps\[0\]: error: bending strain 4.58 %" "$tmp/err" || fail "--strict: not an error"
grep -q "steps\[0\]: outside the model's assumptions (--strict)" "$tmp/err" || fail "--strict: no last line"
"$PY" -c "import sys,yaml; s=yaml.safe_load(open(sys.argv[1]))['steps'][0]; assert len(s['warnings'])==2" "$tmp/strict.yaml" ||
  fail "--strict: the YAML report does not carry the warnings"

# ---------------------------------------------------------------- 2.5 N: inside
seq_with "$tmp/n2.yaml" 2.5
run solve "$tmp/n2.yaml" --strict --format json
expect 0 "2.5 N --strict"
[ -s "$tmp/err" ] && fail "2.5 N: something on stderr"
"$PY" -c "import json,sys; s=json.load(open(sys.argv[1]))['steps'][0]; assert s['warnings']==[] and s['validity']['valid'] is True" "$tmp/out" ||
  fail "2.5 N: warnings not empty"

# ---------------------------------------------------------------- material
# 5 N bends the central rod to about 0.8 %: within nitinol's 4 %, past spring steel's 0.5 %
seq_with "$tmp/n5.yaml" 5
run solve "$tmp/n5.yaml" --format json
expect 0 "5 N on nitinol"
grep -q "warning" "$tmp/err" && fail "5 N on nitinol: warned"
sed 's/^  youngs_modulus: .*/  youngs_modulus: 60.0e9\n  material: spring_steel/' "$SRC/configs/robots/paper-a.yaml" >"$tmp/steel.yaml"
seq_with "$tmp/n5s.yaml" 5 "$tmp/steel.yaml"
run solve "$tmp/n5s.yaml" --format json
expect 0 "5 N, material spring_steel"
grep -q "exceeds the elastic limit 0.5 % (material spring_steel)" "$tmp/err" || fail "spring steel: not flagged"
grep -q "hint" "$tmp/err" && fail "5 N: a hint about grams"
sed 's/^  youngs_modulus: .*/  youngs_modulus: 60.0e9\n  material: wood/' "$SRC/configs/robots/paper-a.yaml" >"$tmp/wood.yaml"
seq_with "$tmp/wood-seq.yaml" 5 "$tmp/wood.yaml"
run solve "$tmp/wood-seq.yaml"
expect 2 "material: wood"
grep -q "wood.yaml:.*robot.material: expected nitinol or spring_steel" "$tmp/err" || fail "material: wood: no message"

# ---------------------------------------------------------------- plan
run plan "$SRC/configs/goals/unreachable.yaml" --format json
expect 4 "unreachable goal"
"$PY" - "$tmp/out" <<'PYEOF' || fail "plan: a shape outside the model ranked before a valid one"
import json, sys
alts = json.load(open(sys.argv[1]))["plan"]["alternatives"]
assert any("outside_model" in a for a in alts), "no alternative outside the model"
seen_outside = False
for a in alts:
    if "outside_model" in a:
        seen_outside = True
        assert a["reached"] is False and a["outside_model"]["warnings"]
    elif a["status"] == "ok":
        assert not seen_outside, "a valid alternative after an invalid one"
PYEOF

finish
