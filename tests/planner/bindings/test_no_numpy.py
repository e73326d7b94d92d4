"""`import lockplan` under a Python without numpy (issue 22, item 8): an
ImportError that names python3-numpy and says that Debian's /usr/bin/python3
has it, not a ModuleNotFoundError from inside the package.

Two interpreters: this one with numpy hidden by a sitecustomize module (a
meta-path finder that refuses numpy; always run), and a real interpreter
without numpy when the machine has one (a pyenv python, or another python3
on PATH; skipped when every python3 found has numpy).
"""
import glob
import os
import shutil
import subprocess
import sys
import textwrap

import pytest

PKG_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__import__("lockplan").__file__)))

BLOCK_NUMPY = textwrap.dedent("""
    import sys
    class _NoNumpy:
        def find_spec(self, name, path=None, target=None):
            if name == "numpy" or name.startswith("numpy."):
                raise ModuleNotFoundError("No module named 'numpy'", name="numpy")
            return None
    sys.meta_path.insert(0, _NoNumpy())
""")

PROBE = textwrap.dedent("""
    try:
        import lockplan
    except ImportError as e:
        print(type(e).__name__)
        print(e)
    else:
        print("imported")
""")


def run(python, extra_path=()):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([*extra_path, PKG_DIR])
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    return subprocess.run([python, "-c", PROBE], capture_output=True, text=True, env=env,
                          check=False, timeout=60)


def check_message(out):
    lines = out.stdout.splitlines()
    assert lines and lines[0] == "ImportError", (out.stdout, out.stderr)
    msg = "\n".join(lines[1:])
    assert "lockplan needs numpy" in msg, msg
    assert "python3-numpy" in msg, msg
    assert "/usr/bin/python3" in msg, msg


def test_numpy_hidden(tmp_path):
    (tmp_path / "sitecustomize.py").write_text(BLOCK_NUMPY)
    check_message(run(sys.executable, [str(tmp_path)]))
    # without the block the same interpreter imports the package
    assert run(sys.executable).stdout.strip() == "imported"


def pythons_without_numpy():
    found = sorted(glob.glob(os.path.expanduser("~/.pyenv/versions/*/bin/python3")), reverse=True)
    for d in os.environ.get("PATH", "").split(os.pathsep):
        p = shutil.which("python3", path=d)
        if p:
            found.append(p)
    for p in found:
        if os.path.realpath(p) == os.path.realpath(sys.executable):
            continue
        probe = subprocess.run([p, "-c", "import numpy"], capture_output=True, check=False,
                               timeout=60)
        if probe.returncode != 0:
            yield p


def test_interpreter_without_numpy():
    python = next(pythons_without_numpy(), None)
    if python is None:
        pytest.skip("every python3 on this machine has numpy")
    check_message(run(python))
