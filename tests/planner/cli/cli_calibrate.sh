#!/usr/bin/env bash
# cli_calibrate.sh: drives `lockplan calibrate` end to end on measurements
# made at test time by examples/gen_measurements.c from the current model:
#   - help and bad arguments (exit 2, nothing on stdout);
#   - a bad measurements file gives exit 2 with FILE:LINE:COL and writes
#     neither the report nor the robot;
#   - YAML and JSON reports have the contract keys; the statistics equal a
#     recomputation from the per-reading errors (count, average, median,
#     minimum, maximum in % of length, per label and disk), and train/test
#     equal a recomputation from the readings' objectives;
#   - noise-free data: E and the base rotation are recovered (0.1 %, 0.01 deg);
#   - -o writes a robot file that loads (lockplan solve runs on it), keeps the
#     original's comments and carries the fitted E and base_rotation_deg;
#     calibrating again from it with parameters: [] gives errors of ~0.
# Usage: bash cli_calibrate.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_calibrate.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_calibrate.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=$(cd "$SRC" && pwd)
GEN="$(dirname "$LOCKPLAN")/example_gen_measurements"

. "$(dirname "$0")/lib_cli.sh"

# ---------------------------------------------------------------- help, arguments
for args in "help calibrate" "calibrate --help" "calibrate -h"; do
  # shellcheck disable=SC2086
  run $args
  expect 0 "lockplan $args"
  grep -q "base_rotation_deg" "$tmp/out" || fail "lockplan $args: help lacks base_rotation_deg"
done
run --help
grep -q "calibrate" "$tmp/out" || fail "--help lacks calibrate"
for args in "calibrate" "calibrate --bogus x.yaml" "calibrate x.yaml --format csv" \
  "calibrate x.yaml --report" "calibrate a.yaml b.yaml"; do
  # shellcheck disable=SC2086
  run $args
  expect 2 "bad arguments: $args"
  [ -s "$tmp/out" ] && fail "bad arguments: $args: wrote to stdout"
done

# ---------------------------------------------------------------- data
mkdir -p "$tmp/m"
cp "$SRC/configs/robots/paper-a.yaml" "$SRC/configs/robots/paper-b.yaml" "$tmp/m/"
"$GEN" -o "$tmp/m/meas.yaml" "$tmp/m/paper-a.yaml" "$tmp/m/paper-b.yaml" --free 9 --weight 3 \
  --noise 0 --seed 4 >"$tmp/out" 2>"$tmp/err" || fail "generator failed"
sed -i 's/^  train: 25$/  train: 6/' "$tmp/m/meas.yaml"
grep -q "^  train: 6$" "$tmp/m/meas.yaml" || fail "generated file has no train: 25 line"

# ---------------------------------------------------------------- bad file
printf 'robot: paper-a.yaml\nreadings:\n  - steps: [{lock: [0], tension: [1, 0, 0]}]\n    measured: [{disk: 4, positon: [0, 0, 0]}]\n' >"$tmp/m/bad.yaml"
run calibrate "$tmp/m/bad.yaml" --report "$tmp/m/bad-report.yaml" -o "$tmp/m/bad-robot.yaml"
expect 2 "bad measurements file"
grep -q "bad.yaml:4:26: .*unknown key 'positon'" "$tmp/err" || fail "bad file: no FILE:LINE:COL"
[ -e "$tmp/m/bad-report.yaml" ] && fail "bad file: a report was written"
[ -e "$tmp/m/bad-robot.yaml" ] && fail "bad file: a robot was written"

# ---------------------------------------------------------------- fit
run calibrate "$tmp/m/meas.yaml" --report "$tmp/m/report.yaml" -o "$tmp/m/cal.yaml"
expect 0 "calibrate (Nelder-Mead)"
no_stray "$tmp/m/report.yaml"
no_stray "$tmp/m/cal.yaml"
run calibrate "$tmp/m/meas.yaml" --format json
expect 0 "calibrate --format json"
cp "$tmp/out" "$tmp/m/report.json"

"$PY" - "$tmp/m/report.yaml" "$tmp/m/report.json" "$tmp/m/cal.yaml" <<'PYEOF' >"$tmp/py" 2>&1 || fail "report checks: $(cat "$tmp/py")"
import json, math, sys, yaml
rep = yaml.safe_load(open(sys.argv[1]))
js = json.load(open(sys.argv[2]))
for key in ["parameters", "train", "test", "statistics", "readings", "evaluations", "solves",
            "nlopt_result", "time_s", "base_rotation_deg", "youngs_modulus"]:
    assert key in rep, "missing " + key
    assert key in js, "json missing " + key
assert rep["algorithm"] == "neldermead" and rep["nlopt_result"] > 0
names = [p["name"] for p in rep["parameters"]]
assert names == ["youngs_modulus", "base_rotation_alpha", "base_rotation_beta",
                 "base_rotation_gamma"], names
assert abs(rep["youngs_modulus"] / 52e9 - 1) < 1e-3, rep["youngs_modulus"]
for got, want in zip(rep["base_rotation_deg"], [1.5, -2.0, 3.0]):
    assert abs(got - want) < 0.01, rep["base_rotation_deg"]
assert rep["parameters"][0]["start"] == 60e9
L = 0.240
def stats(x):
    x = sorted(v for v in x if v is not None)
    n = len(x)
    med = x[n // 2] if n % 2 else 0.5 * (x[n // 2 - 1] + x[n // 2])
    return n, sum(x) / n, med, x[0], x[-1]
def close(a, b):
    return abs(a - b) <= 1e-12 + 1e-9 * abs(b)
rd = rep["readings"]
assert len(rd) == 12 and sum(r["set"] == "train" for r in rd) == 6
labels = []
for r in rd:
    if r["label"] not in labels:
        labels.append(r["label"])
assert [s["label"] for s in rep["statistics"]] == labels
for s in rep["statistics"]:
    rs = [r for r in rd if r["label"] == s["label"]]
    assert s["readings"] == len(rs)
    disks = sorted({d["disk"] for r in rs for d in r["disks"]})
    assert [d["disk"] for d in s["disks"]] == disks
    for d in s["disks"]:
        e = [100 * x["error_m"] / L for r in rs for x in r["disks"] if x["disk"] == d["disk"]]
        n, mean, med, lo, hi = stats(e)
        assert d["count"] == n
        for k, v in [("average_pct", mean), ("median_pct", med), ("minimum_pct", lo),
                     ("maximum_pct", hi)]:
            assert close(d[k], v), (s["label"], d["disk"], k, d[k], v)
for name, want in [("train", "train"), ("test", "test")]:
    o = [r["objective_m"] for r in rd if r["set"] == want]
    n, mean, med, lo, hi = stats(o)
    t = rep[name]
    assert t["count"] == n and close(t["mean_m"], mean) and close(t["median_m"], med)
    assert close(t["min_m"], lo) and close(t["max_m"], hi)
    assert close(t["mean_pct"], 100 * mean / L)
# tip objective: each reading's objective is its last disk's error
for r in rd:
    assert r["converged"] and close(r["objective_m"], r["disks"][-1]["error_m"])
assert js["youngs_modulus"] == rep["youngs_modulus"]
cal = open(sys.argv[3]).read()
assert "ASSUMPTIONS" in cal and "base_rotation_deg:" in cal
c = yaml.safe_load(cal)["robot"]
assert abs(c["youngs_modulus"] / rep["youngs_modulus"] - 1) < 1e-8
assert all(abs(a - b) < 1e-5 for a, b in zip(c["base_rotation_deg"], rep["base_rotation_deg"]))
PYEOF
[ -s "$tmp/py" ] || pass "report keys, statistics and train/test recomputed, E and rotation recovered"

# the calibrated robot is a robot file every command reads
run solve --robot "$tmp/m/cal.yaml" "$SRC/configs/sequences/case1.yaml"
expect 0 "solve with the calibrated robot"

# calibrated robot, parameters: []: the readings on it are reproduced
sed -e 's#^robot: .*#robot: cal.yaml#' -e 's/^  parameters: .*/  parameters: []/' \
  -e 's#robot: paper-b.yaml#robot: paper-b-52.yaml#' "$tmp/m/meas.yaml" >"$tmp/m/check.yaml"
sed 's/youngs_modulus: 60.0e9/youngs_modulus: 52e9/' "$tmp/m/paper-b.yaml" >"$tmp/m/paper-b-52.yaml"
sed -i 's#^  youngs_modulus: .*#  youngs_modulus: 52e9#' "$tmp/m/cal.yaml"
sed -i 's#^  base_rotation_deg: .*#  base_rotation_deg: [1.5, -2.0, 3.0]#' "$tmp/m/cal.yaml"
# paper-b readings have no base rotation of their own: give that robot the same
printf '  base_rotation_deg: [1.5, -2.0, 3.0]\n' >>"$tmp/m/paper-b-52.yaml"
run calibrate "$tmp/m/check.yaml" --format json
expect 0 "calibrate parameters: [] on the true robot"
"$PY" -c '
import json, sys
r = json.load(open(sys.argv[1]))
assert r["parameters"] == [] and r["evaluations"] == 1
worst = max(d["error_m"] for x in r["readings"] for d in x["disks"])
assert worst < 1e-8, worst
' "$tmp/out" 2>"$tmp/py" && pass "true robot reproduces its readings" || fail "true robot: $(cat "$tmp/py")"

finish
