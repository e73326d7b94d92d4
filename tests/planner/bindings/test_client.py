"""lockplan.Client against a `lockplan serve` started for the module
(LOCKPLAN_CLI, loopback, any free port): its answers equal the in-process
library's (the shape and compliance of Case 3 from lockplan.Model), its
errors carry the server's status and location, and a plan job runs to its
plan document through Client.wait."""
import os
import signal
import subprocess
import tempfile
import time

import numpy as np
import pytest

import lockplan

SRC = os.environ.get("TDCR_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..", ".."))
CLI = os.environ.get("LOCKPLAN_CLI")
CFG = os.path.join(SRC, "configs")


def named(path, robot):
    with open(path) as f:
        return "".join("robot: %s\n" % robot if l.startswith("robot:") else l for l in f)


@pytest.fixture(scope="module")
def server():
    if not CLI:
        pytest.skip("LOCKPLAN_CLI not set (run through ctest)")
    d = tempfile.mkdtemp(prefix="client-test-")
    port_file = os.path.join(d, "port")
    p = subprocess.Popen([CLI, "serve", "--port", "0", "--port-file", port_file, "--robots",
                          os.path.join(CFG, "robots"), "--token", "tok"], stderr=subprocess.DEVNULL)
    end = time.monotonic() + 20
    while not os.path.exists(port_file):
        assert p.poll() is None and time.monotonic() < end, "server did not start"
        time.sleep(0.02)
    with open(port_file) as f:
        url = "http://127.0.0.1:%d" % int(f.read())
    yield url
    p.send_signal(signal.SIGTERM)
    assert p.wait(timeout=10) == 0


def test_solve_equals_the_library(server):
    c = lockplan.Client(server, token="tok")
    assert c.health()["status"] == "ok"
    assert "paper-b" in [r["name"] for r in c.robots()]
    rep = c.compliance(named(os.path.join(CFG, "sequences", "case3.yaml"), "paper-b"))
    robot = lockplan.Robot.load(os.path.join(CFG, "robots", "paper-b.yaml"))
    seq = lockplan.Sequence.load(os.path.join(CFG, "sequences", "case3.yaml"), robot)
    m = lockplan.Model(robot)
    sol = m.solve(seq)
    C = m.compliance()
    for k, step in enumerate(rep["steps"]):
        assert step["converged"]
        pos = np.array([d["position"] for d in step["disks"]])
        # the JSON writer prints the shortest text that reads back as the same double
        assert np.array_equal(pos, sol.positions[k])
    assert np.array_equal(np.array(rep["steps"][-1]["compliance"]["matrix"]), C)


def test_errors_carry_status_and_location(server):
    c = lockplan.Client(server, token="tok")
    with pytest.raises(lockplan.ServeError) as e:
        c.solve("robot: paper-b\nsteps:\n  - {lock: [0], tenson: [1, 0, 0]}\n")
    assert e.value.status == 400 and e.value.body["where"]["line"] == 3
    with pytest.raises(lockplan.ServeError) as e:
        c.solve({"robot": "configs/robots/paper-b.yaml", "steps": [{"lock": [0], "tension": [1, 0, 0]}]})
    assert e.value.status == 400 and e.value.body["where"]["key"] == "robot"
    with pytest.raises(lockplan.ServeError) as e:
        lockplan.Client(server).robots()  # no token
    assert e.value.status == 401


def test_plan_job(server):
    c = lockplan.Client(server, token="tok")
    job = c.plan(named(os.path.join(CFG, "goals", "c-shape.yaml"), "paper-a"))
    assert job["state"] in ("queued", "running")
    doc = c.wait(job["id"], timeout=120)
    assert doc["plan"]["reached"]
    assert c.solve(doc)["converged"]  # the plan document replays
