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
fi

finish
