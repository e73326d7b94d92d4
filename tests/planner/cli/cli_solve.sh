#!/usr/bin/env bash
# cli_solve.sh: drives `lockplan solve` end to end: help and usage, exit codes
# (0 converged, 1 a step did not converge, 2 bad input, 3 output not
# written), FILE:LINE:COL messages for bad YAML, the JSON/YAML/CSV reports and
# their stable keys, atomic -o (never a partial or stray file), and the steps
# CSV (--steps-csv) against the report.
# Usage: bash cli_solve.sh LOCKPLAN_BINARY SOURCE_DIR
set -u


LOCKPLAN=${1:?usage: cli_solve.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_solve.sh LOCKPLAN_BINARY SOURCE_DIR}
SEQ="$SRC/configs/sequences/case1.yaml"

. "$(dirname "$0")/lib_cli.sh"

# ---------------------------------------------------------------- help, usage
for args in "--help" "help" "help solve" "solve --help" "solve -h"; do
  # shellcheck disable=SC2086
  run $args
  expect 0 "lockplan $args"
  [ -s "$tmp/out" ] || fail "lockplan $args: no help on stdout"
  [ -s "$tmp/err" ] && fail "lockplan $args: wrote to stderr"
done
run help solve
grep -q -- "--repeat" "$tmp/out" || fail "help solve does not mention --repeat"

run
expect 2 "no arguments"
grep -q "usage" "$tmp/err" || fail "no arguments: no usage on stderr"
[ -s "$tmp/out" ] && fail "no arguments: wrote to stdout"

for args in "solve" "solve --bogus $SEQ" "solve $SEQ --repeat 0" "solve $SEQ --repeat" \
  "solve $SEQ --format xml" "solve $SEQ --length spline" "solve $SEQ --tol -1" \
  "solve $SEQ --chord-points x" "solve $SEQ $SEQ" "frobnicate" "help frobnicate"; do
  # shellcheck disable=SC2086
  run $args
  expect 2 "bad arguments: $args"
  [ -s "$tmp/out" ] && fail "bad arguments: $args: wrote to stdout"
done

# ---------------------------------------------------------------- bad input
printf 'robot: ../robots/none.yaml\nsteps:\n  - lock: [0, 10\n    tension: [1, 0, 0]\n' \
  >"$tmp/bad.yaml"
run solve "$tmp/bad.yaml" -o "$tmp/never.json"
expect 2 "malformed sequence"
if grep -Eq "^$tmp/bad.yaml:[0-9]+:[0-9]+: " "$tmp/err"; then
  pass "malformed sequence: FILE:LINE:COL message"
else
  fail "malformed sequence: no FILE:LINE:COL message"
fi
[ -e "$tmp/never.json" ] && fail "malformed sequence: an output file was written"
no_stray "$tmp/never.json"

echo keep >"$tmp/keep.json"
run solve "$tmp/bad.yaml" -o "$tmp/keep.json"
expect 2 "malformed sequence over an existing output"
[ "$(cat "$tmp/keep.json")" = keep ] || fail "bad input changed an existing output file"

run solve "$tmp/does-not-exist.yaml"
expect 2 "missing sequence file"

if [ ! -f "$SEQ" ]; then
  echo "FAIL: $SEQ is missing; the remaining checks need the shipped configs"
  exit 1
fi

printf 'n_disk: 10\nlength: [0.2\n' >"$tmp/bad_robot.yaml"
run solve "$SEQ" --robot "$tmp/bad_robot.yaml"
expect 2 "malformed robot"
grep -Eq "^$tmp/bad_robot.yaml:[0-9]+:[0-9]+: " "$tmp/err" ||
  fail "malformed robot: no FILE:LINE:COL message"

# ---------------------------------------------------------------- a good run
run solve "$SEQ" --format json -o "$tmp/r.json"
expect 0 "solve case1 -o r.json"
[ -s "$tmp/out" ] && fail "-o: report also went to stdout"
no_stray "$tmp/r.json"
if "$PY" - "$tmp/r.json" <<'EOF'; then pass "JSON report has the stable keys"; else fail "JSON report"; fi
import json, math, sys
d = json.load(open(sys.argv[1]))
assert d["tool"]["name"] == "lockplan"
assert d["units"] == {"length": "m", "force": "N", "moment": "N*m", "angle": "rad", "time": "s"}
assert d["converged"] is True
n = d["robot"]["n_disk"]
steps = d["steps"]
assert len(steps) == d["sequence"]["n_step"] >= 1
for i, s in enumerate(steps):
    assert s["index"] == i and s["step"] == i + 1
    assert s["converged"] is True
    assert isinstance(s["solve_time_s"], float) and s["solve_time_s"] >= 0
    assert s["residual"] <= d["solver"]["tol_residual"]
    assert len(s["tensions"]) == d["robot"]["n_tendon"]
    assert len(s["disks"]) == n + 1
    for j, disk in enumerate(s["disks"]):
        p, R = disk["position"], disk["rotation"]
        assert len(p) == 3 and all(math.isfinite(x) for x in p)
        assert len(R) == 3 and all(len(row) == 3 for row in R)
        # rotation rows are orthonormal
        for a in range(3):
            for b in range(3):
                dot = sum(R[a][k] * R[b][k] for k in range(3))
                assert abs(dot - (a == b)) < 1e-9, (i, j, a, b, dot)
    assert s["disks"][0]["position"] == [0.0, 0.0, 0.0]
    assert len(s["portions"]) == max(len(s["locks"]) - 1, 0)
    for po in s["portions"]:
        assert po["from"] < po["to"]
        assert len(po["recorded_lengths"]) == len(po["current_lengths"]) == d["robot"]["n_backbone"]
        assert len(po["internal_moment"]) == 3
EOF

run solve "$SEQ"
expect 0 "solve case1 (yaml on stdout)"
cp "$tmp/out" "$tmp/r.yaml"
if "$PY" -c 'import yaml' 2>/dev/null; then
  if "$PY" - "$tmp/r.yaml" "$tmp/r.json" <<'EOF'; then pass "YAML report = JSON report"; else fail "YAML report"; fi
import json, sys, yaml
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k != "solve_time_s"}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o
y = yaml.safe_load(open(sys.argv[1]))
j = json.load(open(sys.argv[2]))
assert strip(y) == strip(j)
EOF
else
  echo "skip: "$PY" yaml module not installed; YAML report not parsed"
fi

run solve "$SEQ" --format csv
expect 0 "solve case1 --format csv"
if "$PY" - "$tmp/out" "$tmp/r.json" <<'EOF'; then pass "CSV report"; else fail "CSV report"; fi
import csv, json, sys
rows = list(csv.reader(open(sys.argv[1])))
d = json.load(open(sys.argv[2]))
assert rows[0] == ["step", "disk", "converged", "x_m", "y_m", "z_m",
                   "r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"]
n = d["robot"]["n_disk"]
assert len(rows) == 1 + len(d["steps"]) * (n + 1)
last = d["steps"][-1]["disks"][-1]
row = rows[-1]
assert int(row[0]) == len(d["steps"]) and int(row[1]) == n and row[2] == "1"
assert [float(x) for x in row[3:6]] == last["position"]
assert [float(x) for x in row[6:]] == [x for r in last["rotation"] for x in r]
EOF

run solve "$SEQ" --format json --repeat 3 --length chord --chord-points 4
expect 0 "--repeat 3 --length chord --chord-points 4"
"$PY" - "$tmp/out" <<'EOF' || fail "--repeat/--length not reported"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["solver"]["repeat"] == 3
for s in d["steps"]:
    assert s["repetitions"] == 3
    assert s["length_method"] == {"method": "chord", "points": 4}
EOF

for c in 1 2 3; do
  run solve "$SRC/configs/sequences/case$c.yaml" --format json
  expect 0 "shipped sequence case$c converges"
done

# ---------------------------------------------------------------- output errors
touch "$tmp/plain"
run solve "$SEQ" -o "$tmp/plain/r.json"
expect 3 "-o under a regular file"
run solve "$SEQ" -o "$tmp/no/such/dir/r.json"
expect 3 "-o into a missing directory"
run solve "$SEQ" -o "$tmp"
expect 3 "-o onto a directory"
mkdir "$tmp/ro"
chmod 555 "$tmp/ro"
if [ -w "$tmp/ro" ]; then
  echo "skip: running as a user who can write to a read-only directory"
else
  run solve "$SEQ" -o "$tmp/ro/r.json"
  expect 3 "-o into an unwritable directory"
  [ -z "$(ls -A "$tmp/ro")" ] || fail "unwritable directory: files left: $(ls -A "$tmp/ro")"
fi
if [ -c /dev/full ]; then
  run solve "$SEQ" -o /dev/full
  expect 3 "-o /dev/full"
  "$LOCKPLAN" solve "$SEQ" >/dev/full 2>"$tmp/err"
  rc=$?
  expect 3 "stdout on a full device"
fi

# ---------------------------------------------------------------- non-convergence
# The second step of tests/fixtures/noconv.yaml has no equilibrium the
# solver reaches. (A --tol below what double precision resolves, which this
# used to force non-convergence with, is refused as input: cli_messages.sh.)
noconv_fixture "$tmp"
run solve "$tmp/noconv.yaml" --format json -o "$tmp/nc.json"
expect 1 "a step that does not converge"
no_stray "$tmp/nc.json"
if "$PY" - "$tmp/nc.json" <<'EOF'; then pass "failed step reported without a shape"; else fail "failed step report"; fi
import json, sys
d = json.load(open(sys.argv[1]))
assert d["converged"] is False
s = d["steps"][-1]
assert s["converged"] is False and s["index"] == 1
assert "disks" not in s and "portions" not in s
assert s["message"] and s["iterations"] >= 0
assert s["residual"] is None or s["residual"] > d["solver"]["tol_residual"]
assert all(t["converged"] for t in d["steps"][:-1])
EOF
grep -qF "steps[1] failed" "$tmp/err" || fail "non-convergence not explained on stderr"

run solve "$tmp/noconv.yaml" --format csv
expect 1 "a step that does not converge, as csv"
[ "$(tail -n 1 "$tmp/out")" = "2,,0,,,,,,,,,,,," ] || fail "csv row of a failed step: $(tail -n 1 "$tmp/out")"
# --tol below the robot's rounding floor is bad input, before any solve
run solve "$SEQ" --tol 1e-30
expect 2 "--tol 1e-30 (below 2^-52 EI/L)"
[ -s "$tmp/out" ] && fail "--tol 1e-30: wrote to stdout"

# An absurd tension (1e6 N) on the shipped robot: either the model finds no
# equilibrium (exit 1, step flagged) or it converges (exit 0); never a shape
# for a failed step, never another exit code.
robot=$("$PY" -c 'import json,os,sys; print(os.path.abspath(json.load(open(sys.argv[1]))["robot"]["path"]))' "$tmp/r.json")
n_tendon=$("$PY" -c 'import json,sys; print(json.load(open(sys.argv[1]))["robot"]["n_tendon"])' "$tmp/r.json")
tensions=$("$PY" -c "print(', '.join(['1e6'] + ['0'] * ($n_tendon - 1)))")
locks=$("$PY" -c 'import json,sys; print(json.load(open(sys.argv[1]))["steps"][0]["locks"])' "$tmp/r.json")
printf 'robot: %s\nsteps:\n  - lock: %s\n    tension: [%s]\n' "$robot" "$locks" "$tensions" \
  >"$tmp/absurd.yaml"
run solve "$tmp/absurd.yaml" --format json -o "$tmp/absurd.json"
if [ "$rc" -eq 2 ]; then
  echo "skip: absurd-tension sequence not accepted by the loader: $(head -1 "$tmp/err")"
elif [ "$rc" -eq 0 ] || [ "$rc" -eq 1 ]; then
  "$PY" - "$tmp/absurd.json" "$rc" <<'EOF' || fail "absurd tension report"
import json, sys
d = json.load(open(sys.argv[1]))
s = d["steps"][0]
assert s["converged"] is (sys.argv[2] == "0")
assert ("disks" in s) is s["converged"]
EOF
  pass "absurd tension (exit $rc)"
else
  fail "absurd tension: exit $rc"
fi
no_stray "$tmp/absurd.json"

# ---------------------------------------------------------------- --steps-csv
# one row per step, its numbers those of the report bit for bit, the unit in
# every column's name; a step that did not converge is a row with converged 0
run solve "$SRC/configs/sequences/case3.yaml" -o "$tmp/c3.json" --steps-csv "$tmp/c3.csv"
expect 0 "solve case3 --steps-csv"
"$PY" - "$tmp/c3.json" "$tmp/c3.csv" <<'EOF' && pass "steps CSV: the report's steps, with units" || fail "steps CSV of case3"
import csv, json, sys
r = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
head = open(sys.argv[2]).readline().strip().split(",")
assert head == ["step", "index", "converged", "status", "iterations", "evaluations", "residual_Nm",
                "constraint_residual_m", "solve_time_s", "repetitions", "model", "locks",
                "tension_1_N", "tension_2_N", "tension_3_N", "displacement_1_m",
                "displacement_2_m", "displacement_3_m", "tip_x_m", "tip_y_m", "tip_z_m"], head
assert len(rows) == len(r["steps"]) == 3
for row, s in zip(rows, r["steps"]):
    assert int(row["step"]) == s["step"] and int(row["index"]) == s["index"]
    assert row["converged"] == "1" and row["status"] == s["status"] == "success"
    assert int(row["iterations"]) == s["iterations"] and int(row["evaluations"]) == s["evaluations"]
    assert float(row["residual_Nm"]) == s["residual"]
    assert float(row["constraint_residual_m"]) == s["constraint_residual"]
    assert float(row["solve_time_s"]) == s["solve_time_s"]
    assert row["locks"] == ";".join(str(k) for k in s["locks"])
    assert [float(row["tension_%d_N" % k]) for k in (1, 2, 3)] == s["tensions"]
    assert [float(row["displacement_%d_m" % k]) for k in (1, 2, 3)] == s["displacements"]
    assert [float(row[c]) for c in ("tip_x_m", "tip_y_m", "tip_z_m")] == s["disks"][-1]["position"]
assert rows[2]["locks"] == "0;4;12"
EOF
noconv_fixture "$tmp"
run solve "$tmp/noconv.yaml" -o "$tmp/nc.yaml" --steps-csv "$tmp/nc.csv"
expect 1 "solve a sequence that does not converge, --steps-csv"
"$PY" - "$tmp/nc.csv" <<'EOF' && pass "steps CSV: the failed step has converged 0, no tip" || fail "steps CSV of a failed step"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["converged"] for r in rows] == ["1", "0"]
bad = rows[1]
assert bad["status"] != "success" and float(bad["residual_Nm"]) > 0 and int(bad["iterations"]) > 0
assert bad["tip_x_m"] == bad["tip_y_m"] == bad["tip_z_m"] == "" and bad["model"] == ""
assert bad["locks"] == "7;11;12" and bad["tension_1_N"] != ""
EOF
run solve "$SEQ" -o "$tmp/x.yaml" --steps-csv -
head -1 "$tmp/out" | grep -q "^step,index,converged" && pass "--steps-csv - with -o FILE: CSV on stdout" ||
  fail "--steps-csv -"
run solve "$SEQ" --steps-csv -
expect 2 "--steps-csv - with the report on stdout"
run solve "$SEQ" -o "$tmp/y.yaml" --steps-csv "$tmp/nodir/s.csv"
expect 3 "--steps-csv into a missing directory"

finish
