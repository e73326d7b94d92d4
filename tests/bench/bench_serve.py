"""bench_serve.py: round trip of POST /v1/solve on localhost (keep-alive
connections), Case 3 (paper-b, 3 steps, configs/sequences/case3.yaml):
alone, then under load from 16 concurrent clients; p50 and p99 in ms.
A benchmark, never run by ctest. The clients are Python threads on the same
machine, so their own time (and the GIL) is in the figures: an upper bound
of the server's latency.
usage: python3 tests/bench/bench_serve.py build/release/lockplan . [REQUESTS_PER_CLIENT]"""
import http.client
import os
import sys
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "planner", "serve"))
from serve_util import Server  # noqa: E402

LP, SRC = sys.argv[1], os.path.abspath(sys.argv[2])
N = int(sys.argv[3]) if len(sys.argv) > 3 else 200
with open(os.path.join(SRC, "configs", "sequences", "case3.yaml")) as f:
    BODY = "".join("robot: paper-b\n" if l.startswith("robot:") else l for l in f).encode()


def run(port, n, out):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    for _ in range(n):
        t0 = time.perf_counter()
        c.request("POST", "/v1/solve", body=BODY, headers={"Content-Type": "application/yaml"})
        r = c.getresponse()
        r.read()
        out.append(time.perf_counter() - t0)
        assert r.status == 200
    c.close()


def pct(t, p):
    t = sorted(t)
    return 1e3 * t[min(len(t) - 1, int(p / 100.0 * len(t)))]


with Server(LP, SRC, *sys.argv[4:]) as s:
    one = []
    run(s.port, 50, [])  # warm up
    run(s.port, N, one)
    print("1 client : %d requests, p50 %.2f ms, p99 %.2f ms" % (len(one), pct(one, 50), pct(one, 99)))
    lists = [[] for _ in range(16)]
    th = [threading.Thread(target=run, args=(s.port, N, lists[i])) for i in range(16)]
    t0 = time.perf_counter()
    for t in th:
        t.start()
    for t in th:
        t.join()
    wall = time.perf_counter() - t0
    allt = [x for l in lists for x in l]
    print("16 clients: %d requests in %.2f s (%.0f/s), p50 %.2f ms, p99 %.2f ms"
          % (len(allt), wall, len(allt) / wall, pct(allt, 50), pct(allt, 99)))
