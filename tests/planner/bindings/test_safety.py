"""Memory safety of the lockplan Python package (issue 23, item 1): what a
user can do in Python must never reach freed or wrapped memory in C.

- A Model keeps its Robot's C object alive: Robot.close() while a Model
  still uses it only marks the robot closed; the C robot
  is freed when its last user closes. Checked two ways: by counting the
  calls of tdcr_robot_destroy (deterministic), and by running the issue's
  script in a child process with glibc's MALLOC_PERTURB_, which overwrites
  freed memory, so a use after free gives wrong numbers or a crash there
  instead of passing by luck.
- Arguments the C API would silently truncate, wrap or cut are refused with
  lockplan.ArgumentError (a LockplanError and a ValueError): lock indices
  outside C's int, text with a NUL, time limits that are not positive
  finite numbers, seeds outside 0..2^32-1, complex arrays.
- solve_step refuses a Sequence or StepArray made for another robot, as
  solve does.
"""
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import lockplan
from lockplan import core

SRC = os.environ.get("TDCR_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..", ".."))


def cfg(*parts):
    return os.path.join(SRC, "configs", *parts)


ROBOT_B = cfg("robots", "paper-b.yaml")
CASE3 = cfg("sequences", "case3.yaml")


@pytest.fixture
def destroy_calls(monkeypatch):
    """Count the C robots freed (Robot._destroy is the only path to
    tdcr_robot_destroy)."""
    calls = []
    real = core.Robot._destroy

    def counting(ptr):
        calls.append(ptr)
        real(ptr)

    monkeypatch.setattr(core.Robot, "_destroy", staticmethod(counting))
    return calls


# ------------------------------------------------------------ the robot outlives its users

def test_close_while_a_model_uses_the_robot_defers_the_free(destroy_calls):
    r = lockplan.Robot.load(ROBOT_B)
    s = lockplan.Sequence.load(CASE3, r)
    m = lockplan.Model(r)
    before = m.solve(s)
    r.close()
    assert destroy_calls == []  # the model still uses it
    assert r.closed
    after = m.solve(s)  # works, on the same C robot
    assert after.all_converged
    assert np.array_equal(before.positions, after.positions)
    m.compliance()
    m.reset()
    m.solve_step(s, 0)
    m.close()
    assert len(destroy_calls) == 1  # freed with its last user, once
    r.close()  # a second close is a no-op
    assert len(destroy_calls) == 1


def test_a_closed_robot_makes_nothing_new(destroy_calls):
    r = lockplan.Robot.load(ROBOT_B)
    m = lockplan.Model(r)
    r.close()
    for make in (lambda: lockplan.Model(r), lambda: lockplan.Sequence.load(CASE3, r),
                 lambda: lockplan.StepArray(r, [lockplan.Step([0], [1, 0, 0])])):
        with pytest.raises(lockplan.LockplanError) as e:
            make()
        assert "closed" in str(e.value)
    # the model still solves Steps it converts itself
    assert m.solve([lockplan.Step([0], [1.0, 0.0, 0.0])]).all_converged
    del m
    assert len(destroy_calls) == 1


def test_step_array_made_before_close_still_solves(destroy_calls):
    r = lockplan.Robot.load(ROBOT_B)
    a = lockplan.StepArray(r, lockplan.Sequence.load(CASE3, r).steps)
    m = lockplan.Model(r)
    r.close()
    assert m.solve_step(a, 0).converged
    m.close()
    assert len(destroy_calls) == 1
    # a closed model refuses before C is reached
    for call in (lambda: m.solve_step(a, 0), m.reset, m.compliance,
                 lambda: m.solve([lockplan.Step([0], [1.0, 0.0, 0.0])])):
        with pytest.raises(lockplan.LockplanError) as e:
            call()
        assert "Model is closed" in str(e.value)


def test_models_closed_in_any_order(destroy_calls):
    r = lockplan.Robot.load(ROBOT_B)
    m1, m2 = lockplan.Model(r), lockplan.Model(r)
    m1.close()
    r.close()
    assert destroy_calls == []
    assert m2.solve([lockplan.Step([0], [1.0, 0.0, 0.0])]).all_converged
    m2.close()
    m1.close()
    assert len(destroy_calls) == 1


def test_issue_script_under_malloc_perturb():
    """The issue's reproduction in a child process; glibc fills freed blocks
    with 0x5a (MALLOC_PERTURB_=165), so a solve on a freed robot reads
    garbage sizes and lengths and crashes or gives other numbers."""
    script = textwrap.dedent("""
        import numpy as np, lockplan
        r = lockplan.Robot.load(%r)
        s = lockplan.Sequence.load(%r, r)
        m = lockplan.Model(r)
        a = m.solve(s).positions
        r.close()
        import gc; gc.collect()
        junk = [bytearray(4096) for _ in range(200)]
        b = m.solve(s).positions
        print("same" if np.array_equal(a, b) else "differ")
        """ % (ROBOT_B, CASE3))
    env = dict(os.environ, MALLOC_PERTURB_="165")
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env,
                       check=False, timeout=120)
    assert p.returncode == 0, (p.returncode, p.stderr[-2000:])
    assert p.stdout.strip() == "same"


# ------------------------------------------------------------ another robot's steps

def test_solve_step_refuses_another_robots_sequence():
    r1 = lockplan.Robot.load(ROBOT_B)
    r2 = lockplan.Robot.load(ROBOT_B)
    s2 = lockplan.Sequence.load(CASE3, r2)
    m1 = lockplan.Model(r1)
    with pytest.raises(lockplan.LockplanError) as e:
        m1.solve_step(s2, 0)
    assert "another robot" in str(e.value) and e.value.status == "TDCR_EINVAL"
    a2 = lockplan.StepArray(r2, s2.steps)
    with pytest.raises(lockplan.LockplanError) as e:
        m1.solve_step(a2, 0)
    assert "another robot" in str(e.value)
    # its own robot's are fine
    assert lockplan.Model(r2).solve_step(s2, 0).converged


# ------------------------------------------------------------ values C would wrap or cut

@pytest.mark.parametrize("bad", [2**31, -2**31 - 1, 2**64, 1.5, float("nan")])
def test_step_lock_outside_c_int_raises(bad):
    with pytest.raises(lockplan.ArgumentError) as e:
        lockplan.Step([bad], [1.0, 0.0, 0.0])
    assert "lock" in str(e.value)
    assert isinstance(e.value, ValueError) and isinstance(e.value, lockplan.LockplanError)


def test_step_load_disk_outside_c_int_raises():
    with pytest.raises(lockplan.ArgumentError) as e:
        lockplan.Step([0], [1.0, 0.0, 0.0], loads=[(2**32 + 16, [0, 0, 0.01], [0, 0, 0])])
    assert "disk" in str(e.value)


def test_step_at_the_int_limit_is_refused_by_the_robot_not_wrapped():
    r = lockplan.Robot.load(ROBOT_B)
    with pytest.raises(lockplan.LockplanError) as e:
        lockplan.Model(r).solve([lockplan.Step([2**31 - 1], [1.0, 0.0, 0.0])])
    assert "2147483647" in str(e.value), str(e.value)


def test_from_string_with_a_nul_raises():
    text = open(ROBOT_B).read()
    good = lockplan.Robot.from_string(text)
    assert good.n_disk == 16
    # before: the text was cut at the NUL and the rest silently dropped
    with pytest.raises(lockplan.ArgumentError) as e:
        lockplan.Robot.from_string(text + "\0youngs_modulus: 1\n")
    assert "NUL" in str(e.value) and "character %d" % (len(text) + 1) in str(e.value)
    with pytest.raises(lockplan.ArgumentError):
        lockplan.Robot.from_string(text, name="a\0b")
    with pytest.raises(lockplan.ArgumentError):
        lockplan.Robot.load(ROBOT_B + "\0.txt")


@pytest.mark.parametrize("limit", [-1, 0, float("nan"), float("inf"), -float("inf")])
def test_plan_time_limit_must_be_positive_and_finite(limit):
    with pytest.raises(lockplan.ArgumentError) as e:
        lockplan.plan(cfg("goals", "c-shape.yaml"), time_limit=limit)
    assert "time_limit" in str(e.value)


@pytest.mark.parametrize("seed", [2**64, 2**32, -1, 1.5, "7"])
def test_plan_seed_outside_32_bits_raises(seed):
    with pytest.raises(lockplan.ArgumentError) as e:
        lockplan.plan(cfg("goals", "c-shape.yaml"), seed=seed)
    assert "seed" in str(e.value)


def test_ffi_refuses_what_python_would_not_send():
    """The FFI checks the search overrides itself (a C or cffi caller has no
    Python wrapper in front)."""
    err = core.ctypes.create_string_buffer(256)
    g = core.lib.tdcr_goal_load(cfg("goals", "c-shape.yaml").encode(), None, err, 256)
    assert g
    try:
        f = core.lib.tdcr_ffi_goal_set_search
        assert f(g, 1, 7, 5.0, err, 256) == 0
        assert f(g, 0, 0, float("nan"), err, 256) == core._lib.EINVAL
        assert b"time limit" in err.value
        assert f(g, 0, 0, -1.0, err, 256) == core._lib.EINVAL
        assert f(g, 1, 2**32, 0.0, err, 256) == core._lib.EINVAL
        assert b"seed" in err.value
        assert f(g, 0, 0, 0.0, err, 256) == 0  # 0: keep the goal's
    finally:
        core.lib.tdcr_goal_destroy(g)


def test_cmi_of_a_complex_matrix_raises():
    C = np.diag([1e-3, 2e-3, 3e-3, 4.0, 5.0, 6.0])
    assert lockplan.cmi(C).cmi3_si == pytest.approx(6e-9, rel=1e-12)
    with pytest.raises(lockplan.ArgumentError) as e:
        lockplan.cmi(C + 1e-4j * np.eye(6))
    assert "complex" in str(e.value)
    # a complex array with zero imaginary part is still not a real matrix
    with pytest.raises(lockplan.ArgumentError):
        lockplan.cmi(C.astype(complex))
    with pytest.raises(lockplan.ArgumentError):
        lockplan.Step([0], np.array([1, 0, 0], dtype=complex))
