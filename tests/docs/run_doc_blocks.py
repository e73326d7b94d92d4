#!/usr/bin/python3
"""run_doc_blocks.py: run the commands that README.md and docs/*.md show.

    run_doc_blocks.py --build BUILD --source SRC [--list] [--update] [FILE.md ...]

BUILD is a build directory (build/release: it has the lockplan program, the
Python package in BUILD/python and is what `cmake --install` installs), SRC
the source tree. Without FILE arguments it reads SRC/README.md, every
SRC/docs/*.md and every SRC/configs/*/README.md (the file formats, which
stay beside the shipped files). Python 3, standard library only. Exit code
0 when every block passed, 1 otherwise (each failure is printed with its
file and line), or when a run over the whole tree found no block at all.

The convention (docs/layout.md, "Docs that are tested"): a fenced block's
info string says what the test does with it.

  ```sh doctest            run with `bash -e` in a fresh temporary
                           directory that holds a copy of SRC/configs and
                           SRC/examples (so a block may write anywhere in it,
                           the source tree is never touched), with BUILD first
                           on PATH (`lockplan` is the build's program) and
                           PYTHONPATH=BUILD/python.
  ```sh doctest continue   the same, in the directory of the previous block
                           of the same file (a quick start told in steps);
                           after a `c doctest` block, with its PREFIX. Each
                           block is a new shell: only the files carry over.
  ```text output           right after a doctest block (blank lines between
                           are allowed): the block's stdout must equal it.
                           The only normalisation: the block's temporary
                           directory is written as $WORK (it differs from run
                           to run); trailing blanks at the end of the output.
                           Numbers are compared as printed.
  ```python doctest        run by Debian's /usr/bin/python3 (the interpreter
                           with python3-numpy) in a fresh temporary directory
                           as above; may be followed by a `text output` block.
  ```c doctest FILE.c      a complete C program, written to FILE.c (default
                           main.c) in a fresh temporary directory; the build
                           is installed once into a temporary prefix
                           (`cmake --install BUILD --prefix PREFIX`), and the
                           next block, marked
  ```sh doctest-cc         (the next fenced block; prose may come between)
                           is run there with `bash -e` and PREFIX exported:
                           exactly the compile (and run) commands the docs
                           show. It may be followed by a `text output` block.

Every relative link ([text](FILE.md#heading)) must name an existing file and
heading, and every source path named in backticks (`planner/paths/...`,
`tests/...`, `configs/...`) must exist.

Blocks that are shown but not run are plain ```sh (or ```yaml, ```c, ...).
Plain ```sh blocks are kept for these only, because running them would
build, install or take far longer than the test's budget (about 3 minutes):
  - `make deps`, `make build`, `make demo`, `make test`, `make install`,
    `make bench`, `make pictures`, `make measurements`, `make format`,
    `cmake --preset ...`, `ctest ...`: they configure, build or test the
    project (apt-get, CMake), which is what this test runs inside; the
    ThreadSanitizer build (a third build tree);
  - the set-up lines this test does itself: `export PATH=$PWD/build/release:$PATH`
    (the build is first on PATH) and `export PREFIX=...` (the temporary
    prefix), and running this script;
  - the full studies and the MPI runs (`lockplan study` of 1,008 or 136,000
    plans, `mpirun ...`): minutes to hours of CPU, or MPI ranks;
  - the benchmark programs (`build/bench/...`, `tests/bench/bench_python.py`):
    timing runs of minutes that need the bench preset;
  - the usage synopsis of `lockplan draw` (`FILE -o OUT.png|OUT.svg|...`),
    a template, not a command.
Their small counterparts (`study --limit 12`, the sweep, a short solve, an
install into a temporary prefix) are doctest blocks.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

FENCE = re.compile(r"^(\s*)(`{3,})(.*)$")
BLOCK_TIMEOUT_S = 120
PYTHON = "/usr/bin/python3"


class Block:
    def __init__(self, path, line, info, text):
        self.path = path
        self.line = line  # 1-based line of the opening fence
        self.info = info.split()
        self.text = text

    @property
    def kind(self):
        return " ".join(self.info[:2]) if len(self.info) >= 2 else " ".join(self.info)

    def where(self):
        return f"{self.path}:{self.line}"


def read_blocks(path):
    """Every fenced block of a Markdown file, in order."""
    blocks = []
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, fence, info = m.group(1), m.group(2), m.group(3).strip()
        start = i
        body = []
        i += 1
        while i < len(lines) and not re.match(r"^\s*" + fence + r"\s*$", lines[i]):
            line = lines[i]
            body.append(line[len(indent):] if line.startswith(indent) else line)
            i += 1
        if i >= len(lines):
            raise SystemExit(f"{path}:{start + 1}: fenced block is not closed")
        blocks.append(Block(path, start + 1, info, "\n".join(body) + "\n"))
        blocks[-1].end = i + 1  # 1-based line of the closing fence
        i += 1
    return blocks, lines


def follows(lines, a, b):
    """True when block b starts right after block a (blank lines between)."""
    between = lines[a.end:b.line - 1]
    return all(not s.strip() for s in between)


class Runner:
    def __init__(self, build, source, verbose, update=False):
        self.update = update
        self.updates = []  # (text output block, what was printed) for --update
        self.build = os.path.abspath(build)
        self.source = os.path.abspath(source)
        self.verbose = verbose
        self.root = tempfile.mkdtemp(prefix="lockplan-doc-")
        self.prefix = None
        self.failures = []
        self.count = {}
        lockplan = os.path.join(self.build, "lockplan")
        if not os.access(lockplan, os.X_OK):
            raise SystemExit(f"run_doc_blocks: {lockplan} is not an executable (build first)")

    def close(self):
        shutil.rmtree(self.root, ignore_errors=True)

    def workdir(self):
        d = tempfile.mkdtemp(dir=self.root, prefix="block-")
        for sub in ("configs", "examples"):
            shutil.copytree(os.path.join(self.source, sub), os.path.join(d, sub), symlinks=True)
        return d

    def env(self, extra=None):
        e = dict(os.environ)
        e["PATH"] = self.build + os.pathsep + e.get("PATH", "")
        e["PYTHONPATH"] = os.path.join(self.build, "python")
        e.pop("LOCKPLAN_NO_TMPFILE", None)
        e["LC_ALL"] = "C"
        if extra:
            e.update(extra)
        return e

    def install(self):
        if self.prefix is None:
            self.prefix = os.path.join(self.root, "prefix")
            r = subprocess.run(["cmake", "--install", self.build, "--prefix", self.prefix],
                               capture_output=True, text=True)
            if r.returncode != 0:
                raise SystemExit("run_doc_blocks: cmake --install failed:\n" + r.stdout + r.stderr)
        return self.prefix

    def run(self, block, argv, cwd, env, expected):
        self.count[block.kind] = self.count.get(block.kind, 0) + 1
        t0 = time.monotonic()
        try:
            r = subprocess.run(argv, cwd=cwd, env=env, input=None, capture_output=True,
                               text=True, timeout=BLOCK_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            self.fail(block, f"timed out after {BLOCK_TIMEOUT_S} s")
            return
        dt = time.monotonic() - t0
        if self.verbose:
            print(f"  {block.where()} [{block.kind}] {dt:.2f} s")
        if r.returncode != 0:
            self.fail(block, f"exit code {r.returncode}\n--- stdout\n{r.stdout}--- stderr\n{r.stderr}")
            return
        if expected is not None:
            got = r.stdout.replace(cwd, "$WORK").rstrip() + "\n"
            want = expected.text.rstrip() + "\n"
            if got != want and self.update:
                self.updates.append((expected, got))
            elif got != want:
                self.fail(block, "stdout differs from the `text output` block at "
                          f"{expected.where()}\n" + diff(want, got))

    def fail(self, block, msg):
        self.failures.append(f"FAIL {block.where()} [{block.kind}]: {msg}")
        print(self.failures[-1])

    def script(self, cwd, text, name):
        path = os.path.join(cwd, name)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path

    def run_file(self, path):
        blocks, lines = read_blocks(path)
        for msg in check_links(path, lines) + check_paths(path, lines, self.source):
            self.failures.append("FAIL " + msg)
            print(self.failures[-1])
        last_dir = None
        last_env = {}
        i = 0
        while i < len(blocks):
            b = blocks[i]
            nxt = blocks[i + 1] if i + 1 < len(blocks) else None
            expected = None
            if nxt is not None and nxt.kind == "text output" and follows(lines, b, nxt):
                expected = nxt
            kind = b.info[:2]
            if kind == ["sh", "doctest"]:
                cont = "continue" in b.info[2:]
                if cont and last_dir is None:
                    self.fail(b, "`sh doctest continue` without a doctest block before it")
                    i += 1
                    continue
                cwd = last_dir if cont else self.workdir()
                if not cont:
                    last_env = {}
                last_dir = cwd
                s = self.script(cwd, b.text, ".doc_block.sh")
                self.run(b, ["bash", "-e", s], cwd, self.env(last_env), expected)
                i += 2 if expected else 1
            elif kind == ["python", "doctest"]:
                cwd = self.workdir()
                last_dir = cwd
                last_env = {}
                s = self.script(cwd, b.text, ".doc_block.py")
                self.run(b, [PYTHON, s], cwd, self.env(), expected)
                i += 2 if expected else 1
            elif kind == ["c", "doctest"]:
                name = b.info[2] if len(b.info) > 2 else "main.c"
                if nxt is None or nxt.kind != "sh doctest-cc":
                    self.fail(b, "the next block after a `c doctest` block must be its "
                              "`sh doctest-cc` block")
                    i += 1
                    continue
                after = blocks[i + 2] if i + 2 < len(blocks) else None
                expected = None
                if after is not None and after.kind == "text output" and follows(lines, nxt, after):
                    expected = after
                cwd = self.workdir()
                last_dir = cwd
                self.count[b.kind] = self.count.get(b.kind, 0) + 1
                self.script(cwd, b.text, name)
                s = self.script(cwd, nxt.text, ".doc_block.sh")
                last_env = {"PREFIX": self.install()}
                self.run(nxt, ["bash", "-e", s], cwd, self.env(last_env), expected)
                i += 3 if expected else 2
            elif b.kind == "sh doctest-cc":
                self.fail(b, "a `sh doctest-cc` block must follow a `c doctest` block")
                i += 1
            elif b.kind == "text output":
                self.fail(b, "a `text output` block must follow a doctest block")
                i += 1
            else:
                i += 1


LINK = re.compile(r"\]\(([^)\s]+)\)")


def slug(heading):
    """GitHub's anchor of a Markdown heading."""
    h = re.sub(r"[`*_]", "", heading.strip().lower())
    h = re.sub(r"[^\w\- ]", "", h)
    return h.replace(" ", "-")


def check_links(path, lines):
    """Every relative link of a doc names an existing file (and heading)."""
    bad = []
    in_block = False
    for n, line in enumerate(lines, 1):
        if FENCE.match(line):
            in_block = not in_block
        if in_block:
            continue
        for target in LINK.findall(line):
            if re.match(r"^[a-z]+:", target):
                continue
            file, _, anchor = target.partition("#")
            dest = os.path.normpath(os.path.join(os.path.dirname(path), file)) if file else path
            if not os.path.exists(dest):
                bad.append(f"{path}:{n}: link to {target}: no such file")
            elif anchor and dest.endswith(".md"):
                with open(dest, encoding="utf-8") as f:
                    heads = {slug(h[h.index(" "):]) for h in f.read().split("\n")
                             if re.match(r"^#+ ", h)}
                if anchor not in heads:
                    bad.append(f"{path}:{n}: link to {target}: no such heading")
    return bad


SRC_PATH = re.compile(r"`((?:model|stiffness|planner|tests|examples|configs|cmake|docs)/[\w./-]*)`")


def check_paths(path, lines, source):
    """Every source path a doc names in backticks (`planner/paths/tdcr_paths.h`)
    exists in the tree, so that a moved file cannot leave a doc behind."""
    bad = []
    in_block = False
    for n, line in enumerate(lines, 1):
        if FENCE.match(line):
            in_block = not in_block
        if in_block:
            continue
        for p in SRC_PATH.findall(line):
            if not os.path.exists(os.path.join(source, p.rstrip("/"))):
                bad.append(f"{path}:{n}: `{p}` does not exist in the source tree")
    return bad


def rewrite(updates):
    """--update: each `text output` block gets what its doctest printed."""
    by_file = {}
    for b, got in updates:
        by_file.setdefault(b.path, []).append((b, got))
    for path, items in by_file.items():
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        for b, got in sorted(items, key=lambda x: -x[0].line):  # bottom up: lines stay put
            indent = re.match(r"^(\s*)", lines[b.line - 1]).group(1)
            body = [indent + t if t else t for t in got.rstrip("\n").split("\n")]
            lines[b.line:b.end - 1] = body
            print(f"updated {b.where()}")
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(lines))


def diff(want, got):
    import difflib
    return "".join(difflib.unified_diff(want.splitlines(True), got.splitlines(True),
                                        "documented", "printed"))


def main():
    ap = argparse.ArgumentParser(description="run the doctest blocks of README.md and docs/")
    ap.add_argument("--build", required=True, help="build directory (with lockplan)")
    ap.add_argument("--source", required=True, help="source tree")
    ap.add_argument("--list", action="store_true", help="list the blocks, run nothing")
    ap.add_argument("-v", "--verbose", action="store_true", help="print each block's time")
    ap.add_argument("--update", action="store_true",
                    help="rewrite every `text output` block that differs with what was printed "
                         "(after a change that moves documented numbers; review the diff)")
    ap.add_argument("files", nargs="*")
    a = ap.parse_args()
    files = a.files
    if not files:
        docs = os.path.join(a.source, "docs")
        files = [os.path.join(a.source, "README.md")]
        files += sorted(os.path.join(docs, f) for f in os.listdir(docs) if f.endswith(".md"))
        cfg = os.path.join(a.source, "configs")
        files += sorted(os.path.join(cfg, d, "README.md") for d in os.listdir(cfg)
                        if os.path.isfile(os.path.join(cfg, d, "README.md")))
    if a.list:
        for f in files:
            for b in read_blocks(f)[0]:
                if "doctest" in " ".join(b.info) or b.kind == "text output":
                    print(f"{b.where()} {' '.join(b.info)}")
        return 0
    t0 = time.monotonic()
    runner = Runner(a.build, a.source, a.verbose, a.update)
    try:
        for f in files:
            runner.run_file(f)
    finally:
        runner.close()
    if runner.updates:
        rewrite(runner.updates)
    n = sum(runner.count.values())
    kinds = ", ".join(f"{v} {k}" for k, v in sorted(runner.count.items()))
    print(f"run_doc_blocks: {n} blocks ({kinds}) in {len(files)} files, "
          f"{len(runner.failures)} failed, {time.monotonic() - t0:.1f} s")
    # a run over the whole tree that finds no block at all is broken too
    return 1 if runner.failures or (n == 0 and not a.files) else 0


if __name__ == "__main__":
    sys.exit(main())
