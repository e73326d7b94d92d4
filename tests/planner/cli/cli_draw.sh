#!/usr/bin/env bash
# cli_draw.sh: drives `lockplan draw` (and plan/path --draw) end to end and
# looks at the pictures, not only at exit codes:
#  - SVG (parsed): n+1 disk ellipses per drawn step; every disk's major
#    semi-axis is the disk radius times the page scale (a circle's
#    orthographic image); the tip marker and the backbone curve's end sit at
#    the model's tip (from `lockplan solve`) through the documented
#    projection (front and iso); locked portions span the step's locked
#    disks in their colour; the scale bar is as long as it says; obstacles,
#    workspace and trails of a path; the plan caption with CMI units; two
#    panels for plan --draw; the same input gives the same bytes.
#  - PNG (decoded here with zlib): the page size, and ink of the backbone's
#    colour where the tip projects.
#  - HTML in headless Chromium: the page reports the tip it drew for a step,
#    which must equal the model's; its screenshot is not blank and shows the
#    backbone's colour at the tip's pixel; no external resource.
#  - measurements files: a diamond per measured point at its projection, an
#    error line to the model's disk with its distance, the caption's RMS and
#    max; PNG colour at the markers; with the robot `lockplan calibrate -o`
#    wrote (--robot) the error of noise-free readings vanishes; a bad file is
#    exit 2 located, a reading without equilibrium is named, not drawn (exit 1).
#  - HTML: a reading's measured points, the tips at a path's waypoints
#    (#step=K&point=P, against lockplan solve's) and the plan caption.
#  - exit codes and atomic output (2 bad input, 3 not written, no stray files).
# Usage: bash cli_draw.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_draw.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_draw.sh LOCKPLAN_BINARY SOURCE_DIR}
CASE3="$SRC/configs/sequences/case3.yaml"
DEMO="$SRC/configs/sequences/obstacle-demo.yaml"
GOAL="$SRC/configs/goals/s-shape-stiff.yaml"

. "$(dirname "$0")/lib_cli.sh"

if ! "$LOCKPLAN" help draw >/dev/null 2>&1; then
  echo "FAIL: lockplan draw is not in this build"
  exit 1
fi

# ---------------------------------------------------------------- help, usage
for args in "help draw" "draw --help" "draw -h"; do
  # shellcheck disable=SC2086
  run $args
  expect 0 "lockplan $args"
  grep -q -- "--view" "$tmp/out" || fail "lockplan $args: help does not mention --view"
done
run --help
grep -q "draw" "$tmp/out" || fail "top-level help does not list draw"

for args in "draw" "draw $CASE3" "draw $CASE3 -o $tmp/x.jpg" "draw $CASE3 -o $tmp/x.png --step 0" \
  "draw $CASE3 -o $tmp/x.png --step 4" "draw $CASE3 -o $tmp/x.png --view bogus" \
  "draw $CASE3 -o $tmp/x.png --size 10x10" "draw $CASE3 -o $tmp/x.png --bogus" \
  "draw $tmp/none.yaml -o $tmp/x.png" "plan $GOAL --draw $tmp/x.gif"; do
  # shellcheck disable=SC2086
  run $args
  expect 2 "lockplan $args"
  [ -e "$tmp/x.png" ] && fail "lockplan $args: wrote a picture"
done
printf 'robot: %s\nsteps:\n  - lock: [0]\n    tension: [1.0, 0]\n' "$(cd "$SRC" && pwd)/configs/robots/paper-b.yaml" >"$tmp/bad.yaml"
run draw "$tmp/bad.yaml" -o "$tmp/x.png"
expect 2 "draw: a step with two tensions for three tendons"
grep -q "bad.yaml:[0-9]*:[0-9]*:" "$tmp/err" || fail "draw: bad input without FILE:LINE:COL"

# ---------------------------------------------------------------- the model's tips
run solve "$CASE3" --format json -o "$tmp/case3.json"
expect 0 "solve case3"

# ---------------------------------------------------------------- SVG, case 3
run draw "$CASE3" -o "$tmp/front.svg" --view front --step all
expect 0 "draw case3 front view, all steps"
[ -s "$tmp/out" ] && fail "draw -o: wrote to stdout"
run draw "$CASE3" -o "$tmp/iso.svg" --view iso --step 3
expect 0 "draw case3 iso view, step 3"
run draw "$CASE3" -o "$tmp/iso2.svg" --view iso --step 3
cmp -s "$tmp/iso.svg" "$tmp/iso2.svg" && pass "same input, byte-identical SVG" || fail "SVG differs between two runs"
no_stray "$tmp/iso.svg"

cat >"$tmp/svgcheck.py" <<'EOF'
"""Checks of a lockplan SVG against the model's equilibria (solve JSON)."""
import json, math, sys
import xml.etree.ElementTree as ET

NS = "{http://www.w3.org/2000/svg}"
ROBOT_N = 16
DISK_RADIUS = 6.0e-3  # paper-b.yaml
LOCKED, FREE = "#d62728", "#1f4e9c"  # tdcr_draw.h


def view(name):
    """The documented view matrices (tdcr_draw.h): rows right, up."""
    if name == "front":
        return (1, 0, 0), (0, 0, 1)
    if name == "side":
        return (0, 1, 0), (0, 0, 1)
    if name == "top":
        return (1, 0, 0), (0, 1, 0)
    r2, r6 = math.sqrt(2), math.sqrt(6)
    return (1 / r2, 1 / r2, 0), (-1 / r6, 1 / r6, 2 / r6)


def project(panel, p):
    right, up = view(panel.get("data-view"))
    s, ox, oy = (float(panel.get(k)) for k in ("data-scale", "data-ox", "data-oy"))
    dot = lambda a, b: sum(x * y for x, y in zip(a, b))
    return ox + s * dot(right, p), oy - s * dot(up, p)


def main(svg, solve, steps):
    fails = []
    check = lambda ok, what: ok or fails.append(what)
    root = ET.parse(svg).getroot()
    tips = [s["disks"][-1]["position"] for s in json.load(open(solve))["steps"]]
    locks = [s["locks"] for s in json.load(open(solve))["steps"]]
    panel = root.find(NS + "g")
    s = float(panel.get("data-scale"))
    for k in steps:
        disks = [e for e in panel.iter(NS + "ellipse") if e.get("class") == "disk" and e.get("data-step") == str(k)]
        check(len(disks) == ROBOT_N + 1, f"step {k}: {len(disks)} disk ellipses, want {ROBOT_N + 1}")
        worst = max(abs(float(e.get("rx")) - DISK_RADIUS * s) for e in disks)
        check(worst < 2e-3, f"step {k}: a disk's major semi-axis is off the radius by {worst:.4f} px")
        tip = [e for e in panel.iter(NS + "circle") if e.get("class") == "tip" and e.get("data-step") == str(k)]
        check(len(tip) == 1, f"step {k}: {len(tip)} tip markers")
        want = project(panel, tips[k - 1])
        got = (float(tip[0].get("cx")), float(tip[0].get("cy")))
        # 0.001 px printing, model tips agree to ~1e-9 m (~1e-6 px)
        check(math.hypot(got[0] - want[0], got[1] - want[1]) < 2e-3, f"step {k}: tip at {got}, model's {want}")
        runs = [e for e in panel.iter(NS + "polyline") if (e.get("class") or "").startswith("backbone ") and e.get("data-step") == str(k)]
        end = runs[-1].get("points").split()[-1].split(",")
        check(math.hypot(float(end[0]) - want[0], float(end[1]) - want[1]) < 2e-3, f"step {k}: curve ends off the tip")
        # locked runs: exactly the disks between the first and last engaged lock
        lk = locks[k - 1]
        spans = [(int(e.get("data-from")), int(e.get("data-to"))) for e in runs if "locked" in e.get("class")]
        want_spans = [(lk[0], lk[-1])] if len(lk) > 1 else []
        check(spans == want_spans, f"step {k}: locked runs {spans}, want {want_spans}")
        for e in runs:
            colour = LOCKED if "locked" in e.get("class") else FREE
            if k == max(steps):  # the latest step is drawn in full colour
                check(e.get("stroke") == colour, f"step {k}: run {e.get('class')} stroke {e.get('stroke')}")
            # a smooth curve: more samples than disks
            n_pts = len(e.get("points").split())
            span = int(e.get("data-to")) - int(e.get("data-from"))
            check(n_pts > 2 * span, f"step {k}: run with {n_pts} points over {span} subsegments")
    bar = [e for e in panel.iter(NS + "polyline") if e.get("class") == "scalebar"][0]
    (x0, _), (x1, _) = ([float(v) for v in p.split(",")] for p in bar.get("points").split())
    label = [e.text for e in panel.iter(NS + "text") if e.get("class") == "scalebar-label"][0]
    mm = float(label.split()[0])
    check(abs((x1 - x0) - 1e-3 * mm * s) < 2e-3, f"scale bar {x1 - x0:.3f} px for {label}")
    for f in fails:
        print("FAIL:", f)
    return 1 if fails else 0


sys.exit(main(sys.argv[1], sys.argv[2], [int(k) for k in sys.argv[3:]]))
EOF
"$PY" "$tmp/svgcheck.py" "$tmp/front.svg" "$tmp/case3.json" 1 2 3 && pass "front SVG: disks, tips, locked runs, scale bar" ||
  fail "front SVG does not match the model"
"$PY" "$tmp/svgcheck.py" "$tmp/iso.svg" "$tmp/case3.json" 3 && pass "iso SVG of step 3" ||
  fail "iso SVG does not match the model"
n=$(grep -c 'class="disk" data-step="1"' "$tmp/iso.svg")
[ "$n" -eq 0 ] && pass "--step 3 draws no other step" || fail "--step 3 drew $n disks of step 1"
run draw "$CASE3" -o "$tmp/grid.svg" --view grid
expect 0 "draw --view grid"
n=$(grep -c '<g class="panel"' "$tmp/grid.svg")
[ "$n" -eq 4 ] && pass "grid: four panels" || fail "grid: $n panels"

# ---------------------------------------------------------------- loads
TIPLOAD="$SRC/configs/sequences/case1-tipload.yaml"
run draw "$TIPLOAD" -o "$tmp/tipload.svg" --view front
expect 0 "draw case1-tipload"
run solve "$TIPLOAD" --format json -o "$tmp/tipload.json"
"$PY" - "$tmp/tipload.svg" "$tmp/tipload.json" <<'EOF' && pass "the tip load is an arrow from the tip along the force" || fail "load arrow"
import json, math, sys
import xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
panel = root.find("{http://www.w3.org/2000/svg}g")
s, ox, oy = (float(panel.get(k)) for k in ("data-scale", "data-ox", "data-oy"))
steps = json.load(open(sys.argv[2]))["steps"]
arrows = [e for e in root.iter() if e.get("class") == "load"]
assert [(a.get("data-step"), a.get("data-disk")) for a in arrows] == [("3", "16")], arrows
(x0, y0), (x1, y1) = ([float(v) for v in p.split(",")] for p in arrows[0].get("points").split())
tip = steps[2]["disks"][-1]["position"]
assert math.hypot(x0 - (ox + s * tip[0]), y0 - (oy - s * tip[2])) < 2e-3, "the arrow does not start at the tip"
# the only load is the largest: its arrow is 0.2 x the robot's length (legend), straight down (-z)
assert abs(x1 - x0) < 2e-3 and abs((y1 - y0) - 0.2 * 0.240 * s) < 2e-3, (x1 - x0, y1 - y0, 0.048 * s)
legend = [e.text for e in root.iter() if e.get("class") == "legend" and "force" in (e.text or "")]
assert legend and "0.0294 N" in legend[0], legend
EOF

# ---------------------------------------------------------------- PNG
run draw "$CASE3" -o "$tmp/case3.png" --view front --size 640x480
expect 0 "draw case3 PNG"
run draw "$CASE3" -o "$tmp/case3-640.svg" --view front --size 640x480
cat >"$tmp/png.py" <<'EOF'
"""A small PNG decoder (8-bit RGB/RGBA, non-interlaced): enough for cairo's and Chromium's."""
import struct, zlib


def decode(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, w = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, lace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in (2, 6) and lace == 0, (depth, ctype, lace)
            bpp = 4 if ctype == 6 else 3
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, rows, prev = zlib.decompress(idat), w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, bpp, rows


def pixel(img, x, y):
    w, h, bpp, rows = img
    return tuple(rows[y][x * bpp:x * bpp + 3])


def blue_near(img, x, y, r):
    """A pixel of the backbone's blue within r px (cairo's ARGB is stored as BGRA in PNG? no: RGB)."""
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            px = pixel(img, int(round(x)) + dx, int(round(y)) + dy)
            if px[2] > px[0] + 60 and px[2] > 100:
                return True
    return False


def ink(img):
    w, h, bpp, rows = img
    return sum(1 for y in range(h) for x in range(w) if min(pixel(img, x, y)) < 200) / (w * h)
EOF
"$PY" - "$tmp/case3.png" "$tmp/case3-640.svg" "$tmp/case3.json" "$tmp" <<'EOF' && pass "PNG: size, and the backbone's blue at the model's tip" || fail "PNG check"
import json, math, sys
sys.path.insert(0, sys.argv[4])
import png
import xml.etree.ElementTree as ET
img = png.decode(sys.argv[1])
assert img[0] == 640 and img[1] == 480, img[:2]
panel = ET.parse(sys.argv[2]).getroot().find("{http://www.w3.org/2000/svg}g")
s, ox, oy = (float(panel.get(k)) for k in ("data-scale", "data-ox", "data-oy"))
tip = json.load(open(sys.argv[3]))["steps"][-1]["disks"][-1]["position"]
x, y = ox + s * tip[0], oy - s * tip[2]  # front view: right = x, up = z
assert png.blue_near(img, x, y, 2), ("no ink at the tip", x, y, png.pixel(img, int(x), int(y)))
assert png.pixel(img, 320, 470) == (255, 255, 255), "the bottom of the page is not white"
f = png.ink(img)
assert 0.005 < f < 0.5, f
EOF

# ---------------------------------------------------------------- paths and obstacles
run path "$DEMO" -o "$tmp/demo-paths.yaml" --quiet --draw "$tmp/demo-paths.svg"
expect 0 "path obstacle-demo --draw"
run draw "$tmp/demo-paths.yaml" -o "$tmp/demo.svg"
expect 0 "draw the sequence with its paths"
cmp -s "$tmp/demo.svg" "$tmp/demo-paths.svg" && pass "path --draw and draw give the same picture" ||
  fail "path --draw and draw of its output differ"
run solve "$tmp/demo-paths.yaml" --format json -o "$tmp/demo.json"
expect 0 "solve the paths"
"$PY" - "$tmp/demo.svg" "$tmp/demo.json" <<'EOF' && pass "obstacles, workspace, a trail into every step ending at its tip" || fail "path picture"
import json, math, sys
import xml.etree.ElementTree as ET
NS = "{http://www.w3.org/2000/svg}"
root = ET.parse(sys.argv[1]).getroot()
els = list(root.iter())
obst = {e.get("data-index") for e in els if e.get("class") == "obstacle"}
assert obst == {"0", "1", "2"}, obst  # sphere, box, cylinder
ws = [e for e in els if e.get("class") == "workspace"]
assert len(ws) == 12, len(ws)
trails = [e for e in els if e.get("class") == "trail"]
assert sorted(e.get("data-step") for e in trails) == ["1", "2", "3"], [e.get("data-step") for e in trails]
panel = root.find(NS + "g")
s, ox, oy = (float(panel.get(k)) for k in ("data-scale", "data-ox", "data-oy"))
r2, r6 = math.sqrt(2), math.sqrt(6)
steps = json.load(open(sys.argv[2]))["steps"]
for t in trails:
    p = steps[int(t.get("data-step")) - 1]["disks"][-1]["position"]
    want = (ox + s * (p[0] + p[1]) / r2, oy - s * (-p[0] + p[1] + 2 * p[2]) / r6)
    end = [float(v) for v in t.get("points").split()[-1].split(",")]
    assert math.hypot(end[0] - want[0], end[1] - want[1]) < 0.01, (t.get("data-step"), end, want)
    assert len(t.get("points").split()) > 10, "a trail of few points"
faded = [e for e in els if e.get("class") == "disk-faded"]
assert len(faded) > 0 and len(faded) % 17 == 0, len(faded)
EOF

# ---------------------------------------------------------------- plans
run plan "$GOAL" -o "$tmp/plan.yaml" --draw "$tmp/plan.svg"
expect 0 "plan --draw"
n=$(grep -c '<g class="panel"' "$tmp/plan.svg")
[ "$n" -eq 2 ] && pass "plan --draw: the plan beside its counterpart" || fail "plan --draw: $n panels"
run draw "$tmp/plan.yaml" -o "$tmp/plan1.svg"
expect 0 "draw a plan file"
grep 'class="caption"' "$tmp/plan1.svg" | grep -q "CMI3 .* m^3/N^3" || fail "plan caption: no CMI3 with units"
grep 'class="caption"' "$tmp/plan1.svg" | grep -q "goal reached" || fail "plan caption: not reached?"
grep 'class="caption"' "$tmp/plan1.svg" | grep -q "worst disk error .* mm" || fail "plan caption: no error"

# ---------------------------------------------------------------- a step without equilibrium
# a step the solver cannot solve (lib_cli.sh)
noconv_fixture "$tmp"
run solve "$tmp/noconv.yaml" --format json
if [ "$rc" -ne 1 ]; then
  fail "the fixture's step 2 converged (exit $rc): pick a tension without equilibrium"
else
  run draw "$tmp/noconv.yaml" -o "$tmp/noconv.svg"
  expect 1 "draw: step 2 does not converge"
  n1=$(grep -c 'class="disk" data-step="1"' "$tmp/noconv.svg")
  n2=$(grep -c 'data-step="2"' "$tmp/noconv.svg")
  [ "$n1" -eq 17 ] && [ "$n2" -eq 0 ] && pass "the converged step is drawn, the failed one is not" ||
    fail "step 1: $n1 disks, step 2: $n2 items"
  grep 'class="note"' "$tmp/noconv.svg" | grep -q "step 2 did not converge" ||
    fail "the legend does not say step 2 did not converge"
  grep -q "step 2" "$tmp/err" || fail "draw: stderr does not name step 2"
  run draw "$tmp/noconv.yaml" -o "$tmp/noconv2.svg" --step 2
  expect 1 "draw --step 2 of a step without equilibrium"
  [ -e "$tmp/noconv2.svg" ] && fail "draw --step 2 wrote a picture of a step without equilibrium"
fi

# ---------------------------------------------------------------- measurements files
# Readings made here: three sequences solved (lockplan solve) on "truth", paper-a
# with E = 52 GPa instead of 60; their disks 4, 8, 12, 16 are the measured points
# of a file that names paper-a itself, so the picture shows the model's error, and
# `lockplan calibrate -o` finds E again (its robot drawn with --robot: no error).
PA="$(cd "$SRC" && pwd)/configs/robots/paper-a.yaml"
sed 's/youngs_modulus: 60.0e9 /youngs_modulus: 52.0e9 /' "$PA" >"$tmp/truth.yaml"
grep -q "youngs_modulus: 52.0e9" "$tmp/truth.yaml" || fail "truth.yaml: E not replaced"
cat >"$tmp/measgen.py" <<'EOF'
"""Writes meas.yaml (readings measured on truth.yaml) and model.json (the model's
disk centres of each reading on paper-a, as lockplan solve reports them)."""
import json, subprocess, sys
lockplan, tmp, pa = sys.argv[1:4]
readings = [
    ["{lock: [0], tension: [1.5, 0, 0]}"],
    ["{lock: [0], tension: [0, 2.0, 0]}", "{lock: [0, 8], tension: [0, 0, 1.8]}"],
    ["{lock: [0], tension: [1.0, 0, 0]}",
     "{lock: [0, 8], tension: [1.0, 0.5, 0], loads: [{disk: 16, force: [0, 0, -0.03], moment: [0, 0.002, 0]}]}"],
]


def solve(steps, robot):
    open(f"{tmp}/r.yaml", "w").write(f"robot: {robot}\ngravity: [0, 0, -9.81]\nsteps:\n" + "".join(f"  - {s}\n" for s in steps))
    out = subprocess.run([lockplan, "solve", f"{tmp}/r.yaml", "--format", "json"], capture_output=True, check=True)
    return {d["index"]: d["position"] for d in json.loads(out.stdout)["steps"][-1]["disks"]}


lines = [f"name: made-here\nrobot: {pa}\ngravity: [0, 0, -9.81]\nreadings:\n"]
model = []
for i, steps in enumerate(readings):
    true = solve(steps, f"{tmp}/truth.yaml")
    model.append({str(k): v for k, v in solve(steps, pa).items()})
    lines.append(f"  - label: r{i + 1}\n    steps:\n" + "".join(f"      - {s}\n" for s in steps) + "    measured:\n")
    lines += [f"      - {{disk: {k}, position: [{', '.join('%.12g' % x for x in true[k])}]}}\n" for k in (4, 8, 12, 16)]
lines.append("calibration: {parameters: [youngs_modulus], train: all}\n")
open(f"{tmp}/meas.yaml", "w").write("".join(lines))
json.dump(model, open(f"{tmp}/model.json", "w"))
EOF
"$PY" "$tmp/measgen.py" "$LOCKPLAN" "$tmp" "$PA" || fail "could not make the measurements file"
run draw "$tmp/meas.yaml" -o "$tmp/meas.svg" --view front
expect 0 "draw a measurements file"
run draw "$tmp/meas.yaml" -o "$tmp/meas2.svg" --view front
cmp -s "$tmp/meas.svg" "$tmp/meas2.svg" && pass "measurements: byte-identical SVG" || fail "measurements SVG differs between runs"
run draw "$tmp/meas.yaml" -o "$tmp/meas-iso.svg" --view iso --step 3
expect 0 "draw reading 3, iso"
cat >"$tmp/meascheck.py" <<'EOF'
"""A measurements picture against the file and the model: one diamond per measured
point at its projection (paper-a has no base rotation: the file's point is in the
base frame), one error line from it to the model's disk, its data-error-mm the
distance, the caption's RMS and max those of these distances; --step K: reading K."""
import json, math, sys
import xml.etree.ElementTree as ET
import yaml

NS = "{http://www.w3.org/2000/svg}"
svg, meas, model, step = sys.argv[1], yaml.safe_load(open(sys.argv[2])), json.load(open(sys.argv[3])), int(sys.argv[4])
root = ET.parse(svg).getroot()
panel = root.find(NS + "g")
s, ox, oy = (float(panel.get(k)) for k in ("data-scale", "data-ox", "data-oy"))
r2, r6 = math.sqrt(2), math.sqrt(6)


def px(p):
    if panel.get("data-view") == "front":
        return ox + s * p[0], oy - s * p[2]
    return ox + s * (p[0] + p[1]) / r2, oy - s * (-p[0] + p[1] + 2 * p[2]) / r6


els = list(root.iter())
marks = {(e.get("data-step"), e.get("data-disk")): e for e in els if e.get("class") == "measured"}
lines = {(e.get("data-step"), e.get("data-disk")): e for e in els if e.get("class") == "meas-error"}
want = [(i + 1, p) for i, rd in enumerate(meas["readings"]) for p in rd["measured"] if step in (0, i + 1)]
assert len(marks) == len(want) == len(lines), (len(marks), len(want), len(lines))
errs = []
for k, p in want:
    key = (str(k), str(p["disk"]))
    pts = [[float(v) for v in q.split(",")] for q in marks[key].get("points").split()]
    cx, cy = sum(q[0] for q in pts) / 4, sum(q[1] for q in pts) / 4
    mx, my = px(p["position"])
    assert math.hypot(cx - mx, cy - my) < 2e-3, ("marker off its point", key, (cx, cy), (mx, my))
    (a, b), (c, d) = ([float(v) for v in q.split(",")] for q in lines[key].get("points").split())
    m = model[k - 1][str(p["disk"])]
    dx, dy = px(m)
    assert math.hypot(a - mx, b - my) < 2e-3 and math.hypot(c - dx, d - dy) < 2e-3, ("error line", key)
    e = math.dist(p["position"], m)
    # data-error-mm has 6 decimals; the file's points 12 digits (1e-13 m)
    assert abs(float(lines[key].get("data-error-mm")) - 1e3 * e) < 1e-6, (key, lines[key].get("data-error-mm"), 1e3 * e)
    errs.append(e)
caption = " ".join(e.text for e in els if e.get("class") == "caption")
rms = math.sqrt(sum(e * e for e in errs) / len(errs))
assert f"error RMS {1e3 * rms:.3f} mm, max {1e3 * max(errs):.3f} mm" in caption, caption
assert 1e3 * max(errs) > 0.5, "the 60 GPa model should be off the 52 GPa data"
legend = " ".join(e.text for e in els if e.get("class") == "legend-error")
assert "errors (mm): d4 " in legend, legend
print("RMS %.3f mm over %d points" % (1e3 * rms, len(errs)))
EOF
"$PY" "$tmp/meascheck.py" "$tmp/meas.svg" "$tmp/meas.yaml" "$tmp/model.json" 0 &&
  pass "measurements SVG: a diamond per point at its projection, error lines to the model's disks, errors, caption" ||
  fail "measurements SVG does not match the file and the model"
"$PY" "$tmp/meascheck.py" "$tmp/meas-iso.svg" "$tmp/meas.yaml" "$tmp/model.json" 3 &&
  pass "measurements SVG, iso, reading 3 alone" || fail "measurements SVG of reading 3"
grep -q 'class="moment" data-step="3" data-disk="16"' "$tmp/meas-iso.svg" || fail "reading 3's tip moment is not drawn"
run draw "$tmp/meas.yaml" -o "$tmp/meas.png" --view front --step 2 --size 640x480
expect 0 "draw a measurements file as PNG"
run draw "$tmp/meas.yaml" -o "$tmp/meas-640.svg" --view front --step 2 --size 640x480
"$PY" - "$tmp/meas.png" "$tmp/meas-640.svg" "$tmp" <<'EOF' && pass "measurements PNG: the measured colour at every marker" || fail "measurements PNG"
import sys
sys.path.insert(0, sys.argv[3])
import png
import xml.etree.ElementTree as ET
img = png.decode(sys.argv[1])
marks = [e for e in ET.parse(sys.argv[2]).getroot().iter() if e.get("class") == "measured"]
assert len(marks) == 4, len(marks)
for e in marks:  # TDCR_DRAW_MEASURED_RGB 0xc51b7d
    pts = [[float(v) for v in q.split(",")] for q in e.get("points").split()]
    x, y = round(sum(q[0] for q in pts) / 4), round(sum(q[1] for q in pts) / 4)
    r, g, b = png.pixel(img, x, y)
    assert r > 150 and g < 80 and 80 < b < 170, ("not the measured colour", (x, y), (r, g, b))
EOF
run calibrate "$tmp/meas.yaml" -o "$tmp/cal.yaml" --report "$tmp/cal-report.yaml"
expect 0 "calibrate the made-here readings"
run draw "$tmp/meas.yaml" --robot "$tmp/cal.yaml" -o "$tmp/cal.svg" --view front
expect 0 "draw with the calibrated robot (--robot)"
# noise-free readings of E = 52 GPa: the fit ends within xtol 1e-7 of E/E0,
# which moves a disk by about 1e-7 of its deflection (< 0.1 m): < 1e-5 mm
"$PY" - "$tmp/cal.svg" <<'EOF' && pass "with the calibrated robot the error vanishes" || fail "calibrated robot: error left"
import re, sys
import xml.etree.ElementTree as ET
cap = " ".join(e.text for e in ET.parse(sys.argv[1]).getroot().iter() if e.get("class") == "caption")
m = re.search(r"error RMS ([0-9.]+) mm, max ([0-9.]+) mm", cap)
assert m and float(m.group(2)) < 0.001, cap
EOF
# bad input: exit 2, located, nothing written
sed 's/{disk: 16, position/{disk: 99, position/' "$tmp/meas.yaml" >"$tmp/badmeas.yaml"
run draw "$tmp/badmeas.yaml" -o "$tmp/x.svg"
expect 2 "draw a measurements file with disk 99"
grep -Eq "badmeas.yaml:[0-9]+:[0-9]+:" "$tmp/err" && pass "bad measurements file: FILE:LINE:COL" ||
  fail "bad measurements file: message not located"
for args in "--step 4" "--robot $tmp/none.yaml" "--robot $SRC/configs/robots/paper-b.yaml"; do
  # shellcheck disable=SC2086
  run draw "$tmp/meas.yaml" -o "$tmp/x.svg" $args
  expect 2 "draw measurements $args"
done
grep -q "reading 2 (line [0-9]*), step 2" "$tmp/err" || fail "paper-b without lock 8: the reading and step are not named"
[ -e "$tmp/x.svg" ] && fail "a bad measurements draw wrote a picture"
# a reading without equilibrium: named, not drawn; the others are (exit 1)
noconv_fixture "$tmp"
cat >"$tmp/noconv-meas.yaml" <<'EOF'
robot: noconv-robot.yaml
readings:
  - steps: [{lock: [7], tension: [7.2692, 0.0, 7.4041]}]
    measured: [{disk: 16, position: [0.1, 0.0, 0.2]}]
  - steps:
      - {lock: [7], tension: [7.2692, 0.0, 7.4041]}
      - {lock: [7, 11, 12], tension: [6.7964, 0.0, 6.7517], loads: [{disk: 16, force: [0.0074, -0.0295, 0.0250]}]}
    measured: [{disk: 16, position: [0.1, 0.0, 0.2]}]
EOF
run draw "$tmp/noconv-meas.yaml" -o "$tmp/noconv-meas.svg"
expect 1 "draw measurements with a reading without equilibrium"
n1=$(grep -c 'class="measured" data-step="1"' "$tmp/noconv-meas.svg")
n2=$(grep -c 'data-step="2"' "$tmp/noconv-meas.svg")
[ "$n1" -eq 1 ] && [ "$n2" -eq 0 ] && pass "the converged reading is drawn, the other is not" ||
  fail "reading 1: $n1 markers, reading 2: $n2 items"
grep 'class="note"' "$tmp/noconv-meas.svg" | grep -q "reading 2 .*did not converge" || fail "the legend does not name reading 2"
grep -q "reading 2" "$tmp/err" || fail "stderr does not name reading 2"
run draw "$tmp/noconv-meas.yaml" -o "$tmp/noconv-meas2.svg" --step 2
expect 1 "draw --step 2: the reading without equilibrium"
[ -e "$tmp/noconv-meas2.svg" ] && fail "draw --step 2 wrote a picture of a reading without equilibrium"

# ---------------------------------------------------------------- atomic output
run draw "$CASE3" -o "$tmp/nodir/x.png"
expect 3 "draw into a missing directory"
[ -e "$tmp/nodir" ] && fail "draw created the missing directory"
echo keep >"$tmp/keep.svg"
chmod a-w "$tmp"
run draw "$CASE3" -o "$tmp/keep.svg"
chmod u+w "$tmp"
if [ "$(id -u)" -ne 0 ]; then
  expect 3 "draw into a read-only directory"
  grep -q keep "$tmp/keep.svg" || fail "a failed draw touched the existing file"
fi
no_stray "$tmp/keep.svg"

# ---------------------------------------------------------------- HTML in Chromium
run draw "$CASE3" -o "$tmp/case3.html"
expect 0 "draw case3 HTML"
run draw "$CASE3" -o "$tmp/case3b.html"
cmp -s "$tmp/case3.html" "$tmp/case3b.html" && pass "same input, identical HTML" || fail "HTML differs between runs"
grep -Eiq '<script[^>]+src|<link|url\(|@import|https?://[^"]*\.(js|css|woff)' "$tmp/case3.html" &&
  fail "the HTML refers to an external resource"
CHROME=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$CHROME" ]; then
  fail "no chromium (make deps installs Debian's chromium)"
else
  chrome() { timeout 120 "$CHROME" --headless --no-sandbox --disable-gpu --hide-scrollbars \
    --window-size=1000,750 "$@" 2>/dev/null; }
  for k in 2 3; do
    chrome --dump-dom "file://$tmp/case3.html#step=$k&size=640x600" >"$tmp/dom$k.html"
    "$PY" - "$tmp/dom$k.html" "$tmp/case3.json" "$k" <<'EOF' && pass "HTML: the tip drawn for step $k is the model's" || fail "HTML tip of step $k"
import html, json, math, re, sys
dom = open(sys.argv[1]).read()
m = re.search(r'<pre id="tdcr-report">([^<]*)</pre>', dom)
assert m, "no report in the page"
rep = json.loads(html.unescape(m.group(1)))
k = int(sys.argv[3])
want = json.load(open(sys.argv[2]))["steps"][k - 1]["disks"][-1]["position"]
assert rep["step"] == k, rep
# 10 significant digits in the page: 1e-10 relative
assert max(abs(a - b) for a, b in zip(rep["tip"], want)) < 1e-9, (rep["tip"], want)
print("tip drawn at pixel", rep["px"])
EOF
  done
  chrome --screenshot="$tmp/shot.png" "file://$tmp/case3.html#step=3&size=640x600" >/dev/null
  "$PY" - "$tmp/shot.png" "$tmp/dom3.html" "$tmp" <<'EOF' && pass "HTML screenshot: not blank, the backbone at the tip's pixel" || fail "HTML screenshot"
import html, json, re, sys
sys.path.insert(0, sys.argv[3])
import png
img = png.decode(sys.argv[1])
rep = json.loads(html.unescape(re.search(r'<pre id="tdcr-report">([^<]*)</pre>', open(sys.argv[2]).read()).group(1)))
f = png.ink(img)
assert f > 0.005, ("blank screenshot", f)
assert png.blue_near(img, rep["px"][0], rep["px"][1], 3), ("no backbone at", rep["px"])
EOF
  # a measurements file: the page reports the measured points it drew for a reading
  run draw "$tmp/meas.yaml" -o "$tmp/meas.html"
  expect 0 "draw a measurements file as HTML"
  chrome --dump-dom "file://$tmp/meas.html#step=2&size=640x600" >"$tmp/dom-meas.html"
  "$PY" - "$tmp/dom-meas.html" "$tmp/meas.yaml" "$tmp/model.json" <<'EOF' && pass "HTML: reading 2's measured points and tip as the file and the model" || fail "HTML of a measurements file"
import html, json, re, sys
import yaml
rep = json.loads(html.unescape(re.search(r'<pre id="tdcr-report">([^<]*)</pre>', open(sys.argv[1]).read()).group(1)))
meas = yaml.safe_load(open(sys.argv[2]))["readings"][1]["measured"]
model = json.load(open(sys.argv[3]))[1]
assert rep["step"] == 2 and rep["role"] == "step", rep
assert [m["disk"] for m in rep["measured"]] == [p["disk"] for p in meas], rep["measured"]
for m, p in zip(rep["measured"], meas):  # 10 significant digits in the page
    assert max(abs(a - b) for a, b in zip(m["pos"], p["position"])) < 1e-9, (m, p)
assert max(abs(a - b) for a, b in zip(rep["tip"], model["16"])) < 1e-9, (rep["tip"], model["16"])
EOF
  chrome --screenshot="$tmp/shot-meas.png" "file://$tmp/meas.html#step=2&size=640x600" >/dev/null
  "$PY" - "$tmp/shot-meas.png" "$tmp/dom-meas.html" "$tmp" <<'EOF' && pass "HTML screenshot: the measured colour at every measured point's pixel" || fail "HTML screenshot of a measurements file"
import html, json, re, sys
sys.path.insert(0, sys.argv[3])
import png
img = png.decode(sys.argv[1])
rep = json.loads(html.unescape(re.search(r'<pre id="tdcr-report">([^<]*)</pre>', open(sys.argv[2]).read()).group(1)))
assert len(rep["measured"]) == 4, rep
for m in rep["measured"]:  # TDCR_DRAW_MEASURED_RGB 0xc51b7d, a diamond of 9 px
    r, g, b = png.pixel(img, round(m["px"][0]), round(m["px"][1]))
    assert r > 150 and g < 80 and 80 < b < 170, ("not the measured colour", m, (r, g, b))
EOF
  # a path's waypoints are frames: #step=K&point=P reports the tip drawn there,
  # which must be the tip lockplan solve reports for that waypoint (it jumps
  # from waypoint to waypoint; the replay's 0.05 N sub-steps reach the same
  # equilibria to the solver's 1e-10 N*m residual: about 1e-9 m here)
  run draw "$tmp/demo-paths.yaml" -o "$tmp/demo.html"
  expect 0 "draw the paths as HTML"
  n_wp=$("$PY" -c 'import json, sys; print(len(json.load(open(sys.argv[1]))["steps"][1]["path"]))' "$tmp/demo.json")
  for p in $(seq 1 "$n_wp"); do
    chrome --dump-dom "file://$tmp/demo.html#step=2&point=$p&size=640x600" >"$tmp/dom-wp$p.html"
  done
  # shellcheck disable=SC2046
  "$PY" - "$tmp/demo.json" $(for p in $(seq 1 "$n_wp"); do echo "$tmp/dom-wp$p.html"; done) <<'EOF' && pass "HTML: the tips drawn at step 2's waypoints are solve's" || fail "HTML waypoints"
import html, json, re, sys
path = json.load(open(sys.argv[1]))["steps"][1]["path"]
assert len(path) >= 2 and len(sys.argv) == 2 + len(path), (len(path), sys.argv)
for i, f in enumerate(sys.argv[2:]):
    rep = json.loads(html.unescape(re.search(r'<pre id="tdcr-report">([^<]*)</pre>', open(f).read()).group(1)))
    assert rep["step"] == 2 and rep["role"] == "waypoint" and rep["point"] == i + 1, rep
    assert max(abs(a - b) for a, b in zip(rep["tip"], path[i]["tip"])) < 1e-8, (i + 1, rep["tip"], path[i]["tip"])
EOF
  # --view grid: front, side and top beside the view the mouse turns, 2 x 2;
  # the report is the turning view's
  run draw "$CASE3" -o "$tmp/grid.html" --view grid
  expect 0 "draw case3 HTML, grid"
  chrome --dump-dom "file://$tmp/grid.html#step=3&size=640x600" >"$tmp/dom-grid.html"
  chrome --screenshot="$tmp/shot-grid.png" "file://$tmp/grid.html#step=3&size=640x600" >/dev/null
  "$PY" - "$tmp/shot-grid.png" "$tmp/dom-grid.html" "$tmp/case3.json" "$tmp" <<'EOF' && pass "HTML grid: four views with ink, the turning view's tip is the model's" || fail "HTML grid"
import html, json, re, sys
sys.path.insert(0, sys.argv[4])
import png
img = png.decode(sys.argv[1])
rep = json.loads(html.unescape(re.search(r'<pre id="tdcr-report">([^<]*)</pre>', open(sys.argv[2]).read()).group(1)))
want = json.load(open(sys.argv[3]))["steps"][2]["disks"][-1]["position"]
assert rep["step"] == 3 and max(abs(a - b) for a, b in zip(rep["tip"], want)) < 1e-9, rep
assert 320 <= rep["px"][0] < 640 and 300 <= rep["px"][1] < 600, ("not in the bottom-right cell", rep["px"])
assert png.blue_near(img, rep["px"][0], rep["px"][1], 3), ("no backbone at", rep["px"])
for x0, y0 in ((0, 0), (320, 0), (0, 300), (320, 300)):  # each cell shows the robot (blue backbone, cyan tendon)
    blue = sum(1 for y in range(y0, y0 + 300, 2) for x in range(x0, x0 + 320, 2)
               if (lambda c: c[2] > c[0] + 60 and c[2] > 100)(png.pixel(img, x, y)))
    assert blue > 20, ("a grid cell without the robot", x0, y0, blue)
EOF
  # the plan's caption is in the page's legend
  run draw "$tmp/plan.yaml" -o "$tmp/plan.html"
  expect 0 "draw a plan as HTML"
  chrome --dump-dom "file://$tmp/plan.html" >"$tmp/dom-plan.html"
  grep 'class="caption"' "$tmp/dom-plan.html" | grep -q "CMI3 .* m^3/N^3" && pass "HTML: the plan caption is shown" ||
    fail "HTML: no plan caption"
fi

finish
