"""serve_util.py: start `lockplan serve` on a free loopback port for a
test, send requests (stdlib only), stop it. Shared by the tests of
tests/planner/serve/."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request


class Server:
    def __init__(self, lockplan, src, *args):
        self.dir = tempfile.mkdtemp(prefix="serve-test-")
        self.port_file = os.path.join(self.dir, "port")
        cmd = [lockplan, "serve", "--port", "0", "--port-file", self.port_file]
        if "--robots" not in args:
            cmd += ["--robots", os.path.join(src, "configs", "robots")]
        cmd += list(args)
        self.err = open(os.path.join(self.dir, "stderr"), "w+")
        self.proc = subprocess.Popen(cmd, stderr=self.err)
        end = time.monotonic() + 20
        while not os.path.exists(self.port_file):
            if self.proc.poll() is not None or time.monotonic() > end:
                raise RuntimeError("server did not start: " + self.stderr())
            time.sleep(0.02)
        with open(self.port_file) as f:
            self.port = int(f.read())
        self.url = "http://127.0.0.1:%d" % self.port

    def stderr(self):
        self.err.flush()
        with open(self.err.name) as f:
            return f.read()

    def stop(self, sig=signal.SIGTERM, limit=5.0):
        """Send sig; return (exit code, seconds to exit)."""
        if self.proc.poll() is not None:
            return self.proc.returncode, 0.0
        t0 = time.monotonic()
        self.proc.send_signal(sig)
        try:
            rc = self.proc.wait(timeout=limit + 10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            rc = self.proc.wait()
        return rc, time.monotonic() - t0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        rc, t = self.stop()
        if exc[0] is None:
            err = self.stderr()
            # exit 0 within 5 s, and no sanitizer report (the debug build's leaks, UB)
            check(rc == 0 and t < 5.0 and "Sanitizer" not in err and "runtime error" not in err,
                  "the server stops with 0 in %.2f s, clean (exit %d)%s" % (t, rc, "" if rc == 0 else ": " + err[-2000:]))


def request(url, method="GET", body=None, ctype="application/json", token=None, timeout=60):
    """(status, headers, body as text)"""
    data = None
    headers = {}
    if body is not None:
        data = body.encode() if isinstance(body, str) else json.dumps(body).encode()
        if ctype:
            headers["Content-Type"] = ctype
    if token:
        headers["Authorization"] = "Bearer " + token
    req = urllib.request.Request(url, data=data, method=method, headers=headers)
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, r.headers, r.read().decode()
    except urllib.error.HTTPError as e:
        return e.code, e.headers, e.read().decode()


def check(cond, what):
    if not cond:
        print("FAIL:", what, file=sys.stderr)
        sys.exit(1)
    print("ok:", what)


def strip_times(x):
    """a report without its wall times (the only numbers that differ run to run)"""
    if isinstance(x, dict):
        return {k: strip_times(v) for k, v in x.items() if k not in ("solve_time_s", "time_s")}
    if isinstance(x, list):
        return [strip_times(v) for v in x]
    return x
