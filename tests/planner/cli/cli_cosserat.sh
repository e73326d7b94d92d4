#!/usr/bin/env bash
# cli_cosserat.sh: `lockplan solve --model cosserat` and a sequence's
# `model: cosserat` key:
#   - every step says which model ran (model_form, model), converged, with a
#     shape; the PCC run of the same file says pcc;
#   - the sequence's model: key chooses the model, --model overrides it;
#   - a bad model: value is an input error at its line (exit 2);
#   - --compliance with the Cosserat model: every step carries the PCC
#     model's compliance object (same keys and units), computed from the
#     Cosserat equilibrium (its matrix differs from the PCC one's), and the
#     unloaded straight robot's entries are the cantilever's L^3/(3EI), L/EI;
#   - what the Cosserat model does not offer (--repeat) is refused (exit 2),
#     never silently ignored.
# Usage: bash cli_cosserat.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_cosserat.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_cosserat.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=$(cd "$SRC" && pwd)

. "$(dirname "$0")/lib_cli.sh"

# forms FILE: the steps' "model_form/model/converged" words, one line
forms() {
  "$PY" -c 'import json, sys
r = json.load(open(sys.argv[1]))
print(" ".join("%s/%s/%s/%d" % (s["model_form"], s.get("model"), s["converged"], len(s.get("disks", [])))
               for s in r["steps"]))' "$1"
}

run solve "$SRC/configs/sequences/case3.yaml" --model cosserat -o "$tmp/c.json"
expect 0 "solve case3 --model cosserat"
got=$(forms "$tmp/c.json")
[ "$got" = "cosserat/cosserat/True/17 cosserat/cosserat/True/17 cosserat/cosserat/True/17" ] &&
  pass "each step says cosserat and has 17 disks" || fail "case3 cosserat steps: $got"

run solve "$SRC/configs/sequences/case3.yaml" -o "$tmp/p.json"
expect 0 "solve case3 (default model)"
case $(forms "$tmp/p.json") in
  pcc/*) pass "the default model is pcc" ;;
  *) fail "default model: $(forms "$tmp/p.json")" ;;
esac

# the sequence's model: key, and --model over it
sed 's|^robot: ../robots/|robot: '"$SRC"'/configs/robots/|' "$SRC/configs/sequences/case1.yaml" >"$tmp/seq.yaml"
printf 'model: cosserat\n' >>"$tmp/seq.yaml"
run solve "$tmp/seq.yaml" -o "$tmp/k.json"
expect 0 "solve a sequence with model: cosserat"
case $(forms "$tmp/k.json") in
  cosserat/cosserat/True/17\ cosserat/cosserat/True/17) pass "model: cosserat chooses the Cosserat model" ;;
  *) fail "model: cosserat: $(forms "$tmp/k.json")" ;;
esac
run solve "$tmp/seq.yaml" --model pcc -o "$tmp/k2.json"
expect 0 "--model pcc over model: cosserat"
case $(forms "$tmp/k2.json") in
  pcc/*) pass "--model pcc overrides the file" ;;
  *) fail "--model pcc: $(forms "$tmp/k2.json")" ;;
esac

# a bad value: exit 2 with the file's line
sed 's|^model: cosserat$|model: rod|' "$tmp/seq.yaml" >"$tmp/bad.yaml"
line=$(grep -n '^model:' "$tmp/bad.yaml" | cut -d: -f1)
run solve "$tmp/bad.yaml"
expect 2 "model: rod is an input error"
grep -q "bad.yaml:$line:" "$tmp/err" && pass "the message names line $line" || fail "no line $line in message"

# what the Cosserat model does not do is refused
run solve "$SRC/configs/sequences/case1.yaml" --model cosserat --repeat 3
expect 2 "--model cosserat --repeat 3 is refused"
run solve "$SRC/configs/sequences/case1.yaml" --model cosserat --compliance -o "$tmp/cc.json"
expect 0 "--model cosserat --compliance"
run solve "$SRC/configs/sequences/case1.yaml" --compliance -o "$tmp/pc.json"
expect 0 "--compliance (PCC)"
"$PY" - "$tmp/cc.json" "$tmp/pc.json" >"$tmp/cmp" 2>&1 <<'PYEOF'
import json, sys
c = json.load(open(sys.argv[1])); p = json.load(open(sys.argv[2]))
ok = True
for sc, sp in zip(c["steps"], p["steps"]):
    cc, cp = sc["compliance"], sp["compliance"]
    ok &= sc["model_form"] == "cosserat" and cc["status"] == sp["compliance"]["status"] == "success"
    ok &= sorted(cc.keys()) == sorted(cp.keys()) and cc["units"] == cp["units"]
    # the same robot: the two models' compliances are close (the model-form
    # error is below 3 % of the length here) but not equal
    a, b = cc["matrix"][0][0], cp["matrix"][0][0]
    ok &= 0.5 < a / b < 2.0 and a != b
    print("dx/dfx cosserat %.6g pcc %.6g m/N, log10 cmi6 %s vs %s" % (a, b, cc["log10_cmi6"], cp["log10_cmi6"]))
sys.exit(0 if ok else 1)
PYEOF
[ $? -eq 0 ] && pass "Cosserat compliance objects like the PCC ones ($(head -1 "$tmp/cmp"))" ||
  fail "Cosserat compliance: $(cat "$tmp/cmp")"
# the cantilever: no tension, no friction, weightless disks (ideal-16), straight
printf 'robot: %s\nsteps:\n  - {lock: [0], tension: [0, 0, 0]}\n' "$SRC/configs/robots/ideal-16.yaml" >"$tmp/c0.yaml"
run solve "$tmp/c0.yaml" --model cosserat --compliance -o "$tmp/c0.json"
expect 0 "--model cosserat --compliance on the unloaded straight robot"
"$PY" - "$tmp/c0.json" >"$tmp/cmp0" 2>&1 <<'PYEOF'
import json, sys
r = json.load(open(sys.argv[1]))
C = r["steps"][0]["compliance"]["matrix"]
# dx/dfx = L^3/(3EI), dx/dmy = L^2/(2EI), dthy/dmy = L/EI: C00/C44 = L^2/3 and
# C04/C44 = L/2 whatever EI; L = 0.24 m
L = 0.24
ratio = C[0][0] / C[4][4]
x = C[0][4] / C[4][4]  # (L^2/2EI) / (L/EI) = L/2
print("C00/C44 %.9g, C04/C44 %.9g" % (ratio, x))
sys.exit(0 if abs(ratio - L * L / 3) < 1e-9 * ratio and abs(x - L / 2) < 1e-9 * x else 1)
PYEOF
[ $? -eq 0 ] && pass "cantilever ratios L^2/3, L/2 ($(cat "$tmp/cmp0"))" || fail "cantilever: $(cat "$tmp/cmp0")"
# displacement input is the PCC model's: never solved as zero tensions
run solve "$SRC/configs/sequences/case3-displacement.yaml" --model cosserat
expect 2 "--model cosserat on a displacement sequence is refused"
grep -q "displacement input" "$tmp/err" && pass "the message names displacement input" ||
  fail "no 'displacement input' in the message"

finish
