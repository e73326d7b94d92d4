"""serve_load.py: 16 concurrent clients x 500 requests each on loopback,
mixing solves (each answer compared with `lockplan solve --format json` of
the same document, but for the wall times), bad requests (each must be its
400 or 404) and plan jobs (202 and then done, or 503 with Retry-After when
the queue is full); no answer may be lost (every request gets its status)
or wrong. Bounded: 8000 requests, about a minute on two cores.
usage: python3 serve_load.py LOCKPLAN SOURCE_DIR"""
import http.client
import json
import os
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serve_util import Server, check, strip_times  # noqa: E402

LP, SRC = sys.argv[1], os.path.abspath(sys.argv[2])
CLIENTS, REQUESTS = 16, 500
TMP = tempfile.mkdtemp(prefix="serve-load-")

# the solve documents: a few tensions on two robots, each answered once by the CLI
docs = []
for k in range(6):
    robot, locks = ("paper-b", [0, 4]) if k % 2 else ("paper-a", [0, 8])
    doc = {"robot": robot, "gravity": [0, 0, -9.81],
           "steps": [{"lock": [0], "tension": [0.5 + 0.25 * k, 0, 0]},
                     {"lock": locks, "tension": [0, 0.3 * k, 0.2]}]}
    text = "robot: %s\ngravity: [0, 0, -9.81]\nsteps:\n" % robot + "".join(
        "  - {lock: %s, tension: %s}\n" % (s["lock"], s["tension"]) for s in doc["steps"])
    seq = os.path.join(TMP, "s%d.yaml" % k)
    with open(seq, "w") as f:
        f.write(text.replace("robot: " + robot, "robot: " + os.path.join(SRC, "configs", "robots", robot + ".yaml")))
    out = os.path.join(TMP, "s%d.json" % k)
    subprocess.run([LP, "solve", seq, "--format", "json", "-o", out], check=True)
    with open(out) as f:
        ref = strip_times(json.load(f))
    for key in ("sequence", "robot"):
        ref.pop(key)
    docs.append((text, ref))

BAD = [('{"robot": "paper-a", "steps": [', 400),
       ("robot: paper-a\nsteps:\n  - {lock: [0], tenson: [1, 0, 0]}\n", 400),
       ("robot: ../robots/paper-a.yaml\nsteps:\n  - {lock: [0], tension: [1, 0, 0]}\n", 400),
       ("robot: nobody\nsteps:\n  - {lock: [0], tension: [1, 0, 0]}\n", 404),
       ("robot: paper-a\nsteps:\n  - {lock: [5], tension: [1, 0, 0]}\n", 400)]

with open(os.path.join(SRC, "configs", "goals", "c-shape.yaml")) as f:
    GOAL = "".join("robot: paper-a\n" if l.startswith("robot:") else l for l in f)

errors, counts, lock = [], {"solve": 0, "bad": 0, "plan": 0, "503": 0}, threading.Lock()
jobs = []


def client(i, port):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    for n in range(REQUESTS):
        kind = "plan" if n % 100 == 7 else "bad" if n % 5 == 3 else "solve"
        if kind == "solve":
            text, ref = docs[(i + n) % len(docs)]
            body, ctype = text, "application/yaml"
        elif kind == "bad":
            body, want = BAD[(i + n) % len(BAD)]
            ctype = "application/json" if body.startswith("{") else "application/yaml"
        else:
            body, ctype = GOAL, "application/yaml"
        try:
            c.request("POST", "/v1/plan" if kind == "plan" else "/v1/solve", body=body.encode(),
                      headers={"Content-Type": ctype})
            r = c.getresponse()
            status, data = r.status, r.read().decode()
            retry = r.getheader("Retry-After")
        except Exception as e:  # a lost answer
            with lock:
                errors.append("client %d request %d (%s): %r" % (i, n, kind, e))
            c.close()
            c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
            continue
        bad = None
        if kind == "solve":
            rep = strip_times(json.loads(data)) if status == 200 else None
            if rep is not None:
                rep.pop("sequence"), rep.pop("robot")
            if status != 200 or rep != ref:
                bad = "solve answer differs from the CLI's (status %d)" % status
        elif kind == "bad":
            e = json.loads(data)
            if status != want or "error" not in e or (want == 400 and "where" not in e):
                bad = "bad request answered %d, want %d: %s" % (status, want, data[:200])
        else:
            if status == 202:
                with lock:
                    jobs.append(json.loads(data)["id"])
            elif status == 503 and retry and int(retry) > 0:
                with lock:
                    counts["503"] += 1
            else:
                bad = "plan answered %d" % status
        with lock:
            counts[kind] += 1
            if bad:
                errors.append("client %d request %d: %s" % (i, n, bad))
    c.close()


with Server(LP, SRC, "--jobs", "1", "--queue", "4") as s:
    t0 = time.monotonic()
    th = [threading.Thread(target=client, args=(i, s.port)) for i in range(CLIENTS)]
    for t in th:
        t.start()
    for t in th:
        t.join()
    t = time.monotonic() - t0
    print("requests %d in %.1f s: %s" % (sum(v for k, v in counts.items() if k != "503"), t, counts))
    check(not errors, "no answer lost or wrong (%d errors%s)" % (len(errors), ": " + errors[0] if errors else ""))
    check(counts["solve"] + counts["bad"] + counts["plan"] == CLIENTS * REQUESTS, "every request answered")
    # every accepted plan ends done, with the same steps (same goal, same seed)
    c = http.client.HTTPConnection("127.0.0.1", s.port, timeout=60)
    steps, end = set(), time.monotonic() + 300
    for jid in jobs:
        while True:
            c.request("GET", "/v1/jobs/" + jid)
            j = json.loads(c.getresponse().read())
            if j["state"] not in ("queued", "running") or time.monotonic() > end:
                break
            time.sleep(0.05)
        check(j["state"] == "done", "job %s done" % jid)
        steps.add(json.dumps(j["result"]["steps"]))
    check(len(jobs) > 0 and len(steps) == 1, "%d plan jobs, one answer" % len(jobs))
    rc, t = s.stop()
    check(rc == 0, "the server exits 0 after the load")
print("serve_load: all checks passed")
