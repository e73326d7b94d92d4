"""serve_api.py: every endpoint and every status code of `lockplan serve`
on loopback, the answers against the CLI's (`lockplan solve --format json`
on the same document), robot: as a path refused, the token required off
loopback, SIGHUP reload, and SIGTERM ending the server with 0 within 5 s.
usage: python3 serve_api.py LOCKPLAN SOURCE_DIR"""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serve_util import Server, check, request, strip_times  # noqa: E402

LP, SRC = sys.argv[1], os.path.abspath(sys.argv[2])
CONF = os.path.join(SRC, "configs")
TMP = tempfile.mkdtemp(prefix="serve-api-")


def read(*p):
    with open(os.path.join(CONF, *p)) as f:
        return f.read()


def named(text, robot):
    """a config file with robot: FILE replaced by a loaded robot's name"""
    out = []
    for line in text.splitlines():
        out.append("robot: " + robot if line.startswith("robot:") else line)
    return "\n".join(out) + "\n"


def cli_json(args):
    out = os.path.join(TMP, "cli.json")
    subprocess.run([LP] + args + ["--format", "json", "-o", out], check=False,
                   stderr=subprocess.DEVNULL)
    with open(out) as f:
        return json.load(f)


def no_lines(x):
    """a report without the steps' line numbers (of another document)"""
    if isinstance(x, dict):
        return {k: no_lines(v) for k, v in x.items() if k != "line"}
    if isinstance(x, list):
        return [no_lines(v) for v in x]
    return x


def same_report(srv, cli, lines=True):
    """equal but for the wall times and the header's labels (file names)"""
    a, b = strip_times(srv), strip_times(cli)
    if not lines:
        a, b = no_lines(a), no_lines(b)
    for k in ("sequence", "robot"):
        a.pop(k, None)
        b.pop(k, None)
    return a == b


case3 = named(read("sequences", "case3.yaml"), "paper-b")
case1 = named(read("sequences", "case1.yaml"), "paper-a")
YAML = "application/yaml"

with Server(LP, SRC) as s:
    u = s.url
    st, _, body = request(u + "/healthz")
    check(st == 200 and json.loads(body)["status"] == "ok", "GET /healthz")
    st, _, body = request(u + "/v1/robots")
    names = [r["name"] for r in json.loads(body)["robots"]]
    files = sorted(f.rsplit(".", 1)[0] for f in os.listdir(os.path.join(CONF, "robots"))
                   if f.endswith((".yaml", ".yml")))
    check(st == 200 and sorted(names) == files and "paper-b" in names,
          "GET /v1/robots lists configs/robots")
    st, h, body = request(u + "/")
    check(st == 200 and h["Content-Type"].startswith("text/html") and "<script src" not in body
          and "https://" not in body and "http://" not in body, "GET / is a self-contained page")
    check("Access-Control-Allow-Origin" not in h, "no CORS header")

    # solve: the CLI's report, from YAML and from JSON
    cli = cli_json(["solve", os.path.join(CONF, "sequences", "case3.yaml")])
    st, _, body = request(u + "/v1/solve", "POST", case3, YAML)
    rep = json.loads(body)
    check(st == 200 and rep["converged"] and same_report(rep, cli),
          "POST /v1/solve (YAML) = lockplan solve --format json")
    check(rep["robot"]["path"] == "paper-b" and rep["sequence"]["path"] == "request",
          "the report names the robot and the request")
    doc = {"robot": "paper-b", "gravity": [0, 0, -9.81],
           "steps": [{"lock": [0], "tension_g": [250, 0, 0]},
                     {"lock": [0, 4], "tension_g": [0, 300, 0]},
                     {"lock": [0, 4, 12], "tension_g": [100, 0, 250]}]}
    st, _, body = request(u + "/v1/solve", "POST", doc)
    check(st == 200 and same_report(json.loads(body), cli, lines=False),
          "POST /v1/solve (JSON) = the CLI's (but the steps' lines)")

    cli = cli_json(["solve", "--compliance", os.path.join(CONF, "sequences", "case3.yaml")])
    st, _, body = request(u + "/v1/compliance", "POST", case3, YAML)
    rep = json.loads(body)
    check(st == 200 and same_report(rep, cli) and rep["steps"][-1]["compliance"]["cmi3"] > 0,
          "POST /v1/compliance = lockplan solve --compliance")

    cli = cli_json(["evaluate", os.path.join(CONF, "sequences", "case3.yaml")])
    st, _, body = request(u + "/v1/evaluate", "POST", case3, YAML)
    rep = json.loads(body)
    for k in ("sequence", "counterpart"):  # the two runs carry the labels
        for r in (rep, cli):
            if isinstance(r.get(k), dict):
                r[k].pop("sequence", None)
                r[k].pop("robot", None)
    check(st == 200 and same_report(rep, cli), "POST /v1/evaluate = lockplan evaluate")

    st, _, body = request(u + "/v1/path", "POST", case1, YAML)
    rep = json.loads(body)
    check(st == 200 and all(len(x["path"]) >= 2 for x in rep["steps"]) and rep["robot"] == "paper-a",
          "POST /v1/path gives every step a tension path")
    # the document with its paths solves, and ends where the plain one does
    st, _, body = request(u + "/v1/solve", "POST", rep)
    check(st == 200 and json.loads(body)["converged"], "the path document replays")

    st, h, body = request(u + "/v1/draw", "POST", case3, YAML)
    check(st == 200 and h["Content-Type"].startswith("text/html") and "const TDCR" in body,
          "POST /v1/draw: the viewer's HTML")

    # inline robot: the same answer as the named one
    inline = case3.replace("robot: paper-b\n", "robot:\n" + "".join(
        "  " + l + "\n" for l in read("robots", "paper-b.yaml").splitlines()))
    st, _, body = request(u + "/v1/solve", "POST", inline, YAML)
    rep = json.loads(body)
    st2, _, body2 = request(u + "/v1/solve", "POST", case3, YAML)
    a, b = no_lines(strip_times(rep)), no_lines(strip_times(json.loads(body2)))
    a.pop("robot"), b.pop("robot")
    check(st == 200 and a == b, "an inline robot: mapping = the loaded robot")

    # bad input
    st, _, body = request(u + "/v1/solve", "POST", '{"robot": "paper-b", "steps": [')
    e = json.loads(body)
    check(st == 400 and e["where"]["line"] == 1 and e["where"]["column"] is not None,
          "malformed JSON: 400 with line and column")
    st, _, body = request(u + "/v1/solve", "POST", "robot: paper-b\nsteps:\n  - lock: [0\n", YAML)
    e = json.loads(body)
    check(st == 400 and e["where"]["line"] is not None, "malformed YAML: 400 with line")
    st, _, body = request(u + "/v1/solve", "POST",
                          "robot: paper-b\nsteps:\n  - lock: [0]\n    tension: [1, 0, 0]\n    tenson: 1\n", YAML)
    e = json.loads(body)
    check(st == 400 and e["where"] == {"line": 5, "column": 5, "key": "steps[0].tenson"},
          "unknown key: 400 at its line, column and key")
    st, _, body = request(u + "/v1/solve", "POST",
                          "robot: paper-b\nsteps:\n  - lock: [3]\n    tension: [1, 0, 0]\n", YAML)
    check(st == 400 and "lock" in json.loads(body)["error"], "a lock without a mechanism: 400")
    for p in ("../robots/paper-b.yaml", "/etc/passwd", "paper-b.yaml", "./paper-b", "~/x"):
        st, _, body = request(u + "/v1/solve", "POST", {"robot": p, "steps": [{"lock": [0], "tension": [1, 0, 0]}]})
        check(st == 400 and "path" in json.loads(body)["error"] and json.loads(body)["where"]["key"] == "robot",
              "robot: %s refused with 400" % p)
    st, _, body = request(u + "/v1/solve", "POST", {"robot": "nope", "steps": [{"lock": [0], "tension": [1, 0, 0]}]})
    check(st == 404 and "paper-b" in json.loads(body)["robots"], "unknown robot: 404")
    st, _, body = request(u + "/v1/solve", "POST", {"steps": [{"lock": [0], "tension": [1, 0, 0]}]})
    check(st == 400 and "robot" in json.loads(body)["error"], "no robot: 400")
    st, _, _ = request(u + "/v1/solve", "POST", case3, "text/plain")
    check(st == 415, "text/plain: 415 (no cross-origin simple request)")
    st, _, _ = request(u + "/v1/solve", "POST", "", YAML)
    check(st == 400, "empty body: 400")
    st, _, _ = request(u + "/v1/nothing")
    check(st == 404, "unknown path: 404")
    st, h, _ = request(u + "/v1/solve")
    check(st == 405 and "POST" in h["Allow"], "GET /v1/solve: 405")
    # a body over 1 MB: 413 as soon as its Content-Length is read (the body is not read)
    import socket
    with socket.create_connection(("127.0.0.1", s.port), timeout=20) as c:
        c.sendall(b"POST /v1/solve HTTP/1.1\r\nHost: x\r\nContent-Type: application/yaml\r\n"
                  b"Content-Length: 1100000\r\n\r\n")
        head = c.recv(4096).decode()
    check(head.startswith("HTTP/1.1 413"), "a body over 1 MB: 413")
    # a non-converged step is reported as such, 200 like the CLI's report
    st, _, body = request(u + "/v1/solve", "POST", {"robot": "paper-b", "steps": [{"lock": [0], "tension": [1e6, 0, 0]}]})
    if st == 200:
        rep = json.loads(body)
        check(rep["converged"] == rep["steps"][-1]["converged"], "converged flag of the report")
    else:
        check(st == 400, "an implausible tension is refused (400)")

    # plan jobs
    goal = named(read("goals", "c-shape.yaml"), "paper-a")
    st, _, body = request(u + "/v1/plan", "POST", goal, YAML)
    j = json.loads(body)
    check(st == 202 and j["state"] in ("queued", "running"), "POST /v1/plan: 202 and a job")
    end = time.monotonic() + 120
    while j["state"] in ("queued", "running") and time.monotonic() < end:
        time.sleep(0.1)
        st, _, body = request(u + "/v1/jobs/" + j["id"])
        j = json.loads(body)
    check(j["state"] == "done" and j["result"]["plan"]["reached"] and j["progress"]["solves"] > 0,
          "the job is done, with progress and the plan document")
    cli_plan = os.path.join(TMP, "plan.json")
    subprocess.run([LP, "plan", os.path.join(CONF, "goals", "c-shape.yaml"), "--format", "json",
                    "-o", cli_plan], check=True, stderr=subprocess.DEVNULL)
    with open(cli_plan) as f:
        cp = json.load(f)
    check(j["result"]["steps"] == cp["steps"], "the job's steps = lockplan plan's (same seed)")
    st, _, body = request(u + "/v1/solve", "POST", j["result"])
    check(st == 200 and json.loads(body)["converged"], "the plan document replays on /v1/solve")
    st, _, body = request(u + "/v1/jobs")
    check(st == 200 and any(x["id"] == j["id"] for x in json.loads(body)["jobs"]), "GET /v1/jobs")
    st, _, _ = request(u + "/v1/jobs/ffff")
    check(st == 404, "unknown job: 404")
    st, _, body = request(u + "/v1/plan", "POST", goal.replace("search: {seed: 1}", "search: {seed: 1, max_solves: 2000000}"), YAML)
    check(st == 400 and "max_solves" in json.loads(body)["error"], "a plan over the CLI's solve limit: 400")
    slow = named(read("goals", "unreachable.yaml"), "paper-a")
    st, _, body = request(u + "/v1/plan", "POST", slow, YAML)
    jid = json.loads(body)["id"]
    time.sleep(0.3)
    st, _, body = request(u + "/v1/jobs/" + jid, "DELETE")
    check(st == 200, "DELETE /v1/jobs/ID")
    end = time.monotonic() + 10
    while time.monotonic() < end:
        j = json.loads(request(u + "/v1/jobs/" + jid)[2])
        if j["state"] not in ("queued", "running"):
            break
        time.sleep(0.05)
    check(j["state"] in ("cancelled", "done"), "a cancelled job ends (%s)" % j["state"])

# queue full: 503 with Retry-After; 504 for a request past --timeout (1 us:
# shorter than any step's solve, so the cut does not depend on the machine's
# speed; plan jobs have their own time limit); --max-steps
with Server(LP, SRC, "--jobs", "1", "--queue", "1", "--timeout", "1e-6", "--max-steps", "50") as s:
    u = s.url
    slow = named(read("goals", "unreachable.yaml"), "paper-a")
    codes = []
    for _ in range(4):
        st, h, _ = request(u + "/v1/plan", "POST", slow, YAML)
        codes.append(st)
        if st == 503:
            check(int(h["Retry-After"]) > 0, "503 has Retry-After")
    check(503 in codes and codes[0] == 202, "a full plan queue: 503 (%s)" % codes)
    many = {"robot": "paper-b", "steps": [{"lock": [0], "tension": [0.02 * (k % 50), 0, 0]} for k in range(50)]}
    st, _, body = request(u + "/v1/compliance", "POST", many)
    check(st == 504 and "timeout" in json.loads(body)["error"], "a request past --timeout: 504")
    st, _, body = request(u + "/v1/evaluate", "POST", many)
    check(st == 504 and "timeout" in json.loads(body)["error"], "an evaluate past --timeout: 504 (%d)" % st)
    many["steps"].append({"lock": [0], "tension": [0, 0, 0]})
    st, _, body = request(u + "/v1/solve", "POST", many)
    check(st == 400 and "exceed the limit" in json.loads(body)["error"], "--max-steps: 400")
    # SIGTERM with a plan running: exit 0 within 5 s (the plan is cancelled)
    rc, t = s.stop()
    check(rc == 0 and t < 5.0, "SIGTERM with a running plan: exit 0 in %.2f s" % t)

# a tension path past --timeout: 504 (the obstacle demo's way round the ball
# takes some 70 ms; its OMPL budget is cut to what is left of 1 us)
with Server(LP, SRC, "--timeout", "1e-6") as s:
    demo = named(read("sequences", "obstacle-demo.yaml"), "paper-a")
    st, _, body = request(s.url + "/v1/path", "POST", demo, YAML)
    check(st == 504 and "timeout" in json.loads(body)["error"], "a path past --timeout: 504 (%d)" % st)

# off loopback: --token is required, and then checked
r = subprocess.run([LP, "serve", "--bind", "0.0.0.0", "--port", "0"], stderr=subprocess.PIPE, timeout=20)
check(r.returncode == 2 and b"--token" in r.stderr, "--bind 0.0.0.0 without --token: refused (exit 2)")
r = subprocess.run([LP, "serve", "--bind", "::", "--port", "0"], stderr=subprocess.PIPE, timeout=20)
check(r.returncode == 2 and b"--token" in r.stderr, "--bind :: without --token: refused (exit 2)")
# the token's checks, on loopback (the tests never listen beyond it)
with Server(LP, SRC, "--token", "s3cret") as s:
    u = s.url
    check(request(u + "/v1/robots")[0] == 401, "no token: 401")
    check(request(u + "/v1/robots", token="s3cre")[0] == 401, "a wrong token: 401")
    check(request(u + "/v1/robots", token="s3cret")[0] == 200, "the token: 200")
    check(request(u + "/v1/solve", "POST", case3, YAML, token="s3cret")[0] == 200, "a solve with the token")
    check(request(u + "/healthz")[0] == 200, "/healthz needs no token")

# SIGHUP reloads --robots DIR; a robot that does not load keeps the old set; SIGINT exits 0
rdir = os.path.join(TMP, "robots")
os.makedirs(rdir)
shutil.copy(os.path.join(CONF, "robots", "paper-b.yaml"), rdir)
with Server(LP, SRC, "--robots", rdir) as s:
    u = s.url
    names = lambda: [r["name"] for r in json.loads(request(u + "/v1/robots")[2])["robots"]]  # noqa: E731
    check(names() == ["paper-b"], "one robot")
    shutil.copy(os.path.join(CONF, "robots", "paper-a.yaml"), os.path.join(rdir, "second.yaml"))
    s.proc.send_signal(signal.SIGHUP)
    end = time.monotonic() + 10
    while names() != ["paper-b", "second"] and time.monotonic() < end:
        time.sleep(0.05)
    check(names() == ["paper-b", "second"], "SIGHUP: the new robot is loaded")
    with open(os.path.join(rdir, "broken.yaml"), "w") as f:
        f.write("robot: {length: -1}\n")
    s.proc.send_signal(signal.SIGHUP)
    end = time.monotonic() + 10
    while "not reloaded" not in s.stderr() and time.monotonic() < end:
        time.sleep(0.05)
    check(names() == ["paper-b", "second"] and "not reloaded" in s.stderr(),
          "SIGHUP with a broken robot: the old set stays")
    rc, t = s.stop(signal.SIGINT)
    check(rc == 0 and t < 5.0, "SIGINT: exit 0 in %.2f s" % t)
shutil.rmtree(TMP, ignore_errors=True)
print("serve_api: all checks passed")
