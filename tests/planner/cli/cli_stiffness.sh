#!/usr/bin/env bash
# cli_stiffness.sh: drives the stiffness side of `lockplan` end to end:
#   - solve --compliance: the compliance object and its contract keys
#     (matrix, cmi6, cmi3), units, a symmetric positive semi-definite
#     translational block at the straight state, CMI > 0 once bent;
#   - evaluate: the paper's VI-B pair (ideal-16, {({0}, [tau,0,0]),
#     ({0,8}, [0,2tau,2tau])}) against its reversed-order counterpart: the
#     same shape to < 1 mm (a discretisation effect of the paper's tendon
#     model at the junction disk), different CMIs; sequences without a counterpart say
#     why; a step that does not converge gives exit 1;
#   - sweep: configs/sweeps/fig7.yaml gives 61 CSV rows, a PNG and an SVG;
#     a bad sweep file gives exit 2 with FILE:LINE:COL and writes nothing;
#     an unconverged run stays in the CSV flagged and gives exit 1.
# Usage: bash cli_stiffness.sh LOCKPLAN_BINARY SOURCE_DIR
set -u


LOCKPLAN=${1:?usage: cli_stiffness.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_stiffness.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=$(cd "$SRC" && pwd) # robot paths written into temporary files must be absolute
ROBOT="$SRC/configs/robots/ideal-16.yaml"
FIG7="$SRC/configs/sweeps/fig7.yaml"

. "$(dirname "$0")/lib_cli.sh"

have_yaml=0
"$PY" -c 'import yaml' 2>/dev/null && have_yaml=1

# ---------------------------------------------------------------- help
for args in "help evaluate" "evaluate --help" "help sweep" "sweep --help" "sweep -h"; do
  # shellcheck disable=SC2086
  run $args
  expect 0 "lockplan $args"
  [ -s "$tmp/out" ] || fail "lockplan $args: no help on stdout"
  [ -s "$tmp/err" ] && fail "lockplan $args: wrote to stderr"
done
run --help
if ! grep -q "evaluate" "$tmp/out" || ! grep -q "sweep" "$tmp/out"; then
  fail "--help lacks evaluate/sweep"
fi
grep -q "not available" <(grep -E "^  (evaluate|sweep) " "$tmp/out") &&
  fail "--help says evaluate or sweep is not available"
run help solve
grep -q -- "--compliance" "$tmp/out" || fail "help solve does not mention --compliance"

for args in "evaluate" "evaluate --bogus x.yaml" "evaluate x.yaml --format csv" "sweep" \
  "sweep $FIG7 --chart out.pdf" "sweep $FIG7 --cmi cmi9" "sweep $FIG7 --chart" \
  "solve $SRC/configs/sequences/case1.yaml --compliance --format csv"; do
  # shellcheck disable=SC2086
  run $args
  expect 2 "bad arguments: $args"
  [ -s "$tmp/out" ] && fail "bad arguments: $args: wrote to stdout"
done

# ---------------------------------------------------------------- solve --compliance
# Step 1: no tension (straight); step 2: tendon 1 (bent, unlocked); step 3: locked.
cat >"$tmp/seq.yaml" <<EOF
robot: $ROBOT
steps:
  - {lock: [0], tension: [0, 0, 0]}
  - {lock: [0], tension: [5, 0, 0]}
  - {lock: [0, 8], tension: [0, 5, 5]}
EOF
run solve "$tmp/seq.yaml" --compliance --format json -o "$tmp/c.json"
expect 0 "solve --compliance"
no_stray "$tmp/c.json"
if "$PY" - "$tmp/c.json" <<'EOF'; then pass "compliance object: keys, units, values"; else fail "compliance object"; fi
import json, math, sys
d = json.load(open(sys.argv[1]))
steps = d["steps"]
assert len(steps) == 3 and all(s["converged"] for s in steps)
for s in steps:
    c = s["compliance"]
    for k in ("matrix", "cmi6", "cmi3", "cmi6_mm", "cmi3_mm", "log10_cmi6", "log10_cmi6_mm",
              "log10_cmi3", "log10_cmi3_mm", "principal", "units", "time_s"):
        assert k in c, k
    for k in ("matrix", "cmi6", "cmi3", "cmi6_mm", "cmi3_mm", "log10_cmi6", "log10_cmi3",
              "sv3", "u3", "sv6"):
        assert isinstance(c["units"][k], str) and c["units"][k], k
    assert "m/N" in c["units"]["matrix"] and "rad/(N*m)" in c["units"]["matrix"]
    assert "m^3/N^3" in c["units"]["cmi3"] and "mm^3/N^3" in c["units"]["cmi3_mm"]
    C = c["matrix"]
    assert len(C) == 6 and all(len(r) == 6 for r in C)
    assert all(isinstance(x, float) and math.isfinite(x) for r in C for x in r)
    p = c["principal"]
    assert len(p["sv3"]) == 3 and len(p["u3"]) == 3 and len(p["sv6"]) == 6
    assert p["sv3"] == sorted(p["sv3"], reverse=True) and min(p["sv3"]) >= 0
    for u in p["u3"]:
        if any(x is None for x in u):
            continue
        n = math.sqrt(sum(x * x for x in u))
        assert n < 1e-12 or abs(n - 1) < 1e-9, u
    # a CMI within rounding noise is flagged, never printed as a number
    for k in ("cmi6", "cmi3"):
        assert isinstance(c[k + "_below_floor"], bool) and c[k + "_floor"] >= 0
        assert (c[k] is None) == c[k + "_below_floor"] == (c[k + "_mm"] is None)
    if not c["cmi6_below_floor"]:
        assert c["cmi6"] >= c["cmi6_floor"] * (1 - 1e-12)
        # det C does not depend on the length unit
        assert abs(c["cmi6_mm"] - c["cmi6"]) <= 1e-9 * max(c["cmi6"], 1e-300)
    if not c["cmi3_below_floor"]:
        assert abs(c["cmi3_mm"] - 1e9 * c["cmi3"]) <= 1e-9 * max(c["cmi3_mm"], 1e-300)

# straight: translational block symmetric, positive semi-definite, dz/dfz = 0
C = steps[0]["compliance"]["matrix"]
T = [[C[i][j] for j in range(3)] for i in range(3)]
scale = max(abs(x) for r in T for x in r)
assert scale > 0
for i in range(3):
    for j in range(3):
        assert abs(T[i][j] - T[j][i]) <= 1e-9 * scale, (i, j)
assert T[0][0] > 0 and T[1][1] > 0 and abs(T[0][0] - T[1][1]) <= 1e-9 * scale
assert abs(T[2][2]) <= 1e-9 * scale  # inextensible: no axial compliance
m2 = T[0][0] * T[1][1] - T[0][1] * T[1][0]
assert m2 > 0
# its CMI is 0 in the model: below the floor, flagged, and the floor is tiny
assert steps[0]["compliance"]["cmi3"] is None and steps[0]["compliance"]["cmi3_below_floor"]
assert steps[0]["compliance"]["cmi3_floor"] <= 1e-9 * scale ** 3

# bent (unlocked, then locked): a full-rank compliance, and locking lowers CMI
for s in steps[1:]:
    c = s["compliance"]
    assert c["cmi6"] > 0 and c["cmi3"] > 0, c["cmi6"]
    assert math.isfinite(c["log10_cmi6"]) and math.isfinite(c["log10_cmi3"])
assert steps[2]["compliance"]["cmi6"] < steps[1]["compliance"]["cmi6"]
EOF

if [ "$have_yaml" -eq 1 ]; then
  run solve "$tmp/seq.yaml" --compliance
  expect 0 "solve --compliance (yaml)"
  "$PY" - "$tmp/out" "$tmp/c.json" <<'EOF' || fail "solve --compliance: YAML != JSON"
import json, sys, yaml
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k not in ("solve_time_s", "time_s")}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o
assert strip(yaml.safe_load(open(sys.argv[1]))) == strip(json.load(open(sys.argv[2])))
EOF
fi

# ---------------------------------------------------------------- sweep
run sweep "$FIG7" -o "$tmp/fig7.csv" --chart "$tmp/fig7.png" --chart "$tmp/fig7.svg"
expect 0 "sweep fig7"
[ -s "$tmp/out" ] && fail "sweep -o: CSV also went to stdout"
for f in fig7.csv fig7.png fig7.svg; do no_stray "$tmp/$f"; done
grep -Eq "61 runs, 0 did not converge, [0-9.]+ s" "$tmp/err" || fail "sweep: no summary line"
if "$PY" - "$tmp/fig7.csv" <<'EOF'; then pass "fig7 CSV: 61 rows, converged, paper's trends"; else fail "fig7 CSV"; fi
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 61, len(rows)
for k in ("d", "configuration", "shape", "cmi6_si", "cmi6_mm", "cmi3_si", "cmi3_mm",
          "log10_cmi6_si", "converged", "case", "tau_N", "status"):
    assert k in rows[0], k
assert all(r["converged"] == "1" and r["status"] == "ok" for r in rows)
assert all(float(r["cmi6_si"]) > 0 and float(r["cmi3_si"]) > 0 for r in rows)
unlocked = [r for r in rows if r["configuration"] == "unlocked"]
assert len(unlocked) == 1 and unlocked[0]["d"] == ""
c1 = [float(r["cmi6_si"]) for r in rows if r["configuration"] == "1" and r["shape"] == "C"]
c2 = [float(r["cmi6_si"]) for r in rows if r["configuration"] == "2" and r["shape"] == "C"]
assert len(c1) == len(c2) == 15
# locking lowers the CMI; configuration 1 falls with d, configuration 2 rises
u = float(unlocked[0]["cmi6_si"])
assert max(c1 + c2) < u
assert all(a > b for a, b in zip(c1, c1[1:])) and all(a < b for a, b in zip(c2, c2[1:]))
EOF
sig=$(head -c 8 "$tmp/fig7.png" | od -An -tx1 | tr -d ' \n')
if [ "$sig" = "89504e470d0a1a0a" ]; then pass "PNG signature"; else fail "fig7.png signature: $sig"; fi
if head -c 200 "$tmp/fig7.svg" | grep -q "<svg"; then pass "SVG chart"; else fail "fig7.svg: not SVG"; fi

run sweep "$FIG7" --cmi cmi3_mm --chart "$tmp/cmi3.svg"
expect 0 "sweep to stdout with --cmi cmi3_mm"
[ "$(grep -c . "$tmp/out")" -eq 62 ] || fail "sweep CSV on stdout: $(grep -c . "$tmp/out") lines"
[ -s "$tmp/cmi3.svg" ] || fail "--cmi cmi3_mm: no chart"

# a bad sweep file: exit 2, FILE:LINE:COL, nothing written
printf 'robot: %s\ncases:\n  - name: x\n    steps:\n      - {lock: [0], tension: [1, 0, zz]}\n' \
  "$ROBOT" >"$tmp/bad.yaml"
run sweep "$tmp/bad.yaml" -o "$tmp/bad.csv" --chart "$tmp/bad.png"
expect 2 "bad sweep file"
if grep -Eq "^$tmp/bad.yaml:[0-9]+:[0-9]+: " "$tmp/err"; then
  pass "bad sweep: FILE:LINE:COL"
else
  fail "bad sweep: no FILE:LINE:COL message"
fi
[ -e "$tmp/bad.csv" ] || [ -e "$tmp/bad.png" ] && fail "bad sweep: an output was written"
printf 'robot: [1\n' >"$tmp/bad2.yaml"
run sweep "$tmp/bad2.yaml"
expect 2 "malformed sweep YAML"
grep -Eq "^$tmp/bad2.yaml:[0-9]+:[0-9]+: " "$tmp/err" || fail "malformed sweep: no FILE:LINE:COL"
run sweep "$tmp/none.yaml"
expect 2 "missing sweep file"
run sweep "$FIG7" -o /dev/null --chart "$tmp/no/such/dir/x.png"
expect 3 "chart into a missing directory"

# A run no solver can converge: 1e12 tau = 5e12 N makes moments of ~1e10 N*m,
# where the 1e-10 N*m residual tolerance is below double precision.
printf 'robot: %s\ngrid:\n  tension_scale: [1, 1e12]\ncases:\n  - name: huge\n    steps:\n      - {lock: [0], tension: [1, 0, 0]}\n' \
  "$ROBOT" >"$tmp/huge.yaml"
run sweep "$tmp/huge.yaml" -o "$tmp/huge.csv" --chart "$tmp/huge.svg"
expect 1 "sweep with an unconverged run"
if "$PY" - "$tmp/huge.csv" <<'EOF'; then pass "unconverged run flagged"; else fail "unconverged CSV"; fi
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 2
assert rows[0]["converged"] == "1" and rows[1]["converged"] == "0"
assert rows[1]["cmi6_si"] == "" and rows[1]["status"] != "ok"
EOF
grep -qF "$tmp/huge.yaml:5:5: runs[1] (case 'huge'): steps[0] did not converge" "$tmp/err" ||
  fail "unconverged run not listed on stderr at its case's line:column"
[ -s "$tmp/huge.svg" ] || fail "chart with a gap not written"

# ---------------------------------------------------------------- evaluate
tau=$("$PY" -c 'import csv,sys; print(next(csv.DictReader(open(sys.argv[1])))["tau_N"])' \
  "$tmp/fig7.csv")
cat >"$tmp/vib.yaml" <<EOF
# paper VI-B: S-shape locked proximally; its counterpart locks from the tip
steps:
  - {lock: [0], tension: [$tau, 0, 0]}
  - {lock: [0, 8], tension: [0, $("$PY" -c "print(2 * $tau)"), $("$PY" -c "print(2 * $tau)")]}
EOF
run evaluate "$tmp/vib.yaml" --robot "$ROBOT" --format json -o "$tmp/vib.json"
expect 0 "evaluate VI-B pair"
no_stray "$tmp/vib.json"
if "$PY" - "$tmp/vib.json" <<'EOF'; then pass "VI-B pair: same shape, different CMI"; else fail "VI-B pair"; fi
import json, math, sys
d = json.load(open(sys.argv[1]))
assert d["converged"] is True and d["counterpart_found"] is True
assert "counterpart_reason" not in d
# not exact in the paper's model: the junction disk's partially constrained
# tendon force (tests/stiffness/test_strategy.c shows it vanishes as 1/n^2)
assert 0 < d["max_disk_difference_m"] < 1e-3, d["max_disk_difference_m"]
assert 0 < d["max_disk_difference_pct"] < 0.5
seq, cp = d["sequence"], d["counterpart"]
for rep in (seq, cp):
    assert rep["converged"] is True and len(rep["steps"]) == 2
    for s in rep["steps"]:
        assert len(s["disks"]) == 17
        c = s["compliance"]
        assert len(c["matrix"]) == 6 and c["cmi6"] > 0 and c["cmi3"] > 0
assert cp["steps"][0]["locks"] == [16] and cp["steps"][1]["locks"] == [8, 16]
f = seq["steps"][-1]["compliance"]["cmi6"]
r = cp["steps"][-1]["compliance"]["cmi6"]
assert abs(f - r) > 1e-3 * max(f, r), (f, r)
assert d["cmi"]["sequence"]["cmi6"] == f and d["cmi"]["counterpart"]["cmi6"] == r
assert abs(d["cmi"]["ratio"]["cmi6"] - r / f) < 1e-12 * (r / f)
a, b = d["tip"]["sequence"], d["tip"]["counterpart"]
assert 0 < math.dist(a, b) <= d["max_disk_difference_m"] + 1e-15
EOF

if [ "$have_yaml" -eq 1 ]; then
  run evaluate "$tmp/vib.yaml" --robot "$ROBOT"
  expect 0 "evaluate (yaml)"
  "$PY" - "$tmp/out" "$tmp/vib.json" <<'EOF' || fail "evaluate: YAML != JSON"
import json, sys, yaml
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k not in ("solve_time_s", "time_s")}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o
assert strip(yaml.safe_load(open(sys.argv[1]))) == strip(json.load(open(sys.argv[2])))
EOF
fi

# no counterpart: case3's robot has no mechanism at disk 16; a sequence that
# starts with two locks does not have the strategy's form
run evaluate "$SRC/configs/sequences/case3.yaml" --format json
expect 0 "evaluate case3"
if "$PY" - "$tmp/out" <<'EOF'; then pass "case3: no counterpart, with reason"; else fail "case3"; fi
import json, sys
d = json.load(open(sys.argv[1]))
assert d["counterpart_found"] is False and d["counterpart"] is None
assert d["counterpart_reason"].startswith("no counterpart:") and "16" in d["counterpart_reason"]
assert d["max_disk_difference_m"] is None
assert d["sequence"]["converged"] is True
assert d["cmi"]["sequence"]["cmi6"] > 0 and d["cmi"]["counterpart"] is None
EOF
printf 'steps:\n  - {lock: [0, 8], tension: [5, 0, 0]}\n' >"$tmp/two.yaml"
run evaluate "$tmp/two.yaml" --robot "$ROBOT" --format json
expect 0 "evaluate a sequence of another form"
"$PY" - "$tmp/out" <<'EOF' || fail "two locks at step 1: reason"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["counterpart_found"] is False and "steps[0]" in d["counterpart_reason"]
EOF

# a step that does not converge: exit 1, reported without a shape (lib_cli.sh)
noconv_fixture "$tmp"
run evaluate "$tmp/noconv.yaml" --format json -o "$tmp/nc.json"
expect 1 "evaluate: a step does not converge"
"$PY" - "$tmp/nc.json" <<'EOF' || fail "evaluate non-convergence report"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["converged"] is False
s = d["sequence"]["steps"][-1]
assert s["converged"] is False and "disks" not in s and "compliance" not in s
assert d["max_disk_difference_m"] is None and d["cmi"]["sequence"] is None
EOF

finish
