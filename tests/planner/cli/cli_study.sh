#!/usr/bin/env bash
# cli_study.sh: drives `lockplan study` end to end on a small study (two
# placements x three sampled targets x objectives none and range: 12 rows):
# help and usage, FILE:LINE:COL for a bad study (exit 2, nothing written),
# the CSV (one row per plan, in index order) and its summary (the medians
# recomputed here from the CSV) and chart, the same file with --jobs 1 and
# 2, a run killed with SIGKILL and resumed (the final file equals the
# uninterrupted run's), --resume on rows made with another max_solves,
# seed or robot refused (exit 2, saying what changed) while a comment
# changes nothing, a cut last line dropped and said so, rows of plans cut
# or emptied by the time limit run again, SIGINT and SIGTERM
# exiting 130 and 143 with the resume file kept, a full disk (a tmpfs of
# 4 and 8 kB, when mount is allowed) exiting 3 with the resume file kept and
# --resume then giving the same file, and with MPI (when the
# build has it) 1, 2 and 3 ranks giving the same file. Files are compared without their last column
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
# a file of another study is refused (bad input: exit 2)
printf 'index,x\n' >"$tmp/other.csv"
run study "$tmp/study.yaml" -o "$tmp/other.csv" --resume
expect 2 "resume of another file"
grep -q "other.csv:1:1: not a study results file" "$tmp/err" || fail "another file: no message"

# ---------------------------------------------------------------- fingerprints
# rows made with another search.max_solves, seed or robot are refused (exit 2,
# saying what changed), the file untouched; a comment changes nothing
sed 's/max_solves: 3000/max_solves: 2500/' "$tmp/study.yaml" >"$tmp/solves.yaml"
cp "$tmp/k.csv" "$tmp/k.keep"
run study "$tmp/solves.yaml" -o "$tmp/k.csv" --resume --no-chart
expect 2 "resume with another max_solves"
grep -q "k.csv:2:1: the rows were made with other settings: search.max_solves changed (3000 in the file, 2500 now)" "$tmp/err" ||
  fail "another max_solves: the message does not say what changed"
cmp -s "$tmp/k.csv" "$tmp/k.keep" || fail "another max_solves: the results file was changed"
sed 's/search: {seed: 5,/search: {seed: 6,/' "$tmp/study.yaml" >"$tmp/seed.yaml"
run study "$tmp/seed.yaml" -o "$tmp/k.csv" --resume --no-chart
expect 2 "resume with another seed"
grep -q "search.seed changed (5 in the file, 6 now)" "$tmp/err" || fail "another seed: no message"
sed 's/youngs_modulus: 60.0e9/youngs_modulus: 61.0e9/' "$SRC/configs/robots/paper-a.yaml" >"$tmp/robot2.yaml"
sed "s|robot: .*|robot: $tmp/robot2.yaml|" "$tmp/study.yaml" >"$tmp/robot2-study.yaml"
run study "$tmp/robot2-study.yaml" -o "$tmp/k.csv" --resume --no-chart
expect 2 "resume with another robot"
grep -q "the robot (its file's content) changed" "$tmp/err" || fail "another robot: no message"
{ echo "# a comment"; sed 's/^name: cli-study/name: renamed  # and a comment/' "$tmp/study.yaml"; } >"$tmp/comment.yaml"
run study "$tmp/comment.yaml" -o "$tmp/k.csv" --resume --no-chart
expect 0 "resume with only comments and the name changed"
grep -q "(12 resumed)" "$tmp/err" || fail "comment change: rows not kept"

# ---------------------------------------------------------------- a cut last line
# dropped, and said so on stderr; its plan runs again
head -n 4 "$tmp/a.csv" >"$tmp/j.csv.part"
printf '3,0,0 8 16,1,"sample-1-s",range,ok,1,0.' >>"$tmp/j.csv.part"
run study "$tmp/study.yaml" -o "$tmp/j.csv" --resume --limit 4 --no-chart
expect 0 "resume after a cut last line"
grep -q "j.csv.part:5: the last line is incomplete (.* bytes, no newline" "$tmp/err" ||
  fail "a cut last line: not said on stderr"
grep -q "(3 resumed)" "$tmp/err" || fail "a cut last line: want 3 rows resumed"
head -n 5 "$tmp/a.csv" >"$tmp/a5.csv"
same_rows "$tmp/a5.csv" "$tmp/j.csv" || fail "a cut last line: rows differ"

# ---------------------------------------------------------------- a plan cut by its time limit
# runs again on --resume (where a time limit falls depends on the machine's
# load); the resumed file then equals the uninterrupted run's
head -n 5 "$tmp/a.csv" | sed '4s/,,"","lockplan=/,time_limit,"stopped by time_limit","lockplan=/' >"$tmp/t.csv.part"
grep -q ',time_limit,"stopped by time_limit",' "$tmp/t.csv.part" || fail "a time-limited row: not made"
run study "$tmp/study.yaml" -o "$tmp/t.csv" --resume --limit 4 --no-chart
expect 0 "resume with a row stopped by the time limit"
grep -q "t.csv.part: 1 row of plans cut short by the time limit" "$tmp/err" ||
  fail "a time-limited row: not said on stderr"
grep -q "(3 resumed)" "$tmp/err" || fail "a time-limited row: want 3 rows resumed"
same_rows "$tmp/a5.csv" "$tmp/t.csv" || fail "a time-limited row: rows differ"

# a plan whose time ran out before any candidate was evaluated fails, and its
# row says the time limit stopped it (status enoplan, stopped_by time_limit),
# so --resume runs it again too (it used to be kept as a failure)
sed 's/time_limit_s: 600/time_limit_s: 1e-9/' "$tmp/study.yaml" >"$tmp/tl.yaml"
run study "$tmp/tl.yaml" -o "$tmp/tl.csv" --limit 2 --no-chart
expect 0 "a study whose time limit ends every plan at once"
[ "$(grep -c ',enoplan,.*,time_limit,"plan: the search stopped (time_limit)' "$tmp/tl.csv")" = 2 ] ||
  fail "failed by the time limit: the rows do not say time_limit"
grep -q "2 plans cut short by the time limit" "$tmp/err" || fail "failed by the time limit: not counted"
cp "$tmp/tl.csv" "$tmp/tl.csv.part"
run study "$tmp/tl.yaml" -o "$tmp/tl.csv" --resume --limit 2 --no-chart
expect 0 "resume with rows failed by the time limit"
grep -q "tl.csv.part: 2 rows of plans cut short by the time limit" "$tmp/err" ||
  fail "failed by the time limit: not run again on --resume"
grep -q "(0 resumed)" "$tmp/err" || fail "failed by the time limit: want 0 rows resumed"

# ---------------------------------------------------------------- signals
# SIGINT and SIGTERM: 128 + the signal as for every command; the rows so far
# stay in RESULTS.csv.part, the resume file
for sig in INT TERM; do
  rm -f "$tmp/s.csv" "$tmp/s.csv.part"
  "$LOCKPLAN" study "$tmp/study.yaml" -o "$tmp/s.csv" --jobs 1 --no-chart >/dev/null 2>"$tmp/err" &
  pid=$!
  for _ in $(seq 1 600); do
    [ -e "$tmp/s.csv.part" ] && [ "$(wc -l <"$tmp/s.csv.part")" -ge 2 ] && break
    sleep 0.05
  done
  kill -"$sig" "$pid"
  wait "$pid"
  rc=$?
  want=130
  [ "$sig" = TERM ] && want=143
  [ "$rc" -eq "$want" ] && pass "SIG$sig: exit $want" || fail "SIG$sig: exit $rc, want $want"
  [ -s "$tmp/s.csv.part" ] || fail "SIG$sig: the resume file is gone"
  grep -q "interrupted by SIG$sig; .* rows are in .*s.csv.part (--resume continues)" "$tmp/err" ||
    fail "SIG$sig: no message"
done

# ---------------------------------------------------------------- disk full
# a full disk: exit 3, RESULTS.csv.part kept on purpose (the resume file);
# with space again, --resume gives the uninterrupted run's file. A 4 kB
# tmpfs fills while rows are appended (a cut last row, dropped on resume);
# an 8 kB one holds every row but not the final file. Needs mount (root).
mkdir -p "$tmp/full"
if mount -t tmpfs -o size=4k tmpfs "$tmp/full" 2>/dev/null; then
  for size in 4k 8k; do
    rm -f "$tmp/full/"*
    mount -o remount,size=$size "$tmp/full" || fail "disk full: remount to $size"
    run study "$tmp/study.yaml" -o "$tmp/full/f.csv" --jobs 1 --no-chart
    expect 3 "disk full ($size)"
    [ -s "$tmp/full/f.csv.part" ] || fail "disk full ($size): the resume file is gone"
    [ -e "$tmp/full/f.csv" ] && fail "disk full ($size): a partial RESULTS.csv"
    ls "$tmp/full/"*.tmp >/dev/null 2>&1 && fail "disk full ($size): a temporary is left"
    grep -q "No space left on device; .* rows are in .*f.csv.part (--resume" "$tmp/err" ||
      fail "disk full ($size): the message does not name the resume file"
    mount -o remount,size=1m "$tmp/full"
    run study "$tmp/study.yaml" -o "$tmp/full/f.csv" --resume --no-chart
    expect 0 "disk full ($size), space again, --resume"
    same_rows "$tmp/a.csv" "$tmp/full/f.csv" || fail "disk full ($size): resumed file differs"
  done
  umount "$tmp/full"
else
  echo "skip: disk full (no tmpfs mount here)"
fi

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
