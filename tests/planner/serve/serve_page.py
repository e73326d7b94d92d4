"""serve_page.py: the page of `lockplan serve` in headless Chromium
(Debian's chromium and chromium-driver), driven through chromedriver's W3C
WebDriver HTTP API from the standard library: pick paper-b, move the
tendon-1 slider, tick the lock on disk 4, and check that the page shows a
converged step with a CMI value equal to the server's answer for the same
sequence, and that the screenshot is not blank.
usage: python3 serve_page.py LOCKPLAN SOURCE_DIR"""
import base64
import json
import os
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.request
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serve_util import Server, check, request  # noqa: E402

LP, SRC = sys.argv[1], os.path.abspath(sys.argv[2])
DRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"
CHROME = shutil.which("chromium") or "/usr/bin/chromium"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wd(base, method, path, body=None):
    data = json.dumps(body).encode() if body is not None else None
    req = urllib.request.Request(base + path, data=data, method=method,
                                 headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=60) as r:
        return json.loads(r.read())["value"]


def png_stats(png):
    """(distinct colours, share of non-white pixels) of an 8-bit RGB(A) PNG"""
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w = 8, b"", 0
    while pos < len(png):
        n, kind = struct.unpack(">I4s", png[pos:pos + 8])
        chunk = png[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", chunk[:10])
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + n
    bpp = 4 if ctype == 6 else 3
    raw = zlib.decompress(idat)
    stride, prev, colours, ink = w * bpp, bytearray(w * bpp), set(), 0
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b, c = prev[x], prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        for x in range(0, stride, bpp * 4):
            px = bytes(line[x:x + 3])
            colours.add(px)
            ink += px != b"\xff\xff\xff"
        prev = line
    return len(colours), ink / (h * ((w + 3) // 4))


with Server(LP, SRC) as s:
    port = free_port()
    profile = tempfile.mkdtemp(prefix="serve-chromium-")
    drv = subprocess.Popen([DRIVER, "--port=%d" % port], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    base = "http://127.0.0.1:%d" % port
    try:
        end = time.monotonic() + 30
        while True:
            try:
                if wd(base, "GET", "/status")["ready"]:
                    break
            except Exception:
                pass
            if time.monotonic() > end:
                raise RuntimeError("chromedriver did not start")
            time.sleep(0.1)
        caps = {"capabilities": {"alwaysMatch": {"browserName": "chrome", "goog:chromeOptions": {
            "binary": CHROME,
            "args": ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                     "--disable-background-networking", "--disable-component-update", "--disable-sync",
                     "--disable-dev-shm-usage", "--window-size=1200,900", "--user-data-dir=" + profile]}}}}
        sid = wd(base, "POST", "/session", caps)["sessionId"]
        S = "/session/" + sid

        def js(script, *args):
            return wd(base, "POST", S + "/execute/sync", {"script": script, "args": list(args)})

        def wait(cond, what, limit=30):
            end = time.monotonic() + limit
            while time.monotonic() < end:
                v = js("return " + cond)
                if v:
                    return v
                time.sleep(0.1)
            check(False, what)

        wd(base, "POST", S + "/url", {"url": s.url + "/#robot=paper-b"})
        wait("document.getElementById('status').textContent === 'converged'", "the first solve")
        check(js("return document.getElementById('robot').value") == "paper-b", "robot paper-b picked")
        # move the tendon-1 slider with the keyboard (a real input event)
        el = wd(base, "POST", S + "/element", {"using": "css selector", "value": "#t0"})
        eid = list(el.values())[0]
        solved = js("return document.body.dataset.solved")
        wd(base, "POST", S + "/element/%s/click" % eid, {})
        for _ in range(20):
            wd(base, "POST", S + "/element/%s/value" % eid, {"text": "\ue014"})  # arrow right
        wait("Number(document.getElementById('t0').value) > 0.5", "the slider moved")
        wait("document.body.dataset.solved !== '%s'" % solved, "a solve after the move")
        # tick the lock on disk 4: the live step is committed, the lock records its shape
        lk = wd(base, "POST", S + "/element", {"using": "css selector", "value": "#lock-4"})
        wd(base, "POST", S + "/element/%s/click" % list(lk.values())[0], {})
        wait("document.getElementById('nsteps').textContent === '1'", "a committed step after the lock")
        time.sleep(0.5)
        wait("document.getElementById('status').textContent === 'converged'", "the step converged")
        t0 = js("return Number(document.getElementById('t0').value)")
        cmi3 = js("return document.getElementById('cmi3').textContent")
        # the same sequence through the API: the page shows its CMI
        doc = {"name": "page", "robot": "paper-b", "gravity": [0, 0, -9.81],
               "steps": [{"lock": [0], "tension": [t0, 0, 0]}, {"lock": [0, 4], "tension": [t0, 0, 0]}]}
        st, _, body = request(s.url + "/v1/compliance", "POST", doc)
        want = json.loads(body)["steps"][-1]["compliance"]["cmi3"]
        check(st == 200 and abs(float(cmi3) - want) <= 5e-4 * want,
              "the page's CMI 3 %s = the server's %.4g m^3/N^3 (4 digits shown)" % (cmi3, want))
        wait("document.getElementById('view').srcdoc.indexOf('const TDCR') >= 0", "the 3D view is drawn")
        time.sleep(1.0)
        png = base64.b64decode(wd(base, "GET", S + "/screenshot"))
        with open(os.path.join(s.dir, "page.png"), "wb") as f:
            f.write(png)
        colours, ink = png_stats(png)
        check(colours > 20 and ink > 0.02, "the screenshot is not blank (%d colours, %.1f%% ink)" % (colours, 100 * ink))
        # plan to this shape: the job runs with its progress, then the plan can be played and downloaded
        pb = wd(base, "POST", S + "/element", {"using": "css selector", "value": "#plan"})
        wd(base, "POST", S + "/element/%s/click" % list(pb.values())[0], {})
        wait("document.getElementById('planstate').textContent.startsWith('done')", "the plan job is done", 120)
        state = js("return document.getElementById('planstate').textContent")
        check("reached" in state, "the page shows the plan: " + state)
        check(js("return document.getElementById('download').style.display") == "inline" and
              js("return document.getElementById('download').href").startswith("blob:"),
              "the plan can be downloaded as YAML")
        yaml_text = js("return fetch(document.getElementById('download').href).then(r => r.text())")
        check(yaml_text.startswith("name:") and "\nsteps:\n" in yaml_text and "\nplan:\n" in yaml_text,
              "the download is the plan document in YAML")
        st, _, body = request(s.url + "/v1/solve", "POST", yaml_text, "application/yaml")
        check(st == 200 and json.loads(body)["converged"], "the downloaded YAML replays on /v1/solve")
        pl = wd(base, "POST", S + "/element", {"using": "css selector", "value": "#play"})
        wd(base, "POST", S + "/element/%s/click" % list(pl.values())[0], {})
        wait("document.getElementById('playstep').textContent.indexOf('converged') >= 0", "playback shows a step")
        wd(base, "DELETE", S)
    finally:
        drv.terminate()
        drv.wait(timeout=20)
        shutil.rmtree(profile, ignore_errors=True)
print("serve_page: all checks passed")
