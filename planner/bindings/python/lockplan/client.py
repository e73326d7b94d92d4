"""lockplan.Client: a client of `lockplan serve` (docs/serve.md), on the
standard library only (urllib, json): no shared library is needed for it.

    import lockplan
    c = lockplan.Client("http://127.0.0.1:8080")          # token="..." off loopback
    rep = c.solve({"robot": "paper-b", "steps": [{"lock": [0], "tension": [1.0, 0, 0]}]})
    rep["steps"][-1]["converged"], rep["steps"][-1]["disks"][-1]["position"]
    c.compliance(doc)["steps"][-1]["compliance"]["cmi3"]   # m^3/N^3
    job = c.plan(goal_doc)                                 # 202: {"id", "state", ...}
    result = c.wait(job["id"])                             # the plan document

A document is a dict (sent as JSON) or a str (YAML text, sent as
application/yaml). Answers are the JSON of the CLI's --format json, as
dicts. An HTTP error raises ServeError with the status and the server's
JSON body (for 400: error and where {line, column, key}).
"""
import json
import time
import urllib.error
import urllib.request


class ServeError(Exception):
    """An answer other than 2xx: status (int), body (dict, or {"error": text})."""

    def __init__(self, status, body, retry_after=None):
        self.status = status
        self.body = body
        self.retry_after = retry_after
        super().__init__("HTTP %d: %s" % (status, body.get("error", body)))


class Client:
    def __init__(self, url="http://127.0.0.1:8080", token=None, timeout=30.0):
        self.url = url.rstrip("/")
        self.token = token
        self.timeout = timeout

    def _request(self, method, path, doc=None):
        data, headers = None, {}
        if doc is not None:
            if isinstance(doc, str):
                data, headers["Content-Type"] = doc.encode(), "application/yaml"
            else:
                data, headers["Content-Type"] = json.dumps(doc).encode(), "application/json"
        if self.token:
            headers["Authorization"] = "Bearer " + self.token
        req = urllib.request.Request(self.url + path, data=data, method=method, headers=headers)
        try:
            with urllib.request.urlopen(req, timeout=self.timeout) as r:
                text = r.read().decode()
                ctype = r.headers.get("Content-Type", "")
                return json.loads(text) if ctype.startswith("application/json") else text
        except urllib.error.HTTPError as e:
            text = e.read().decode()
            try:
                body = json.loads(text)
            except ValueError:
                body = {"error": text}
            ra = e.headers.get("Retry-After")
            raise ServeError(e.code, body, int(ra) if ra else None) from None

    def health(self):
        return self._request("GET", "/healthz")

    def robots(self):
        """The loaded robots: [{name, disks, tendons, length_m, mechanisms, ...}]."""
        return self._request("GET", "/v1/robots")["robots"]

    def solve(self, doc):
        return self._request("POST", "/v1/solve", doc)

    def compliance(self, doc):
        return self._request("POST", "/v1/compliance", doc)

    def evaluate(self, doc):
        return self._request("POST", "/v1/evaluate", doc)

    def path(self, doc):
        return self._request("POST", "/v1/path", doc)

    def plan(self, goal):
        """Submit a plan job; its state ({id, state, progress})."""
        return self._request("POST", "/v1/plan", goal)

    def job(self, job_id):
        return self._request("GET", "/v1/jobs/" + job_id)

    def cancel(self, job_id):
        return self._request("DELETE", "/v1/jobs/" + job_id)

    def wait(self, job_id, timeout=120.0, poll=0.1):
        """The plan document once the job is done; ServeError(409) when it
        failed or was cancelled, TimeoutError after timeout seconds."""
        end = time.monotonic() + timeout
        while True:
            j = self.job(job_id)
            if j["state"] == "done":
                return j["result"]
            if j["state"] in ("failed", "cancelled"):
                raise ServeError(409, {"error": "job %s: %s" % (j["state"], j.get("error", ""))})
            if time.monotonic() > end:
                raise TimeoutError("job %s still %s after %g s" % (job_id, j["state"], timeout))
            time.sleep(poll)
