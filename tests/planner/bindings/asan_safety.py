"""The Python package's memory safety under AddressSanitizer (issue 23, item
1): run by ctest as python_asan_safety in the sanitizer build (debug
preset), with the ASan runtime preloaded into python3 (an instrumented
library cannot be loaded otherwise; cmake/python.cmake). ASan ends the
process with a report and a non-zero status at the first use of freed
memory, so this script passes only when none happens. Before the fix the
first solve after r.close() was a heap-use-after-free in tdcr_data_reset
(from tdcr_ffi_solve_sequence).

Each scenario closes things in an order a user may: the robot before its
model, the model and then calls on it, the robot and then its StepArray,
compliance and counterpart work on a closed robot's model.
"""
import os
import sys

import numpy as np

import lockplan

SRC = os.environ.get("TDCR_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..", ".."))
ROBOT = os.path.join(SRC, "configs", "robots", "paper-b.yaml")
SEQ = os.path.join(SRC, "configs", "sequences", "case3.yaml")


def expect_error(call, text):
    try:
        call()
    except lockplan.LockplanError as e:
        assert text in str(e), str(e)
        return
    raise AssertionError("no LockplanError (%s)" % text)


def main():
    # the script: the model keeps the C robot alive
    r = lockplan.Robot.load(ROBOT)
    s = lockplan.Sequence.load(SEQ, r)
    m = lockplan.Model(r)
    a = m.solve(s)
    r.close()
    b = m.solve(s)
    assert b.all_converged and np.array_equal(a.positions, b.positions)
    C = m.compliance()
    assert np.all(np.isfinite(C))
    m.reset()
    assert m.solve_step(s, 0).converged
    assert m.solve([lockplan.Step([0], [1.0, 0.0, 0.0])]).all_converged
    m.close()  # the C robot is freed here
    for call in (lambda: m.solve(s), lambda: m.solve_step(s, 0), m.reset, m.compliance):
        expect_error(call, "Model is closed")
    expect_error(lambda: lockplan.Model(r), "Robot is closed")
    expect_error(lambda: lockplan.counterpart(r, s), "Robot is closed")

    # a StepArray outlives its robot and model
    r = lockplan.Robot.load(ROBOT)
    arr = lockplan.StepArray(r, lockplan.Sequence.load(SEQ, r).steps)
    m = lockplan.Model(r)
    r.close()
    assert m.solve_step(arr, 0).converged
    del m  # garbage collection frees the model, then the robot
    assert arr.n == 3
    arr.close()

    # two models, the robot closed between them
    r = lockplan.Robot.load(ROBOT)
    m1, m2 = lockplan.Model(r), lockplan.Model(r)
    m1.close()
    r.close()
    assert m2.solve([lockplan.Step([0], [1.0, 0.0, 0.0])]).all_converged
    m2.close()
    print("asan_safety: no use after free")
    return 0


if __name__ == "__main__":
    sys.exit(main())
