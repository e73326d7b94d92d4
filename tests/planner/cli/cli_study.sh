#!/usr/bin/env bash
# cli_study.sh: drives `lockplan study` end to end on a small study (two
# placements x three sampled targets x objectives none and range: 12 rows):
# help and usage, FILE:LINE:COL for a bad study (exit 2, nothing written),
# the CSV (one row per plan, in index order) and its summary (the medians
# recomputed here from the CSV) and chart, the same file with --jobs 1 and
# 2, a run killed with SIGKILL and resumed (the final file equals the
# uninterrupted run's), and with MPI (when the build has it) 1, 2 and 3
# ranks giving the same file. Files are compared without their last column
# (time_s, the wall time of each plan, the one field that differs).
# Usage: bash cli_study.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_study.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_study.sh LOCKPLAN_BINARY SOURCE_DIR}
LOCKPLAN=$(readlink -f "$LOCKPLAN")
SRC=$(readlink -f "$SRC")

. "$(dirname "$0")/lib_cli.sh"

cat >"$tmp/study.yaml" <<YAML
name: cli-study
robot: $SRC/configs/robots/paper-a.yaml
designs: {placements: [[0, 8, 16], [0, 4, 12]]}
targets:
  sample: {count: 3, seed: 3, shapes: [c, s], gravity: [0, 0, -9.81]}
objectives: [none, range]
search: {seed: 5, beam_width: 4, refine: 2, max_solves: 3000, time_limit_s: 600}
summary: {quantiles: [0.1, 0.5, 0.9], mark: [[0, 8, 16]]}
YAML

# the file without its last column (time_s)
strip() { sed -E 's/,[^,]*$//' "$1"; }
# same_rows A B: both files exist and are equal but for time_s
same_rows() { [ -s "$1" ] && [ -s "$2" ] && cmp -s <(strip "$1") <(strip "$2"); }

# ---------------------------------------------------------------- help, usage
run study --help
expect 0 "lockplan study --help"
grep -q -- "--resume" "$tmp/out" || fail "study --help: no help on stdout"
for args in "study" "study $tmp/study.yaml" "study $tmp/study.yaml -o x.csv --jobs 0" \
  "study $tmp/study.yaml -o x.csv --bogus"; do
  # shellcheck disable=SC2086
  run $args
  expect 2 "bad arguments: $args"
done

# ---------------------------------------------------------------- bad study
sed 's/objectives: \[none, range\]/objectives: [none, fastest]/' "$tmp/study.yaml" >"$tmp/bad.yaml"
run study "$tmp/bad.yaml" -o "$tmp/never.csv"
expect 2 "bad objective"
grep -q "bad.yaml:6:20: objectives\[1\]: expected none, min_cmi, max_cmi or range" "$tmp/err" ||
  fail "bad objective: no FILE:LINE:COL message"
[ -e "$tmp/never.csv" ] || [ -e "$tmp/never.csv.part" ] && fail "bad study: a file was written"

# ---------------------------------------------------------------- serial run
run study "$tmp/study.yaml" -o "$tmp/a.csv" --jobs 1
expect 0 "serial run"
[ "$(wc -l <"$tmp/a.csv")" -eq 13 ] || fail "serial run: want 12 rows and a header"
[ -e "$tmp/a.csv.part" ] && fail "serial run: the .part file is left"
grep -q "lockplan study: 12 plans (0 resumed)" "$tmp/err" || fail "serial run: no final summary line"
"$PY" - "$tmp/a.csv" "$tmp/a.summary.yaml" <<'PYEOF' || fail "summary does not match the CSV"
import csv, sys, yaml
rows = list(csv.DictReader(open(sys.argv[1])))
assert [int(r["index"]) for r in rows] == list(range(12)), "rows not in index order"
summ = yaml.safe_load(open(sys.argv[2]))
assert summ["plans"] == 12 and summ["designs_run"] == 2
for d in summ["designs"]:
    mine = [r for r in rows if int(r["design"]) == d["design"]]
    assert d["plans"] == len(mine)
    ranges = sorted(float(r["range"]) for r in mine if r["objective"] == "range" and r["range"])
    assert d["targets_with_range"] == len(ranges)
    if ranges:  # nearest-rank median
        med = ranges[int(0.5 * (len(ranges) - 1) + 0.5)]
        assert abs(d["range_median"] - med) <= 1e-12 * med, (d["range_median"], med)
    reached = sum(int(r["reached"]) for r in mine)
    assert abs(d["reach_rate"] - reached / len(mine)) < 1e-12
assert summ["marked"][0]["locks"] == [0, 8, 16]
PYEOF
head -c 8 "$tmp/a.png" | od -An -c | grep -q "P   N   G" || fail "chart: not a PNG"

# ---------------------------------------------------------------- threads
run study "$tmp/study.yaml" -o "$tmp/b.csv" --jobs 2 --summary "$tmp/b.json" --no-chart
expect 0 "two threads"
same_rows "$tmp/a.csv" "$tmp/b.csv" && pass "two threads: same file" ||
  fail "two threads: the file differs from the serial run's"
"$PY" -c "import json,sys; json.load(open(sys.argv[1]))" "$tmp/b.json" || fail "summary: bad JSON"

# ---------------------------------------------------------------- kill and resume
"$LOCKPLAN" study "$tmp/study.yaml" -o "$tmp/k.csv" --jobs 1 --no-chart >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ -e "$tmp/k.csv.part" ] && [ "$(wc -l <"$tmp/k.csv.part")" -ge 4 ] && break
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
if [ -e "$tmp/k.csv" ]; then
  fail "kill: the run finished before it was killed"
else
  kept=$(($(wc -l <"$tmp/k.csv.part") - 1))
  run study "$tmp/study.yaml" -o "$tmp/k.csv" --resume --no-chart
  expect 0 "resume after SIGKILL"
  grep -q "($kept resumed)" "$tmp/err" || fail "resume: want $kept rows resumed"
  same_rows "$tmp/a.csv" "$tmp/k.csv" && pass "resume: same file as uninterrupted" ||
    fail "resume: the file differs from the uninterrupted run's"
fi
# resuming a finished file runs nothing and writes the same
run study "$tmp/study.yaml" -o "$tmp/k.csv" --resume --no-chart
expect 0 "resume of a finished file"
grep -q "(12 resumed)" "$tmp/err" || fail "resume of a finished file: not all rows kept"
# a file of another study is refused
printf 'index,x\n' >"$tmp/other.csv"
run study "$tmp/study.yaml" -o "$tmp/other.csv" --resume
expect 3 "resume of another file"
grep -q "other.csv:1:1: not a study results file" "$tmp/err" || fail "another file: no message"

# ---------------------------------------------------------------- MPI
if grep -q "MPI: this build runs" <("$LOCKPLAN" study --help) && command -v mpirun >/dev/null; then
  asroot=""
  [ "$(id -u)" -eq 0 ] && asroot="--allow-run-as-root"
  for k in 1 2 3; do
    # Open MPI's own allocations are not ours to check for leaks
    ASAN_OPTIONS=detect_leaks=0 mpirun --oversubscribe $asroot -n $k \
      "$LOCKPLAN" study "$tmp/study.yaml" -o "$tmp/m$k.csv" --no-chart >"$tmp/out" 2>"$tmp/err"
    rc=$?
    expect 0 "mpirun -n $k"
    same_rows "$tmp/a.csv" "$tmp/m$k.csv" && pass "mpirun -n $k: same file" ||
      fail "mpirun -n $k: the file differs from the serial run's"
  done
else
  echo "skip: MPI (not in this build or no mpirun)"
fi

finish
