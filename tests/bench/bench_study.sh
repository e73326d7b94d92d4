#!/bin/sh
# bench_study.sh: planning throughput of a study, the measure of issue 24:
# plans per CPU-second and model solves per plan.
#   tests/bench/bench_study.sh [STUDY.yaml] [LIMIT] [LOCKPLAN]
# STUDY defaults to configs/studies/placement-3-small.yaml, LIMIT to all of
# its plans (--limit N runs the first N of the work list), LOCKPLAN to
# build/release/lockplan. The study runs on one thread (--jobs 1), so its
# CPU time (user + system, GNU time) is what a core spends per plan whatever
# else the machine runs; the solve counts are exact and repeat run to run.
# Prints the plans, CPU seconds, plans per CPU-second, solves per plan
# (median, mean, max) for each objective, and what the full study file
# would cost at that rate on 2 cores.
here=$(cd "$(dirname "$0")" && pwd)
study=${1:-$here/../../configs/studies/placement-3-small.yaml}
limit=${2:-}
bin=${3:-$here/../../build/release/lockplan}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
set -- study "$study" -o "$out/rows.csv" --jobs 1 --no-chart --summary "$out/summary.yaml"
[ -n "$limit" ] && set -- "$@" --limit "$limit"
/usr/bin/time -f '%U %S' -o "$out/time" "$bin" "$@" 2>"$out/stderr" || {
  cat "$out/stderr"
  exit 1
}
python3 - "$out/rows.csv" "$out/time" "$study" <<'EOF'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
user, system = map(float, open(sys.argv[2]).read().split()[-2:])
cpu = user + system
n = len(rows)
reached = sum(r["reached"] == "1" for r in rows)
print(f"{sys.argv[3]}: {n} plans, {reached} reached, {cpu:.1f} CPU s: "
      f"{n / cpu:.2f} plans per CPU-second ({cpu / n * 1000:.0f} ms per plan)")
for obj in sorted({r["objective"] for r in rows}):
    s = [int(r["solves"]) for r in rows if r["objective"] == obj]
    print(f"  {obj}: {len(s)} plans, solves per plan median {statistics.median(s):.0f}, "
          f"mean {statistics.mean(s):.0f}, max {max(s)}")
print(f"  at this rate 136,000 plans (placement-3.yaml) take {136000 * cpu / n / 3600:.1f} "
      f"core-hours, {136000 * cpu / n / 7200:.1f} h on 2 cores")
EOF
