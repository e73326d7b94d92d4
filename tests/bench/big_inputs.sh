#!/bin/sh
# big_inputs.sh: time and peak memory of lockplan on the oversized inputs
# of issue 23 (items 2 and 3), written by gen_big_inputs.py.
#   tests/bench/big_inputs.sh [LOCKPLAN] [DIR]
# LOCKPLAN defaults to build/release/lockplan, DIR to /tmp/lockplan-big
# (generated when absent). One line per case: exit code, wall seconds,
# peak RSS in MB (GNU time -v), the first line of stderr. Each case is cut
# at 120 s (exit 124).
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:-$here/../../build/release/lockplan}
dir=${2:-/tmp/lockplan-big}
[ -f "$dir/steps.yaml" ] || python3 "$here/gen_big_inputs.py" --dir "$dir" >/dev/null
out=$(mktemp -d)
run() {
  name=$1
  shift
  /usr/bin/time -v -o "$out/time" timeout 120 "$@" >"$out/stdout" 2>"$out/stderr"
  rc=$?
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$out/time" |
    awk -F: '{ if (NF == 3) print $1 * 3600 + $2 * 60 + $3; else print $1 * 60 + $2 }')
  rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$out/time")
  msg=$(grep -v '^Command exited' "$out/stderr" | head -n 1 | cut -c 1-150)
  printf '%-28s rc=%-3s %7.2f s %8.1f MB  %s\n' "$name" "$rc" "$wall" "$(echo "$rss / 1024" | bc -l)" "$msg"
}
run "solve 1e6 steps" "$bin" solve "$dir/steps.yaml" -o /dev/null
run "solve 1e6 loads" "$bin" solve "$dir/loads.yaml" -o /dev/null
run "solve 1e6 waypoints" "$bin" solve "$dir/waypoints.yaml" -o /dev/null
run "solve 1e6 obstacles" "$bin" solve "$dir/obstacles.yaml" -o /dev/null
run "path 1e6 obstacles, -t 5" "$bin" path "$dir/obstacles.yaml" --time-limit 5 -o /dev/null
run "calibrate 6000 readings" "$bin" calibrate "$dir/readings.yaml" -o "$out/robot.yaml" --report /dev/null
run "study every:3 n=512 -l 1" "$bin" study "$dir/study-every.yaml" --limit 1 -o "$out/r.csv" --no-chart
run "study [0,1,2] n=512 -l 1" "$bin" study "$dir/study-one512.yaml" --limit 1 -o "$out/r1.csv" --no-chart
run "study count 1e6 -l 1" "$bin" study "$dir/study-sample.yaml" --limit 1 -o "$out/r2.csv" --no-chart
# raised list limits: the tree budget, and a time limit that covers reading
run "solve 1e6 steps, limit 2e6" "$bin" solve "$dir/steps.yaml" --max-steps 2000000 --max-input-mb 64 -o /dev/null
run "path 1e6 obst., -t 5, 2e6" "$bin" path "$dir/obstacles.yaml" --max-obstacles 2000000 --time-limit 5 -o /dev/null
run "study every:3 n=512" "$bin" study "$dir/study-every.yaml" -o "$out/r3.csv" --no-chart
rm -rf "$out"
