#!/usr/bin/env bash
# cli_cosserat.sh: `lockplan solve --model cosserat` and a sequence's
# `model: cosserat` key:
#   - every step says which model ran (model_form, model), converged, with a
#     shape; the PCC run of the same file says pcc;
#   - the sequence's model: key chooses the model, --model overrides it;
#   - a bad model: value is an input error at its line (exit 2);
#   - what the Cosserat model does not offer (--repeat, --compliance) is
#     refused (exit 2), never silently ignored.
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
run solve "$SRC/configs/sequences/case1.yaml" --model cosserat --compliance
expect 2 "--model cosserat --compliance is refused"
# displacement input is the PCC model's: never solved as zero tensions
run solve "$SRC/configs/sequences/case3-displacement.yaml" --model cosserat
expect 2 "--model cosserat on a displacement sequence is refused"
grep -q "displacement input" "$tmp/err" && pass "the message names displacement input" ||
  fail "no 'displacement input' in the message"

finish
