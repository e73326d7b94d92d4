#!/usr/bin/env bash
# cli_results.sh: results that must not drift (issue 23, item 8).
#   - solve --repeat N reports exactly what solve without it reports (only
#     the times and the repetition count differ): the first solve is kept,
#     the repetitions only time the same step from the same saved state;
#   - examples/fig7.csv is what `lockplan sweep configs/sweeps/fig7.yaml`
#     gives now (the command of README "Compliance and Fig. 7" and of
#     `make pictures`), column by column within the accuracy of each:
#       cmi* (relative 1e-7): the compliance is accurate to about 1e-8
#         relative (README: Compliance and Fig. 7) and a CMI is a product of
#         up to 6 of its singular values, so 6e-8 at most; the file's 10
#         significant digits round at 5e-10;
#       log10_* (absolute 5e-8): 1e-7 relative / ln 10;
#       tip_*_m (absolute 1e-9 m): an equilibrium within the 1e-10 N*m
#         tolerance moves the tip by at most |C| 1e-10, |C| < 10 m/N here;
#       tau_N (relative 1e-9): a closed form of the robot's numbers;
#       residual_Nm: rounding noise (6.65e-14 vs 6.66e-14 between builds):
#         only below the solver's 1e-10 N*m in both;
#       d, configuration, shape, converged, case, status: equal.
#     The file shipped before this test differed from a fresh run by 3e-9
#     relative in cmi6 (9th-10th digit): inside these bounds, so the test
#     also checks that the file is the current run to its printed digits
#     (relative 1e-9 on cmi*), which that file failed.
# Usage: bash cli_results.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_results.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_results.sh LOCKPLAN_BINARY SOURCE_DIR}
LOCKPLAN=$(readlink -f "$LOCKPLAN")

. "$(dirname "$0")/lib_cli.sh"
cd "$tmp" || exit 1

# ---------------------------------------------------------------- --repeat
for seq in case3 case1-tipload; do
  for n in 1 5; do
    "$LOCKPLAN" solve "$SRC/configs/sequences/$seq.yaml" --repeat $n --format json -o "r$n.json" ||
      fail "$seq --repeat $n: exit $?"
  done
  if "$PY" - r1.json r5.json <<'EOF'; then pass "$seq: --repeat 5 reports what --repeat 1 does"; else fail "$seq: --repeat 5 drifts"; fi
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
allowed = {"solve_time_s", "repetitions", "repeat", "time_s"}
def diff(x, y, path):
    if isinstance(x, dict) and isinstance(y, dict):
        assert set(x) == set(y), path
        for k in x:
            if k not in allowed:
                diff(x[k], y[k], path + "." + k)
    elif isinstance(x, list) and isinstance(y, list):
        assert len(x) == len(y), path
        for i, (u, v) in enumerate(zip(x, y)):
            diff(u, v, "%s[%d]" % (path, i))
    else:
        assert x == y, "%s: %r != %r" % (path, x, y)
diff(a, b, "")
assert all(s["repetitions"] == 5 for s in b["steps"]), [s["repetitions"] for s in b["steps"]]
EOF
done

# ---------------------------------------------------------------- examples/fig7.csv
"$LOCKPLAN" sweep "$SRC/configs/sweeps/fig7.yaml" -o fig7.csv 2>/dev/null || fail "fig7 sweep: exit $?"
if "$PY" - fig7.csv "$SRC/examples/fig7.csv" <<'EOF'; then pass "examples/fig7.csv is a fresh run"; else fail "examples/fig7.csv differs from a fresh run"; fi
import csv, math, sys
fresh, shipped = (list(csv.DictReader(open(f))) for f in sys.argv[1:3])
assert len(fresh) == len(shipped) == 61, (len(fresh), len(shipped))
assert list(fresh[0]) == list(shipped[0])
def close(a, b, rel=0.0, abs_=0.0):
    if a == "" or b == "":
        return a == b
    x, y = float(a), float(b)
    return abs(x - y) <= max(abs_, rel * max(abs(x), abs(y)))
for i, (f, s) in enumerate(zip(fresh, shipped)):
    for k in f:
        if k in ("d", "configuration", "shape", "converged", "case", "status"):
            ok = f[k] == s[k]
        elif k.startswith("cmi"):
            ok = close(f[k], s[k], rel=1e-9)  # the file's own digits (5e-10) and the run's
            assert close(f[k], s[k], rel=1e-7), (i, k, f[k], s[k])
        elif k.startswith("log10_"):
            ok = close(f[k], s[k], abs_=5e-8)
        elif k.startswith("tip_"):
            ok = close(f[k], s[k], abs_=1e-9)
        elif k == "tau_N":
            ok = close(f[k], s[k], rel=1e-9)
        elif k == "residual_Nm":
            ok = all(v == "" or float(v) <= 1e-10 for v in (f[k], s[k]))
        else:
            raise AssertionError("column %s has no rule" % k)
        assert ok, "row %d, %s: fresh %s, shipped %s" % (i + 2, k, f[k], s[k])
EOF

finish
